// Points data (k >= 3 points of one rigid body per pose): the reader, the
// body's layout, the rigidity residual and bad poses, the ML rows against
// central differences, and smr3 as the case k = 3.
#include "poecal/core/error.hpp"
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/rigid_body.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/pipeline/option_values.hpp"

#include "poecal/pipeline/result_record.hpp"
#include "residual_rows.hpp"
#include "test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace poecal {
using pipeline::parse_noise;
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

MeasurementSet parse(std::string_view text, const std::string& source = "body.csv") {
  std::istringstream in{std::string(text)};
  return parse_measurements(in, source);
}

std::string input_error_message(std::string_view text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for\n" << text;
  return {};
}

std::string csv(const MeasurementSet& set) {
  std::ostringstream out;
  write_measurements(out, set);
  return out.str();
}

// Built by append: GCC 12 warns falsely (-Warray-bounds) on string + literal here.
std::string with_header4(std::string_view rows) {
  std::string text = "q1,q2,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z,p4x,p4y,p4z\n";
  text += rows;
  return text;
}

TEST(PointsFile, ReadsKPointsAndTheFrameOfPoints1To3) {
  const MeasurementSet set = parse(with_header4("0.1,0.2,0,0,0,0,0.1,0,0.1,0,0,0.05,0.05,0.02\n"));
  EXPECT_EQ(set.kind, MeasurementKind::points);
  EXPECT_EQ(kind_name(set.kind), "points");
  ASSERT_EQ(set.points_per_pose, 4u);
  ASSERT_EQ(set.body_point_count(), 4u);
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set.body_points(0)[3], Vec3(0.05, 0.05, 0.02));
  // smr3's frame of (p1, p2, p3): origin p1, x towards p3, z = (p3 - p1) x (p2 - p1).
  const SmrPoints t{set.body_points(0)[0], set.body_points(0)[1], set.body_points(0)[2]};
  EXPECT_LT(test::pose_distance(set.poses[0], smr_frame(t, "", 0)), 1e-15);
  EXPECT_EQ(set.poses[0].R.col(2), Vec3(0, 0, 1));
}

TEST(PointsFile, RoundTripsEveryDigit) {
  Random rng(5);
  const Model robot = test::builtin("ur5");
  const MeasurementSet set = simulate_measurements(robot, random_joints(robot, 7, rng), MeasurementKind::points,
                                                   parse_noise("gauss:1e-4,0"), rng, "body.csv", 6);
  const std::string text = csv(set);
  EXPECT_THAT(
      text, StartsWith("q1,q2,q3,q4,q5,q6,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z,p4x,p4y,p4z,p5x,p5y,p5z,p6x,p6y,p6z\n"));
  const MeasurementSet back = parse(text);
  ASSERT_EQ(back.points_per_pose, 6u);
  EXPECT_EQ(back.points, set.points);
  EXPECT_EQ(back.joints, set.joints);
  EXPECT_EQ(csv(back), text);
}

TEST(PointsFile, RowWithAnotherKThanTheHeaderNamesFileAndLine) {
  const std::string m = input_error_message(with_header4("0.1,0.2,0,0,0,0,0.1,0,0.1,0,0\n"));
  EXPECT_THAT(m, AllOf(StartsWith("body.csv:2: "), HasSubstr("expected 14 fields"), HasSubstr("4 points"),
                       HasSubstr("got 11")));
}

TEST(PointsFile, FewerThanThreePointsIsAnError) {
  const std::string m = input_error_message("q1,p1x,p1y,p1z,p2x,p2y,p2z\n0,0,0,0,1,0,0\n");
  EXPECT_THAT(m, AllOf(StartsWith("body.csv:1: column 'p2z': "), HasSubstr("at least 3 points"), HasSubstr("got 2")));
}

TEST(PointsFile, APointWithoutAllThreeCoordinatesNamesTheMissingOne) {
  const std::string m = input_error_message("q1,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z,p4x\n0,0,0,0,1,0,0,0,1,0,2\n");
  EXPECT_THAT(m, AllOf(StartsWith("body.csv:1: column 'p4y': "), HasSubstr("three columns per point")));
}

