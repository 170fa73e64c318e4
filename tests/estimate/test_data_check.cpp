// The data check: each classic mistake, made in the test the way a file would
// make it, is named, and undone by its reading; clean and real data are not
// accused.
#include "poecal/estimate/data_check.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/registration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <numbers>

namespace poecal {
namespace data_check_test {

using ::testing::HasSubstr;

/// A robot with kinematic errors (1 mm and 1 mrad per parameter unless said),
/// seen by a tracker 3 m away and turned, with a tool frame 10 cm from the
/// flange; 0.1 mm and 0.5 mrad of noise.
MeasurementSet tracked(const Model& nominal, MeasurementKind kind, int poses = 40, double error = 1e-3) {
  Random rng(11);
  Registration frames;
  frames.base = exp_se3((Vec6() << 0.3, -0.2, 1.1, 2.0, -1.0, 0.5).finished());
  frames.tool = exp_se3((Vec6() << 0.1, 0.2, -0.1, 0.02, 0.03, 0.1).finished());
  const Model actual = registered_model(perturbed_robot(nominal, 3, {error, error}), frames);
  return simulate_measurements(actual, random_joints(nominal, poses, rng), kind,
                               pipeline::parse_noise("gauss:0.0001,0.0005"), rng, "cal.csv");
}

double largest_difference(const MeasurementSet& a, const MeasurementSet& b) {
  double d = (a.joints - b.joints).cwiseAbs().maxCoeff();
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, test::pose_distance(a.poses[k], b.poses[k]));
  return d;
}

struct Mistake {
  const char* name;
  Reading reading;
  std::function<void(MeasurementSet&)> make;
};

/// Each mistake as a file makes it, written without reread().
std::vector<Mistake> mistakes() {
  const auto quaternion = [](bool scalar_last) {
    return [scalar_last](MeasurementSet& d) {
      for (SE3& T : d.poses) {
        const Eigen::Quaterniond q(T.R);  // (w, x, y, z) as the file should hold it
        const Eigen::Vector4d file = scalar_last ? Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())
                                                 : Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
        // ... read under the other header: scalar_last data under qw,qx,qy,qz
        const Eigen::Quaterniond read = scalar_last ? Eigen::Quaterniond(file[0], file[1], file[2], file[3])
                                                    : Eigen::Quaterniond(file[3], file[0], file[1], file[2]);
        T.R = read.normalized().toRotationMatrix();
      }
    };
  };
  return {
      {"scalar last", {Misreading::quaternion_scalar_last}, quaternion(true)},
      {"scalar first", {Misreading::quaternion_scalar_first}, quaternion(false)},
      {"degrees", {Misreading::degrees}, [](MeasurementSet& d) { d.joints *= 180 / std::numbers::pi; }},
      {"millimetres",
       {Misreading::millimetres},
       [](MeasurementSet& d) {
         for (SE3& T : d.poses) T.p *= 1000;
       }},
      {"inverted",
       {Misreading::inverted},
       [](MeasurementSet& d) {
         for (SE3& T : d.poses) T = T.inverse();
       }},
      {"q3 sign", {Misreading::joint_sign, 2}, [](MeasurementSet& d) { d.joints.row(2) = -d.joints.row(2).eval(); }},
      {"q6 sign", {Misreading::joint_sign, 5}, [](MeasurementSet& d) { d.joints.row(5) = -d.joints.row(5).eval(); }},
      {"q2 q3 swapped",
       {Misreading::joints_swapped, 1, 2},
       [](MeasurementSet& d) {
         const Eigen::RowVectorXd q2 = d.joints.row(1);
         d.joints.row(1) = d.joints.row(2);
         d.joints.row(2) = q2;
       }},
      {"reversed",
       {Misreading::joints_reversed},
       [](MeasurementSet& d) {
         const Eigen::MatrixXd q = d.joints;
         for (int i = 0; i < q.rows(); ++i) d.joints.row(i) = q.row(q.rows() - 1 - i);
       }},
  };
}

bool same_reading(const Reading& a, const Reading& b) {
  return a.misreading == b.misreading && a.joint == b.joint && a.other == b.other;
}

TEST(DataCheck, NamesEachMistakeAndItsReadingUndoesIt) {
  const Model nominal = test::builtin("ur5");
  const MeasurementSet clean = tracked(nominal, MeasurementKind::pose);
  for (const Mistake& m : mistakes()) {
    SCOPED_TRACE(m.name);
    MeasurementSet wrong = clean;
    m.make(wrong);
    const DataCheck check = check_data(nominal, wrong);
    ASSERT_FALSE(check.readings.empty());
    EXPECT_TRUE(same_reading(*check.readings.front().reading, m.reading)) << describe(*check.readings.front().reading);
    EXPECT_GE(check.ratio(), kMisreadingRatio);
    EXPECT_LT(largest_difference(reread(nominal, wrong, m.reading), clean), 1e-9);
  }
}

