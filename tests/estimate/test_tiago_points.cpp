// The real TIAGo with all four markers of its Qualisys body as points data
// (issue 6), built from the raw files of tests/data/tiago in a temporary folder.
#include "poecal/core/measurement.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/urdf_model.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace poecal {
namespace {

namespace fs = std::filesystem;

/// FIGAROH's joint-offset calibration on the same files: 4.23 mm held-out RMSE on 11-26.
constexpr double kFigarohHeldOut = 4.23e-3;

fs::path tiago_dir() { return fs::path(POECAL_TEST_DATA_DIR) / "tiago"; }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}

/// q1 = torso, q2..q8 = arm_1..arm_7, then the markers in the order 1, 2, 4, 3
/// (BL, BR, TL, TR), so that points 1-3 are the smr3 files' T1, T2, T3 and the
/// points data's frames are those of the pose and smr3 files.
fs::path points_file(const std::string& stem, const fs::path& folder) {
  std::ifstream in(tiago_dir() / (stem + ".csv"));
  if (!in) ADD_FAILURE() << "cannot read " << tiago_dir() / (stem + ".csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  std::vector<std::string> names{"torso_lift_joint"};
  for (int j = 1; j <= 7; ++j) names.push_back(fmt::format("arm_{}_joint", j));
  for (int marker : {1, 2, 4, 3})
    for (const char* axis : {"x", "y", "z"}) names.push_back(fmt::format("{}{}", axis, marker));
  const fs::path out_path = folder / (stem + "_points.csv");
  std::ofstream out(out_path);
  out << "q1,q2,q3,q4,q5,q6,q7,q8";
  for (int p = 1; p <= 4; ++p) out << fmt::format(",p{0}x,p{0}y,p{0}z", p);
  out << "\n";
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << f.at(column.at(names[i]));
    out << "\n";
  }
  return out_path;
}

TEST(TiagoPoints, FourMarkersCalibrateBelowFigarohOnEveryHeldOutSession) {
  const fs::path folder = fs::temp_directory_path() / "poecal_tiago_points";
  fs::create_directories(folder);
  const Model nominal =
      load_urdf((tiago_dir() / "urdf/tiago_48_schunk.urdf").string(), {"", "wrist_ft_tool_link", {}}).model;
  const MeasurementSet training =
      read_measurements(points_file("qualisys_2021-11-30_static_postures", folder).string());
  ASSERT_EQ(training.points_per_pose, 4u);
  ASSERT_EQ(training.size(), 37u);
  for (const char* session : {"qualisys_2021-11-26_static_postures", "qualisys_2021-11-30-1403_static_postures",
                              "qualisys_2021-11-30-1504_static_postures"}) {
    SCOPED_TRACE(session);
    const MeasurementSet held_out = read_measurements(points_file(session, folder).string());
    const CalibrationResult r = calibrate_registered(nominal, training, &held_out, {}, RegistrationMode::automatic);
    ASSERT_TRUE(r.registration);
    EXPECT_TRUE(r.identification.converged);
    const double registered = r.verification->before_stats.position.rms;
    const double calibrated = r.verification->after_stats.position.rms;
    EXPECT_GT(registered, 4e-3);  // tests/data/tiago/SOURCE.md: 4.3-4.9 mm with registration alone
    EXPECT_LT(calibrated, kFigarohHeldOut);
    EXPECT_LT(calibrated, 0.75 * registered);
    // The markers are virtual points of one tracked body: rigid to far below a
    // millimetre, and no pose of the real sessions is a bad one.
    EXPECT_EQ(r.calibration.rigidity.size(), 37u);
    EXPECT_TRUE(r.calibration.bad_poses.empty());
    for (double rigidity : r.verification->rigidity) EXPECT_LT(rigidity, 1e-4);
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace poecal