TEST(PointsFile, ColumnsInAnyOrder) {
  // Columns are found by name (docs/measurement-files.md): p3z before p3y is the same file.
  const MeasurementSet shuffled = parse("q1,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3z,p3y\n0,0,0,0,1,0,0,0,2,1\n");
  const MeasurementSet ordered = parse("q1,p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z\n0,0,0,0,1,0,0,0,1,2\n");
  EXPECT_EQ(shuffled.points, ordered.points);
  EXPECT_EQ(shuffled.points[2], Vec3(0, 1, 2));
}

TEST(PointsFile, NonNumericCoordinateNamesItsColumn) {
  const std::string m = input_error_message(with_header4("0.1,0.2,0,0,0,0,0.1,0,0.1,0,0,0.05,x,0.02\n"));
  EXPECT_THAT(m, StartsWith("body.csv:2: column 'p4y': "));
}

TEST(PointsFile, CollinearFramePointsAreRejectedWithTheLine) {
  const std::string m = input_error_message(with_header4("0.1,0.2,0,0,0,0.1,0,0,0.2,0,0,0.05,0.05,0.02\n"));
  EXPECT_THAT(m, AllOf(StartsWith("body.csv:2: "), HasSubstr("collinear")));
}

TEST(RigidBody, LayoutOfNoiseFreeDataIsTheSimulatedBody) {
  Random rng(11);
  const Model robot = test::builtin("kr500");
  const MeasurementSet set =
      simulate_measurements(robot, random_joints(robot, 20, rng), MeasurementKind::points, {}, rng, "b.csv", 5);
  const std::vector<Vec3> layout = body_layout(set);
  const std::vector<Vec3> truth = simulated_body_layout(5);
  ASSERT_EQ(layout.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT((layout[i] - truth[i]).norm(), 1e-12) << i;
  for (double r : rigidity_residuals(set, layout)) EXPECT_LT(r, 1e-12);
}

TEST(RigidBody, FitRigidRecoversAMotionAndNeverAMirror) {
  Random rng(3);
  std::vector<Vec3> body, moved, mirrored;
  const SE3 g = test::random_pose(rng);
  for (int i = 0; i < 5; ++i) {
    body.push_back(test::random_vec3(rng, 0.1));
    moved.push_back(g * body.back());
    mirrored.push_back(Vec3(-body.back().x(), body.back().y(), body.back().z()));
  }
  EXPECT_LT(test::pose_distance(fit_rigid(body, moved), g), 1e-12);
  EXPECT_NEAR(fit_rigid(body, mirrored).R.determinant(), 1.0, 1e-12);
}

TEST(RigidBody, HandComputedResidualOfOneDisplacedPoint) {
  // A 100 mm square with one corner lifted by d out of its plane. To first order
  // in d / 100 mm the best rigid fit tilts the plane to the least-squares plane of
  // the lifts (0, 0, d, 0), which leaves the saddle +-d/4 at every corner: an RMS
  // of d/4. d = 4 um keeps the second-order terms below 1e-3 of it.
  const double d = 4e-6;
  const std::vector<Vec3> body{Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.1, 0), Vec3(0, 0.1, 0)};
  std::vector<Vec3> measured = body;
  measured[2].z() += d;
  MeasurementSet set;
  set.kind = MeasurementKind::points;
  set.points_per_pose = 4;
  set.points = measured;
  set.poses.push_back(SE3{});
  const std::vector<double> r = rigidity_residuals(set, body);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], d / 4, 1e-3 * d / 4);
}