TEST(DataCheck, PointAndSmrDataToo) {
  const Model nominal = test::builtin("ur5");
  for (MeasurementKind kind : {MeasurementKind::point, MeasurementKind::smr3}) {
    const MeasurementSet clean = tracked(nominal, kind);
    for (const Mistake& m : mistakes()) {
      if (m.reading.misreading == Misreading::quaternion_scalar_last ||
          m.reading.misreading == Misreading::quaternion_scalar_first || m.reading.misreading == Misreading::inverted ||
          m.reading.misreading == Misreading::millimetres)
        continue;  // pose data only; millimetres scale smr3's points too, below
      SCOPED_TRACE(std::string(kind_name(kind)) + ", " + m.name);
      MeasurementSet wrong = clean;
      m.make(wrong);
      const DataCheck check = check_data(nominal, wrong);
      EXPECT_TRUE(same_reading(*check.readings.front().reading, m.reading));
      EXPECT_GE(check.ratio(), kMisreadingRatio);
    }
    MeasurementSet mm = clean;
    for (SE3& T : mm.poses) T.p *= 1000;
    for (SmrPoints& t : mm.smr)
      for (Vec3& p : t) p *= 1000;
    const DataCheck check = check_data(nominal, mm);
    EXPECT_EQ(check.readings.front().reading->misreading, Misreading::millimetres);
    EXPECT_LT(largest_difference(reread(nominal, mm, {Misreading::millimetres}), clean), 1e-12);
  }
}

TEST(DataCheck, CleanDataAreNotAccused) {
  for (const char* robot : {"ur5", "kr500", "scara"}) {
    const Model nominal = test::builtin(robot);
    for (MeasurementKind kind : {MeasurementKind::pose, MeasurementKind::point, MeasurementKind::smr3}) {
      SCOPED_TRACE(std::string(robot) + ", " + std::string(kind_name(kind)));
      const DataCheck check = check_data(nominal, tracked(nominal, kind));
      // The SCARA's parallel axes turn the tool about one direction only,
      // which determines no registration: such data get no verdict.
      EXPECT_EQ(check.given.registered, std::string(robot) != "scara");
      EXPECT_LT(check.ratio(), 1.5);
    }
  }
}

namespace fs = std::filesystem;

TEST(DataCheck, RealDataAreNotAccused) {
  const fs::path data(POECAL_TEST_DATA_DIR);
  const Model tiago =
      load_urdf((data / "tiago/urdf/tiago_48_schunk.urdf").string(), {"", "wrist_ft_tool_link", {}}).model;
  for (const char* session : {"2021-11-26", "2021-11-30", "2021-11-30-1403", "2021-11-30-1504"})
    for (const char* kind : {"pose", "point", "smr3"}) {
      const std::string file =
          (data / "tiago/poecal" / fmt::format("qualisys_{}_static_postures_{}.csv", session, kind)).string();
      SCOPED_TRACE(file);
      EXPECT_LT(check_data(tiago, read_measurements(file)).ratio(), 0.2);  // 0.08-0.12 measured
    }
  const Model ur10e =
      load_urdf((data / "ur10e-camera/robot.urdf").string(), {"", "camera_color_optical_frame", {}}).model;
  EXPECT_LT(check_data(ur10e, read_measurements((data / "ur10e-camera/poecal/calibration_pose.csv").string())).ratio(),
            0.3);  // 0.24 measured
}

TEST(DataCheck, CalibrationStopsWithTheMistakeNamed) {
  const Model nominal = test::builtin("ur5");
  MeasurementSet wrong = tracked(nominal, MeasurementKind::pose);
  mistakes()[0].make(wrong);
  try {
    calibrate_registered(nominal, wrong, nullptr, {}, RegistrationMode::automatic);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cal.csv: with the nominal model registered to the data, the residuals are"));
    EXPECT_THAT(e.what(), HasSubstr("read with the quaternion's scalar last"));
    EXPECT_THAT(e.what(), HasSubstr("rename the header's quaternion columns"));
  }
}

TEST(DataCheck, AMisreadVerificationFileStopsToo) {
  const Model nominal = test::builtin("ur5");
  const MeasurementSet calibration = tracked(nominal, MeasurementKind::pose);
  MeasurementSet verification = tracked(nominal, MeasurementKind::pose, 20);
  verification.source = "ver.csv";
  verification.joints *= 180 / std::numbers::pi;
  EXPECT_THAT(
      [&] { calibrate_registered(nominal, calibration, &verification, {}, RegistrationMode::automatic); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("ver.csv: registration does not converge on the data as read")));
}

// With 20 mm and 20 mrad per parameter the nominal model explains even the
// right reading poorly; registration finds the mistakes only suggestive (2 to
// 25 times better), and calibration, or its failure, decides.
TEST(DataCheck, LargeKinematicErrorsDoNotHideTheMistake) {
  const Model nominal = test::builtin("ur5");
  for (MeasurementKind kind : {MeasurementKind::pose, MeasurementKind::point}) {
    const MeasurementSet clean = tracked(nominal, kind, 40, 20e-3);
    EXPECT_NO_THROW(calibrate_registered(nominal, clean, nullptr, {}, RegistrationMode::automatic));
    for (const Mistake& m : mistakes()) {
      if (kind == MeasurementKind::point && m.reading.misreading != Misreading::degrees &&
          m.reading.misreading != Misreading::joint_sign && m.reading.misreading != Misreading::joints_reversed)
        continue;
      SCOPED_TRACE(std::string(kind_name(kind)) + ", " + m.name);
      MeasurementSet wrong = clean;
      m.make(wrong);
      EXPECT_THAT([&] { calibrate_registered(nominal, wrong, nullptr, {}, RegistrationMode::automatic); },
                  ::testing::ThrowsMessage<InputError>(HasSubstr(describe(m.reading) + " they would be")));
    }
  }
}

}  // namespace data_check_test
}  // namespace poecal