TEST(RigidBody, BadPoseRule) {
  std::vector<double> r(40, 1e-4);
  for (std::size_t k = 0; k < r.size(); ++k) r[k] += 1e-5 * static_cast<double>(k % 7);
  EXPECT_TRUE(bad_rigidity_poses(r).empty());
  r[17] = 2.5e-3;
  EXPECT_EQ(bad_rigidity_poses(r), std::vector<std::size_t>{17});
  // Noise-free data: residuals of rounding are never bad poses (the 10 um floor).
  EXPECT_TRUE(bad_rigidity_poses({1e-16, 2e-16, 1e-16, 5e-13}).empty());
}

TEST(RigidBody, CorruptedPoseIsFlaggedWithItsLine) {
  Random rng(21);
  const Model nominal = test::builtin("ur5");
  const Model actual = perturbed_robot(nominal, 4);
  MeasurementSet set = simulate_measurements(actual, random_joints(nominal, 30, rng), MeasurementKind::points,
                                             parse_noise("gauss:1e-4,0"), rng, "body.csv", 4);
  set.points[12 * 4 + 3] += Vec3(0.004, -0.002, 0.003);  // marker 4 of pose 13 moved, as by a swap
  const MeasurementSet read = parse(csv(set));           // through the file: lines as the user sees them
  const SetReport report = evaluate_set(nominal, nominal, read);
  ASSERT_EQ(report.rigidity.size(), 30u);
  ASSERT_EQ(report.bad_poses.size(), 1u);
  EXPECT_EQ(report.bad_poses[0].index, 12u);
  EXPECT_EQ(report.bad_poses[0].line, 14u);  // the header is line 1
  EXPECT_GT(report.bad_poses[0].rigidity, 1e-3);
  const std::string json = pipeline::result_json(calibrate(nominal, read, nullptr, {}));
  EXPECT_THAT(json, AllOf(HasSubstr("\"rigidity\""), HasSubstr("\"bad_poses\""), HasSubstr("\"line\": 14")));
}

/// The stacked point rows of the ML pass against central differences of the
/// body's points f(q; eta) c_i: A^T A and A^T y are those of the QR factors.
TEST(RigidBody, PointsRowsMatchCentralDifferences) {
  for (const char* robot : {"ur5", "scara"}) {
    const Model nominal = test::builtin(robot);
    const MinimalModel model(nominal);
    Random rng(8);
    const MeasurementSet data = simulate_measurements(perturbed_robot(nominal, 2), random_joints(nominal, 6, rng),
                                                      MeasurementKind::points, parse_noise("gauss:1e-4,0"), rng,
                                                      "b.csv", 5);
    Eigen::VectorXd eta(model.parameter_count());
    for (Eigen::Index k = 0; k < eta.size(); ++k) eta[k] = rng.uniform(-1e-2, 1e-2);
    detail::RowPass pass(model, data);
    detail::Accumulator acc(pass.active());
    pass.run(eta, detail::Rows::smr_points, &acc, nullptr);

    const std::vector<Vec3> c = body_layout(data);
    const auto n = static_cast<Eigen::Index>(pass.active().size());
    const auto rows = static_cast<Eigen::Index>(3 * c.size() * data.size());
    Eigen::MatrixXd A(rows, n);
    Eigen::VectorXd y(rows);
    const std::vector<int>& active = pass.active();
    Eigen::VectorXd x(n);  // the active parameters
    for (Eigen::Index j = 0; j < n; ++j) x[j] = eta[active[static_cast<std::size_t>(j)]];
    const auto m = static_cast<Eigen::Index>(3 * c.size());
    for (std::size_t k = 0; k < data.size(); ++k) {
      const auto q = data.joints.col(static_cast<Eigen::Index>(k));
      // The body's points f(q; eta) c_i, stacked, as a function of the active parameters.
      const auto points = [&](const Eigen::VectorXd& active_eta) {
        Eigen::VectorXd e = eta;
        for (Eigen::Index j = 0; j < n; ++j) e[active[static_cast<std::size_t>(j)]] = active_eta[j];
        const SE3 g = model.forward_kinematics(q, e);
        Eigen::VectorXd p(m);
        for (std::size_t i = 0; i < c.size(); ++i) p.segment<3>(static_cast<Eigen::Index>(3 * i)) = g * c[i];
        return p;
      };
      const auto r0 = static_cast<Eigen::Index>(k) * m;
      A.middleRows(r0, m) = central_differences(points, x, VectorMinus{}, m);
      const SE3 f = model.forward_kinematics(q, eta);
      for (std::size_t i = 0; i < c.size(); ++i)
        y.segment<3>(r0 + static_cast<Eigen::Index>(3 * i)) = data.body_points(k)[i] - f * c[i];
    }
    const Eigen::MatrixXd R = acc.qr().R();
    const Eigen::MatrixXd normal = R.transpose() * R, fd_normal = A.transpose() * A;
    EXPECT_LT((normal - fd_normal).norm(), 1e-7 * fd_normal.norm()) << robot;
    const Eigen::VectorXd rhs = R.transpose() * acc.qr().z(), fd_rhs = A.transpose() * y;
    EXPECT_LT((rhs - fd_rhs).norm(), 1e-7 * fd_rhs.norm()) << robot;
    EXPECT_NEAR(acc.qr().sum_of_squares(), y.squaredNorm(), 1e-12 * y.squaredNorm());
  }
}

/// smr3 data read as points with k = 3 (the same numbers under the p1x..p3z
/// header) is the same problem: the same eta to the last bit.
TEST(RigidBody, ThreePointsEqualSmr3) {
  for (const char* robot : {"ur5", "kr500"}) {
    const Model nominal = test::builtin(robot);
    const test::Scenario s = test::simulate(nominal, MeasurementKind::smr3, parse_noise("smr:2.5e-5"), 9);
    std::string text = csv(s.calibration);
    const std::string smr_columns = "t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z";
    text.replace(text.find(smr_columns), smr_columns.size(), "p1x,p1y,p1z,p2x,p2y,p2z,p3x,p3y,p3z");
    const MeasurementSet smr = parse(csv(s.calibration)), points = parse(text);
    ASSERT_EQ(points.kind, MeasurementKind::points);
    for (Method method : {Method::ml, Method::mim, Method::tim}) {
      IdentificationOptions options;
      options.method = method;
      const CalibrationResult a = calibrate(nominal, smr, &s.verification, options);
      const CalibrationResult b = calibrate(nominal, points, &s.verification, options);
      EXPECT_EQ(a.identification.eta, b.identification.eta) << robot << " " << method_name(method);
      EXPECT_EQ(a.identification.iterations.size(), b.identification.iterations.size());
      EXPECT_EQ(a.verification->after_stats.position.rms, b.verification->after_stats.position.rms);
      EXPECT_EQ(a.identification.sigma_position, b.identification.sigma_position);
      EXPECT_EQ(a.calibration.rigidity, b.calibration.rigidity);
    }
  }
}

TEST(RigidBody, NoisyPointsCalibrateBetterWithMorePoints) {
  // Every point is a measurement: 6 points of the same noise pin the model
  // down better than 3 (the verification error is the model's own).
  const Model nominal = test::builtin("ur5");
  double rms[2] = {0, 0};
  for (int trial = 0; trial < 3; ++trial)
    for (int which = 0; which < 2; ++which) {
      Random rng(100 + static_cast<std::uint64_t>(trial));
      const Model actual = perturbed_robot(nominal, 200 + static_cast<std::uint64_t>(trial));
      const Eigen::MatrixXd q = random_joints(nominal, 30, rng), qv = random_joints(nominal, 20, rng);
      const MeasurementSet cal = simulate_measurements(actual, q, MeasurementKind::points, parse_noise("gauss:2e-4,0"),
                                                       rng, "c.csv", which == 0 ? 3 : 8);
      const MeasurementSet ver = simulate_measurements(actual, qv, MeasurementKind::pose, {}, rng, "v.csv");
      rms[which] += calibrate(nominal, cal, &ver, {}).verification->after_stats.position.rms;
    }
  EXPECT_LT(rms[1], rms[0]);
}

}  // namespace
}  // namespace poecal
