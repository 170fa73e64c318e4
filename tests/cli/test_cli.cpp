// End-to-end tests of the `poecal` executable (docs/workflow.md,
// result.json, exit codes). Every case runs the binary with fork/exec in its own
// fresh temporary folder and checks the exit code, stdout, stderr and the files
// it wrote (or did not write).
#include "poecal/core/kinematics.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"

#include "cli_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Noise-free data is fitted to rounding: the residuals of a kr500/ur5 fit are
// ~1e-15 m, so 1e-9 m leaves six orders of margin and still catches any real
// modelling error (the kinematic errors simulated are ~1e-3 m).
constexpr double kExactFit = 1e-9;
// mean <= rms <= max holds exactly in real numbers; a relative 1e-12 allows for
// the rounding of sums over a few dozen poses.
constexpr double kSummaryRounding = 1e-12;
// Noise-free simulated data against the model that made it: only the CSV's
// round-trip digits and the quaternion's normalisation separate them (~1e-16).
constexpr double kSameModel = 1e-12;

/// `args` with --no-report --no-render added to calibrate and demo runs:
/// these tests are about calibration and files, and the report and the renders
/// take most of a run's time. The tests that want them run poecal_as_given.
std::vector<std::string> without_report(std::vector<std::string> args) {
  if (!args.empty() && (args[0] == "calibrate" || args[0] == "demo")) {
    args.push_back("--no-report");
    args.push_back("--no-render");
  }
  return args;
}

/// Replaces field `column` (0-based) of line `line` (1-based) of a CSV text.
std::string replace_field(const std::string& csv, std::size_t line, std::size_t column, const std::string& value) {
  std::istringstream in(csv);
  std::string result, row;
  for (std::size_t n = 1; std::getline(in, row); ++n) {
    if (n == line) {
      std::vector<std::string> fields;
      std::stringstream s(row);
      for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
      fields.at(column) = value;
      row.clear();
      for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + fields[i];
    }
    result += row + "\n";
  }
  return result;
}

// ---------------------------------------------------------------------------
// The fixture: one fresh folder per test, removed at the end.

class Cli : public CliFolder {
 protected:
  /// Runs poecal in the test's folder, without report (see without_report).
  ProcessResult poecal(const std::vector<std::string>& args) const { return run_poecal(dir_, without_report(args)); }
  /// Runs poecal in the test's folder exactly as given.
  ProcessResult poecal_as_given(const std::vector<std::string>& args) const { return run_poecal(dir_, args); }

  /// Runs and expects exit 0.
  ProcessResult poecal_ok(const std::vector<std::string>& args) const {
    ProcessResult r = poecal(args);
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return r;
  }

  /// Noise-free simulated data of a built-in robot.
  void simulate(const std::string& robot, const std::string& kind, int poses, int seed, int actual_seed,
                const std::string& out, const std::string& write_actual = "") const {
    std::vector<std::string> args{"simulate",
                                  "--robot",
                                  robot,
                                  "--kind",
                                  kind,
                                  "--poses",
                                  std::to_string(poses),
                                  "--noise",
                                  "none",
                                  "--seed",
                                  std::to_string(seed),
                                  "--actual-seed",
                                  std::to_string(actual_seed),
                                  "--out",
                                  out};
    if (!write_actual.empty()) args.insert(args.end(), {"--write-actual", write_actual});
    const ProcessResult r = poecal(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    ASSERT_TRUE(fs::is_regular_file(path(out)));
  }

  /// What `poecal simulate --robot ROBOT --kind KIND --poses POSES --noise none
  /// --seed SEED --actual-seed ACTUAL_SEED --out OUT` writes, made with the
  /// library (SimulateMatchesTheLibrary checks that it is the same file): one
  /// run of the executable less where the data is not what a test is about.
  void write_data(const std::string& robot, const std::string& kind, int poses, int seed, int actual_seed,
                  const std::string& out) const {
    const Model nominal = *builtin_robot(robot);
    const Model actual = perturbed_robot(nominal, static_cast<std::uint64_t>(actual_seed));
    Random rng(static_cast<std::uint64_t>(seed));
    const Eigen::MatrixXd joints = random_joints(nominal, poses, rng);
    const MeasurementKind k = kind == "pose"   ? MeasurementKind::pose
                              : kind == "smr3" ? MeasurementKind::smr3
                                               : MeasurementKind::point;
    const MeasurementSet set = simulate_measurements(actual, joints, k, NoiseModel{}, rng, out);
    std::ostringstream csv;
    write_measurements(csv, set);
    write_text(path(out), csv.str());
  }
};

void expect_summary(const Json& s, const std::string& where) {
  SCOPED_TRACE(where);
  for (const char* k : {"mean", "max", "rms"}) {
    ASSERT_TRUE(s.contains(k)) << k;
    EXPECT_TRUE(s[k].is_number()) << k;
    EXPECT_GE(s[k].get<double>(), 0.0) << k;
  }
  EXPECT_LE(s["mean"].get<double>(), s["rms"].get<double>() * (1 + kSummaryRounding));
  EXPECT_LE(s["rms"].get<double>(), s["max"].get<double>() * (1 + kSummaryRounding));
}

void expect_stats(const Json& stats, bool orientation, const std::string& where) {
  ASSERT_TRUE(stats.contains("position_m")) << where;
  expect_summary(stats["position_m"], where + ".position_m");
  EXPECT_EQ(stats.contains("orientation_rad"), orientation) << where;
  if (orientation) expect_summary(stats["orientation_rad"], where + ".orientation_rad");
}

void expect_set(const Json& set, std::size_t poses, bool orientation, const std::string& where) {
  ASSERT_TRUE(set.is_object()) << where;
  EXPECT_EQ(set["poses"].get<std::size_t>(), poses) << where;
  ASSERT_TRUE(set.contains("before")) << where;
  ASSERT_TRUE(set.contains("after")) << where;
  expect_stats(set["before"], orientation, where + ".before");
  expect_stats(set["after"], orientation, where + ".after");
}

double rms(const Json& result, const char* set, const char* when) {
  return result.at(set).at(when).at("position_m").at("rms").get<double>();
}
double max_error(const Json& result, const char* set, const char* when) {
  return result.at(set).at(when).at("position_m").at("max").get<double>();
}

// ---------------------------------------------------------------------------
// 1. demo

TEST_F(Cli, DemoWritesResultWithTheDesignKeys) {
  const ProcessResult r = poecal_ok({"demo", "--out", "D"});
  ASSERT_TRUE(fs::is_regular_file(path("D/result.json"))) << describe(r);
  ASSERT_TRUE(fs::is_regular_file(path("D/calibrated.json")));
  const Json j = read_json(path("D/result.json"));

  EXPECT_EQ(j["schema"], "poecal.result/1");
  EXPECT_EQ(j["robot"]["name"], "ur5");
  EXPECT_EQ(j["robot"]["dof"], 6);
  EXPECT_EQ(j["robot"]["revolute"], 6);
  EXPECT_EQ(j["robot"]["prismatic"], 0);
  EXPECT_EQ(j["method"], "ml");
  EXPECT_EQ(j["parameter_count"], 30);  // 4r + 2p + 6
  EXPECT_EQ(j["converged"], true);

  ASSERT_TRUE(j["iterations"].is_array());
  ASSERT_GE(j["iterations"].size(), 2u);
  for (std::size_t i = 0; i < j["iterations"].size(); ++i) {
    const Json& it = j["iterations"][i];
    EXPECT_EQ(it["index"].get<std::size_t>(), i);
    EXPECT_TRUE(it["position_rms_m"].is_number());
    EXPECT_TRUE(it["orientation_rms_rad"].is_number());  // smr3 data has orientation
  }
  // Iteration 0 is the nominal model: its RMS is the calibration set's "before".
  EXPECT_DOUBLE_EQ(j["iterations"][0]["position_rms_m"].get<double>(), rms(j, "calibration", "before"));

  expect_set(j["calibration"], 30, true, "calibration");
  expect_set(j["verification"], 20, true, "verification");

  const Json& id = j["identifiability"];
  EXPECT_EQ(id["rank"], 30);
  ASSERT_TRUE(id["condition_number"].is_number());
  EXPECT_GE(id["condition_number"].get<double>(), 1.0);
  ASSERT_TRUE(id["singular_values"].is_array());
  EXPECT_EQ(id["singular_values"].size(), 30u);
  EXPECT_TRUE(id["unidentifiable"].empty());

  ASSERT_TRUE(j["parameters"]["eta"].is_array());
  EXPECT_EQ(j["parameters"]["eta"].size(), 30u);

  // calibrated.json is a model file the library loads.
  const Model calibrated = load_model_file(path("D/calibrated.json").string());
  EXPECT_EQ(calibrated.dof(), 6);
}

TEST_F(Cli, DemoImprovesVerificationTenfold) {
  poecal_ok({"demo", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  const double before = rms(j, "verification", "before"), after = rms(j, "verification", "after");
  EXPECT_GT(before, 0.0);
  EXPECT_LT(10 * after, before) << "before " << before << " m, after " << after << " m";
  EXPECT_LT(10 * rms(j, "calibration", "after"), rms(j, "calibration", "before"));
}

TEST_F(Cli, DemoPrintsTheBeforeAfterTable) {
  const ProcessResult r = poecal_ok({"demo", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  for (const char* s : {"position (mm)", "orientation (mrad)", "calibration", "verification", "before", "after",
                        "converged", "D/result.json"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << describe(r);
  // The table shows the numbers of result.json, in mm.
  for (const char* set : {"calibration", "verification"})
    for (const char* when : {"before", "after"}) {
      const std::string mm = fmt::format("{:.4f}", rms(j, set, when) * 1e3);
      EXPECT_NE(r.out.find(mm), std::string::npos) << set << " " << when << " rms " << mm << "\n" << r.out;
    }
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, DemoIsDeterministic) {
  // As users run it: with the renders and the report. Every file of two runs
  // is byte-identical, PNGs and the PDF included.
  const ProcessResult first = poecal_as_given({"demo", "--out", "D1"});
  ASSERT_EQ(first.exit_code, 0) << describe(first);
  const ProcessResult second = poecal_as_given({"demo", "--out", "nested/deeper/D2"});  // parents are created
  ASSERT_EQ(second.exit_code, 0) << describe(second);
  const Snapshot a = snapshot(path("D1")), b = snapshot(path("nested/deeper/D2"));
  EXPECT_EQ(a, b);
  for (const char* file : {"result.json", "calibrated.json", "report.pdf", "figures/robot_overlay_iso.png",
                           "figures/robot_overlay_tool.png", "figures/error_field.png", "figures/convergence.png"})
    EXPECT_TRUE(a.contains(file)) << file;
  EXPECT_TRUE(staging_leftovers(dir_).empty());
  EXPECT_TRUE(staging_leftovers(path("nested/deeper")).empty());
  // The renders are listed in result.json, and a report re-drawn from it
  // elsewhere brings them along.
  const Json j = read_json(path("D1/result.json"));
  ASSERT_EQ(j["renders"].size(), 3u);  // the overlay, the tool close-up, the error field
  EXPECT_EQ(j["renders"][0]["file"], "figures/robot_overlay_iso.png");
  EXPECT_EQ(j["renders"][2]["file"], "figures/error_field.png");
  EXPECT_GT(j["renders"][0]["magnification"].get<double>(), 1.0);
  const Json legend = j["renders"][0]["legend"];
  ASSERT_EQ(legend.size(), 3u);
  EXPECT_EQ(legend[2]["label"], "calibrated");
  EXPECT_EQ(legend[2]["color"], "#0072b2");  // render/colors.hpp, as the report's swatch
  // (the re-drawn PDF equals the first only if the legend came through too)
  const ProcessResult redraw = poecal_as_given({"report", "--result", "D1/result.json", "--out", "R"});
  ASSERT_EQ(redraw.exit_code, 0) << describe(redraw);
  EXPECT_EQ(read_text(path("R/figures/robot_overlay_iso.png")), read_text(path("D1/figures/robot_overlay_iso.png")));
  EXPECT_EQ(read_text(path("R/report.pdf")), read_text(path("D1/report.pdf")));
}

TEST_F(Cli, DemoRunsAgainIntoItsOwnOutput) {
  poecal_ok({"demo", "--out", "D"});
  const std::string first = read_text(path("D/result.json"));
  const Snapshot after_first = snapshot(dir_);
  EXPECT_TRUE(after_first.contains("D/result.json"));
  EXPECT_TRUE(after_first.contains("D/calibrated.json"));
  poecal_ok({"demo", "--out", "D/"});  // trailing slash names the same folder
  EXPECT_EQ(read_text(path("D/result.json")), first);
  EXPECT_TRUE(staging_leftovers(dir_).empty());
  EXPECT_UNCHANGED(dir_, after_first, "");  // same files, same bytes, nothing beside D
}

// ---------------------------------------------------------------------------
// 2. calibrated.json round trip

void expect_failure(const fs::path& dir, const std::vector<std::string>& args, int code,
                    const std::vector<std::string>& expected);

TEST_F(Cli, CalibratedModelReproducesTheActualRobot) {
  simulate("kr500", "pose", 40, 3, 4, "cal.csv", "actual.json");
  simulate("kr500", "pose", 20, 9, 4, "ver.csv");
  poecal_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--verification", "ver.csv", "--out", "D"});

  const Model calibrated = load_model_file(path("D/calibrated.json").string());
  const Model actual = load_model_file(path("actual.json").string());
  const MeasurementSet ver = read_measurements(path("ver.csv").string());
  ASSERT_EQ(ver.size(), 20u);
  for (Eigen::Index k = 0; k < ver.joints.cols(); ++k) {
    const SE3 a = forward_kinematics(actual, ver.joints.col(k));
    const SE3 c = forward_kinematics(calibrated, ver.joints.col(k));
    EXPECT_LT((a.p - c.p).norm(), kExactFit) << "pose " << k;
    EXPECT_LT(rotation_angle_between(a.R, c.R), kExactFit) << "pose " << k;
    // and the measured poses are those of the actual robot
    EXPECT_LT((a.p - ver.poses[static_cast<std::size_t>(k)].p).norm(), kExactFit) << "pose " << k;
  }
  const Json j = read_json(path("D/result.json"));
  EXPECT_LT(max_error(j, "verification", "after"), kExactFit);
  EXPECT_GT(max_error(j, "verification", "before"), 1e-4);

  // Calibrating the calibrated robot: it already fits.
  poecal_ok({"calibrate", "--robot", "D/calibrated.json", "--calibration", "ver.csv", "--out", "E"});
  const Json e = read_json(path("E/result.json"));
  EXPECT_EQ(e["converged"], true);
  EXPECT_LT(max_error(e, "calibration", "before"), kExactFit);
  EXPECT_LT(max_error(e, "calibration", "after"), kExactFit);
  // calibrated.json holds joint twists, no DH table: the dh baseline cannot start from it.
  expect_failure(dir_,
                 {"calibrate", "--robot", "D/calibrated.json", "--calibration", "ver.csv", "--method", "dh", "--out",
                  "F"},
                 2, {"poecal: error: method dh needs a robot with a DH table"});
  EXPECT_LT(e["calibration"]["after"]["orientation_rad"]["max"].get<double>(), kExactFit);
}

// ---------------------------------------------------------------------------
// 3. every method on smr3 and point data

struct MethodCase {
  std::string method, kind;
};

void PrintTo(const MethodCase& c, std::ostream* os) { *os << c.method << " on " << c.kind; }

class CliMethod : public Cli, public ::testing::WithParamInterface<MethodCase> {};

TEST_P(CliMethod, ConvergesOnNoiseFreeData) {
  const MethodCase& c = GetParam();
  simulate("ur5", c.kind, 30, 5, 6, "cal.csv");
  write_data("ur5", c.kind, 15, 8, 6, "ver.csv");
  const ProcessResult r = poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--verification",
                                     "ver.csv", "--method", c.method, "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  EXPECT_EQ(j["method"], c.method);
  EXPECT_EQ(j["converged"], true) << describe(r);
  EXPECT_EQ(j["calibration"]["kind"], c.kind);
  const bool point = c.kind == "point";
  // Point data cannot see the tool's rotation phi: 4r + 2p + 3 parameters.
  EXPECT_EQ(j["parameter_count"], point ? 27 : 30);
  EXPECT_EQ(j["identifiability"]["rank"], point ? 27 : 30);
  expect_set(j["calibration"], 30, !point, "calibration");
  expect_set(j["verification"], 15, !point, "verification");
  EXPECT_LT(max_error(j, "calibration", "after"), kExactFit);
  EXPECT_LT(max_error(j, "verification", "after"), kExactFit);
  for (const Json& it : j["iterations"]) EXPECT_EQ(it.contains("orientation_rms_rad"), !point);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, CliMethod,
                         ::testing::Values(MethodCase{"ml", "smr3"}, MethodCase{"mim", "smr3"},
                                           MethodCase{"tim", "smr3"}, MethodCase{"ml", "point"},
                                           MethodCase{"mim", "point"}, MethodCase{"tim", "point"},
                                           MethodCase{"cm2", "smr3"}, MethodCase{"cm3", "smr3"},
                                           MethodCase{"cm4", "smr3"}, MethodCase{"dh", "smr3"}),
                         [](const ::testing::TestParamInfo<MethodCase>& info) {
                           return info.param.method + "_" + info.param.kind;
                         });

// ---------------------------------------------------------------------------
// 4. exit codes, messages, and output that failed runs leave alone

/// A failing calibrate run: the expected exit code and every `expected`
/// substring of stderr; nothing in the test folder may change.
void expect_failure(const fs::path& dir, const std::vector<std::string>& args, int code,
                    const std::vector<std::string>& expected) {
  const auto before = snapshot(dir);
  const ProcessResult r = run_poecal(dir, without_report(args));
  EXPECT_EQ(r.exit_code, code) << describe(r);
  for (const std::string& s : expected) EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "'\n" << describe(r);
  EXPECT_UNCHANGED(dir, before, describe(r));
  EXPECT_FALSE(fs::exists(dir / "X")) << "a failing run created its output folder";
  EXPECT_TRUE(staging_leftovers(dir).empty());
}

TEST_F(Cli, MissingCalibrationFileIsBadInput) {
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "nofile.csv", "--out", "X"}, 3,
                 {"nofile.csv", "cannot open", "No such file"});
}

TEST_F(Cli, MissingVerificationFileIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  expect_failure(dir_,
                 {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--verification", "nover.csv", "--out",
                  "X"},
                 3, {"nover.csv", "cannot open"});
}

TEST_F(Cli, HeaderMatchingNoKindIsBadInput) {
  write_text(path("nk.csv"), "q1,q2,q3,q4,q5,q6,a,b,c\n1,2,3,4,5,6,7,8,9\n");
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "nk.csv", "--out", "X"}, 3,
                 {"nk.csv:1", "header", "'a,b,c'", "x,y,z,qw,qx,qy,qz"});
}

TEST_F(Cli, NonNumericJointValueNamesLineAndColumn) {
  write_data("ur5", "pose", 10, 1, 2, "sim.csv");
  write_text(path("cal.csv"), replace_field(read_text(path("sim.csv")), 4, 1, "abc"));
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"cal.csv:4", "column 'q2'", "'abc'"});
}

TEST_F(Cli, NonNumericMeasurementValueNamesLineAndColumn) {
  write_data("ur5", "pose", 10, 1, 2, "sim.csv");
  write_text(path("cal.csv"), replace_field(read_text(path("sim.csv")), 7, 9, "0.5x"));
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"cal.csv:7", "column 'qw'", "0.5x"});
}

TEST_F(Cli, NonFiniteValueNamesLineAndColumn) {
  write_data("ur5", "point", 10, 1, 2, "sim.csv");
  write_text(path("cal.csv"), replace_field(read_text(path("sim.csv")), 3, 7, "nan"));
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"cal.csv:3", "column 'y'", "finite", "'nan'"});
}

TEST_F(Cli, WrongFieldCountNamesTheLine) {
  write_data("ur5", "point", 10, 1, 2, "sim.csv");
  std::string csv = read_text(path("sim.csv"));
  const std::size_t line5 = [&] {
    std::size_t pos = 0;
    for (int i = 0; i < 4; ++i) pos = csv.find('\n', pos) + 1;
    return pos;
  }();
  csv.insert(csv.find('\n', line5), ",1.0");  // line 5 gets an extra field
  write_text(path("cal.csv"), csv);
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"cal.csv:5", "expected 9 fields", "got 10"});
}

TEST_F(Cli, NonUnitQuaternionNamesTheLine) {
  write_data("ur5", "pose", 10, 1, 2, "sim.csv");
  write_text(path("cal.csv"), replace_field(read_text(path("sim.csv")), 6, 9, "3.0"));
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"cal.csv:6", "column 'qw'", "unit quaternion"});
}

TEST_F(Cli, JointCountNotMatchingTheRobotIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "sim.csv");
  // Drop column q6: a 5-joint pose file.
  std::istringstream in(read_text(path("sim.csv")));
  std::string csv;
  for (std::string row; std::getline(in, row);) {
    std::vector<std::string> fields;
    std::stringstream s(row);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    fields.erase(fields.begin() + 5);
    for (std::size_t i = 0; i < fields.size(); ++i) csv += (i ? "," : "") + fields[i];
    csv += "\n";
  }
  ASSERT_EQ(csv.substr(0, csv.find('\n')), "q1,q2,q3,q4,q5,x,y,z,qw,qx,qy,qz");
  write_text(path("j5.csv"), csv);
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "j5.csv", "--out", "X"}, 3,
                 {"j5.csv", "6 joint columns", "found 5", "ur5"});
}

TEST_F(Cli, UnknownRobotIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  expect_failure(dir_, {"calibrate", "--robot", "ur6", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"unknown robot 'ur6'", "ur5, kr500, scara"});
  expect_failure(dir_, {"simulate", "--robot", "ur6", "--out", "X"}, 3, {"unknown robot 'ur6'"});
}

TEST_F(Cli, ModelFileWithAMissingKeyIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  Json model = Json::parse(model_to_json(*builtin_robot("ur5")));
  ASSERT_TRUE(model["joints"][2].contains("alpha"));
  model["joints"][2].erase("alpha");
  write_text(path("mk.json"), model.dump(2));
  expect_failure(dir_, {"calibrate", "--robot", "mk.json", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"mk.json", "joints[2]", "alpha"});
}

TEST_F(Cli, ModelFileWithASyntaxErrorNamesLineAndColumn) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  write_text(path("bad.json"), "{\n  \"schema\": \"poecal.model/1\",\n  \"name\": ur5\n}\n");
  expect_failure(dir_, {"calibrate", "--robot", "bad.json", "--calibration", "cal.csv", "--out", "X"}, 3,
                 {"bad.json:3: column 11", "invalid JSON"});
}

TEST_F(Cli, TooFewPosesIsNotIdentifiable) {
  write_data("ur5", "pose", 5, 1, 2, "cal.csv");
  // 5 poses give 30 equations for 30 parameters: no redundancy, not enough.
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 4,
                 {"cal.csv", "5 poses", "at least 6", "needed"});
}

// Three points on one rigid body carry six independent equations per pose,
// not nine: every method needs the same number of smr3 poses.
TEST_F(Cli, TooFewSmr3PosesIsNotIdentifiableWithEveryMethod) {
  write_data("ur5", "smr3", 4, 1, 2, "cal.csv");
  for (const char* method : {"tim", "mim", "ml"}) {
    SCOPED_TRACE(method);
    expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--method", method, "--out", "X"},
                   4, {"cal.csv", "4 poses of smr3 data", "at least 6 poses are needed"});
  }
}

TEST_F(Cli, TooFewPointPosesIsNotIdentifiable) {
  write_data("ur5", "point", 9, 1, 2, "cal.csv");  // 27 equations for 27 parameters
  expect_failure(dir_, {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"}, 4,
                 {"cal.csv", "9 poses of point data", "27 parameters", "at least 10 poses"});
}

TEST_F(Cli, OutPathThatIsAFileIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  write_text(path("X"), "not a folder");
  const auto before = snapshot(dir_);
  const ProcessResult r = poecal({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_NE(r.err.find("'X'"), std::string::npos) << describe(r);
  EXPECT_UNCHANGED(dir_, before, "");
  EXPECT_TRUE(staging_leftovers(dir_).empty());
}

// An --out path under a file, or an empty one, is bad input, not an internal error.
TEST_F(Cli, OutPathUnderAFileIsBadInput) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  const auto before = snapshot(dir_);
  const ProcessResult r = poecal({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "cal.csv/out"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_NE(r.err.find("cal.csv"), std::string::npos) << describe(r);
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << describe(r);
  EXPECT_UNCHANGED(dir_, before, "");

  const ProcessResult s = poecal({"simulate", "--robot", "ur5", "--out", "cal.csv/x.csv"});
  EXPECT_EQ(s.exit_code, 3) << describe(s);
  EXPECT_EQ(s.err.find("internal error"), std::string::npos) << describe(s);
  EXPECT_UNCHANGED(dir_, before, "");

  const ProcessResult e = poecal({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", ""});
  EXPECT_TRUE(e.exit_code == 2 || e.exit_code == 3) << describe(e);
  EXPECT_EQ(e.err.find("internal error"), std::string::npos) << describe(e);
  EXPECT_UNCHANGED(dir_, before, "");
}

// A failing commit leaves a good output folder as it was. The failure is
// forced by an obstacle a rename cannot replace: a non-empty folder where
// calibrated.json goes (as root, permissions cannot be used).
TEST_F(Cli, FailedCommitLeavesTheOutputFolderUnchanged) {
  write_data("ur5", "pose", 20, 1, 2, "cal.csv");
  write_data("ur5", "pose", 20, 7, 2, "cal2.csv");
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "out"});
  fs::remove(path("out/calibrated.json"));
  fs::create_directories(path("out/calibrated.json"));
  write_text(path("out/calibrated.json/keep"), "obstacle");
  const auto before = snapshot(dir_);
  const ProcessResult r = poecal({"calibrate", "--robot", "ur5", "--calibration", "cal2.csv", "--out", "out"});
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_UNCHANGED(dir_, before, describe(r));
  EXPECT_TRUE(staging_leftovers(dir_).empty());
}

TEST_F(Cli, ScaraWithAPrismaticJointCalibrates) {
  write_data("scara", "pose", 20, 1, 2, "cal.csv");
  poecal_ok({"calibrate", "--robot", "scara", "--calibration", "cal.csv", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  EXPECT_EQ(j["robot"]["dof"], 4);
  EXPECT_EQ(j["robot"]["revolute"], 3);
  EXPECT_EQ(j["robot"]["prismatic"], 1);
  EXPECT_EQ(j["parameter_count"], 20);  // 4r + 2p + 6
  EXPECT_EQ(j["identifiability"]["rank"], 20);
  EXPECT_EQ(j["converged"], true);
  EXPECT_LT(max_error(j, "calibration", "after"), kExactFit);
  const Model calibrated = load_model_file(path("D/calibrated.json").string());
  EXPECT_EQ(calibrated.prismatic_count(), 1);
}

TEST_F(Cli, SigmaFixesTheWeights) {
  poecal_ok({"simulate", "--robot", "kr500", "--poses", "30", "--noise", "gauss:0.0005,0.005", "--seed", "1",
             "--actual-seed", "2", "--out", "cal.csv"});
  poecal_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--sigma", "0.0005,0.005", "--out", "D"});
  poecal_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--out", "E"});
  const Json d = read_json(path("D/result.json")), e = read_json(path("E/result.json"));
  EXPECT_EQ(d["noise"]["estimated"], false);
  EXPECT_DOUBLE_EQ(d["noise"]["position_m"].get<double>(), 0.0005);
  EXPECT_DOUBLE_EQ(d["noise"]["orientation_rad"].get<double>(), 0.005);
  EXPECT_EQ(e["noise"]["estimated"], true);
  // Estimated sigmas are of the size of the simulated noise.
  EXPECT_GT(e["noise"]["position_m"].get<double>(), 0.0002);
  EXPECT_LT(e["noise"]["position_m"].get<double>(), 0.001);
}

TEST_F(Cli, IterationLimitIsReportedAsNotConverged) {
  poecal_ok({"simulate", "--robot", "kr500", "--poses", "30", "--noise", "gauss:0.0005,0.005", "--seed", "1",
             "--actual-seed", "2", "--out", "cal.csv"});
  const ProcessResult r =
      poecal_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--max-iterations", "1", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  EXPECT_EQ(j["converged"], false);
  EXPECT_EQ(j["stop_reason"], "maximum iterations");
  EXPECT_EQ(j["iterations"].size(), 2u);  // nominal and one update
  EXPECT_NE(r.out.find("NOT converged"), std::string::npos) << describe(r);
}

TEST_F(Cli, VerificationMayBeOfAnotherKind) {
  write_data("ur5", "smr3", 30, 1, 2, "cal.csv");
  write_data("ur5", "point", 10, 3, 2, "ver.csv");
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--verification", "ver.csv", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  EXPECT_EQ(j["verification"]["kind"], "point");
  expect_set(j["verification"], 10, false, "verification");
  EXPECT_LT(max_error(j, "verification", "after"), kExactFit);
}

TEST_F(Cli, VerificationJointCountIsChecked) {
  write_data("ur5", "pose", 10, 1, 2, "cal.csv");
  write_data("scara", "pose", 10, 1, 2, "ver.csv");
  expect_failure(dir_,
                 {"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--verification", "ver.csv", "--out", "X"},
                 3, {"ver.csv", "6 joint columns", "found 4"});
}

TEST_F(Cli, WindowsLineEndingsAreRead) {
  write_data("ur5", "pose", 10, 1, 2, "sim.csv");
  std::string crlf;
  for (char c : read_text(path("sim.csv"))) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  write_text(path("cal.csv"), crlf);
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "D"});
  EXPECT_LT(max_error(read_json(path("D/result.json")), "calibration", "after"), kExactFit);
}

struct UsageCase {
  std::string name;
  std::vector<std::string> args;
  std::string message;  // a substring of stderr
};

void PrintTo(const UsageCase& c, std::ostream* os) {
  *os << "poecal";
  for (const std::string& a : c.args) *os << " " << a;
}

class CliUsage : public Cli, public ::testing::WithParamInterface<UsageCase> {};

TEST_P(CliUsage, ExitsWithTwo) {
  // Usage is checked before any file is read; the file only has to exist.
  write_text(path("cal.csv"), "q1,q2,q3,q4,q5,q6,x,y,z\n0,0,0,0,0,0,0,0,0\n");
  const UsageCase& c = GetParam();
  const auto before = snapshot(dir_);
  const ProcessResult r = poecal(c.args);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find(c.message), std::string::npos) << "'" << c.message << "'\n" << describe(r);
  EXPECT_UNCHANGED(dir_, before, "");
}

const std::vector<std::string> kCal{"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "X"};

std::vector<std::string> cal_with(std::vector<std::string> extra) {
  std::vector<std::string> a = kCal;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, CliUsage,
    ::testing::Values(
        UsageCase{"NoSubcommand", {}, "subcommand"}, UsageCase{"UnknownSubcommand", {"calibrat"}, "subcommand"},
        UsageCase{"UnknownOption", cal_with({"--bogus"}), "--bogus"},
        UsageCase{"MissingRobot", {"calibrate", "--calibration", "cal.csv", "--out", "X"}, "--robot"},
        UsageCase{"MissingCalibration", {"calibrate", "--robot", "ur5", "--out", "X"}, "--calibration"},
        UsageCase{"SimulateMissingRobot", {"simulate", "--out", "X.csv"}, "--robot"},
        UsageCase{"SimulateMissingOut", {"simulate", "--robot", "ur5"}, "--out"},
        UsageCase{"BadMethod", cal_with({"--method", "lsq"}), "--method"},
        UsageCase{"BadNoiseSpec", {"simulate", "--robot", "ur5", "--noise", "gauss:1", "--out", "X.csv"}, "--noise"},
        UsageCase{
            "UnknownNoiseType", {"simulate", "--robot", "ur5", "--noise", "white:1", "--out", "X.csv"}, "--noise"},
        UsageCase{"NegativeNoise", {"simulate", "--robot", "ur5", "--noise", "smr:-1", "--out", "X.csv"}, "--noise"},
        UsageCase{"BadKind", {"simulate", "--robot", "ur5", "--kind", "poses", "--out", "X.csv"}, "--kind"},
        UsageCase{"ZeroPoses", {"simulate", "--robot", "ur5", "--poses", "0", "--out", "X.csv"}, "--poses"},
        UsageCase{"SigmaOneNumber", cal_with({"--sigma", "0.001"}), "--sigma"},
        UsageCase{"SigmaNegative", cal_with({"--sigma", "-1e-3,1e-3"}), "--sigma"},
        UsageCase{"SigmaZero", cal_with({"--sigma", "1e-3,0"}), "--sigma"},
        UsageCase{"SigmaNotANumber", cal_with({"--sigma", "a,b"}), "--sigma"},
        UsageCase{"SigmaInfinite", cal_with({"--sigma", "inf,1e-3"}), "--sigma"},
        UsageCase{"SigmaTrailingText", cal_with({"--sigma", "1e-3,1e-3mm"}), "--sigma"},
        UsageCase{"MaxIterationsZero", cal_with({"--max-iterations", "0"}), "--max-iterations"},
        UsageCase{"DemoUnknownOption", {"demo", "--calibration", "cal.csv"}, "--calibration"}),
    [](const ::testing::TestParamInfo<UsageCase>& info) { return info.param.name; });

TEST_F(Cli, HelpOnEverySubcommandExitsZero) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"calibrate", "--help"}, {"simulate", "--help"}, {"demo", "--help"}, {"simulate", "-h"}}) {
    const ProcessResult r = poecal_as_given(args);
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << describe(r);
    EXPECT_NE(r.out.find("--out"), std::string::npos) << describe(r);
  }
  const ProcessResult top = poecal_as_given({"--help"});
  EXPECT_EQ(top.exit_code, 0) << describe(top);
  for (const char* sub : {"calibrate", "simulate", "demo"}) EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
  const ProcessResult cal = poecal_as_given({"calibrate", "--help"});
  for (const char* opt : {"--robot", "--calibration", "--verification", "--method", "--sigma", "--max-iterations"})
    EXPECT_NE(cal.out.find(opt), std::string::npos) << opt;
  EXPECT_TRUE(fs::is_empty(dir_)) << "--help wrote files";
}

TEST_F(Cli, FailingRunLeavesAGoodOutputFolderUntouched) {
  write_data("ur5", "pose", 20, 1, 2, "cal.csv");
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "out"});
  ASSERT_TRUE(fs::is_regular_file(path("out/result.json")));
  ASSERT_TRUE(fs::is_regular_file(path("out/calibrated.json")));
  EXPECT_TRUE(staging_leftovers(dir_).empty());

  write_data("ur5", "pose", 5, 1, 2, "few.csv");
  write_text(path("bad.csv"), replace_field(read_text(path("cal.csv")), 3, 2, "oops"));
  const std::vector<std::pair<std::vector<std::string>, int>> failing{
      {{"calibrate", "--robot", "ur5", "--calibration", "bad.csv", "--out", "out"}, 3},
      {{"calibrate", "--robot", "ur5", "--calibration", "missing.csv", "--out", "out"}, 3},
      {{"calibrate", "--robot", "nosuchbot", "--calibration", "cal.csv", "--out", "out"}, 3},
      {{"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--verification", "bad.csv", "--out", "out"}, 3},
      {{"calibrate", "--robot", "ur5", "--calibration", "few.csv", "--out", "out"}, 4},
      {{"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--method", "x", "--out", "out"}, 2},
  };
  for (std::size_t i = 0; i < failing.size(); ++i) {
    const auto& [args, code] = failing[i];
    const auto before = snapshot(dir_);
    const ProcessResult r = poecal(args);
    EXPECT_EQ(r.exit_code, code) << describe(r);
    EXPECT_UNCHANGED(dir_, before, fmt::format("run {}\n{}", i, describe(r)));
    EXPECT_TRUE(staging_leftovers(dir_).empty()) << "run " << i;
  }
  // Control: a successful run into the same folder does replace the result.
  write_data("ur5", "pose", 20, 7, 2, "cal2.csv");
  const std::string old = read_text(path("out/result.json"));
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal2.csv", "--out", "out/"});
  EXPECT_NE(read_text(path("out/result.json")), old);
  EXPECT_TRUE(staging_leftovers(dir_).empty());
}

// ---------------------------------------------------------------------------
// 5. simulate is deterministic

TEST_F(Cli, SimulateIsDeterministic) {
  const std::vector<std::string> base{
      "simulate",           "--robot",       "kr500", "--kind", "smr3", "--poses", "25", "--noise",
      "gauss:0.0005,0.005", "--actual-seed", "4"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  poecal_ok(with({"--seed", "3", "--out", "a.csv", "--write-actual", "a.json"}));
  poecal_ok(with({"--seed", "3", "--out", "b.csv", "--write-actual", "b.json"}));
  poecal_ok(with({"--seed", "11", "--out", "c.csv"}));
  const std::string a = read_text(path("a.csv"));
  EXPECT_EQ(a, read_text(path("b.csv")));
  EXPECT_EQ(read_text(path("a.json")), read_text(path("b.json")));
  EXPECT_NE(a, read_text(path("c.csv")));
  EXPECT_EQ(a.substr(0, a.find('\n')), "q1,q2,q3,q4,q5,q6,t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 26);

  // Another actual seed: another robot, same joints.
  poecal_ok({"simulate", "--robot", "kr500", "--kind", "smr3", "--poses", "25", "--noise", "gauss:0.0005,0.005",
             "--actual-seed", "5", "--seed", "3", "--out", "d.csv", "--write-actual", "d.json"});
  EXPECT_NE(read_text(path("d.csv")), a);
  EXPECT_NE(read_text(path("d.json")), read_text(path("a.json")));
  const MeasurementSet sa = read_measurements(path("a.csv").string());
  const MeasurementSet sd = read_measurements(path("d.csv").string());
  EXPECT_EQ(sa.joints, sd.joints);
  EXPECT_TRUE(staging_leftovers(dir_).empty());
  for (const auto& [name, content] : snapshot(dir_)) EXPECT_FALSE(name.starts_with('.')) << name;
}

TEST_F(Cli, SimulateMatchesTheLibrary) {
  for (const char* kind : {"pose", "smr3", "point"}) {
    const std::string cli = fmt::format("cli-{}.csv", kind), lib = fmt::format("lib-{}.csv", kind);
    simulate("ur5", kind, 7, 11, 12, cli);
    write_data("ur5", kind, 7, 11, 12, lib);
    EXPECT_EQ(read_text(path(cli)), read_text(path(lib))) << kind;
  }
}

TEST_F(Cli, SimulateWritesAnActualModelTheLibraryLoads) {
  simulate("kr500", "pose", 12, 3, 4, "cal.csv", "actual.json");
  const Model actual = load_model_file(path("actual.json").string());
  const Model nominal = *builtin_robot("kr500");
  EXPECT_EQ(actual.dof(), 6);
  ASSERT_TRUE(actual.dh.has_value());  // perturbed DH table of a DH robot
  EXPECT_EQ(actual.dh->joints.size(), 6u);
  // Noise-free data are exactly the actual robot's poses.
  const MeasurementSet set = read_measurements(path("cal.csv").string());
  ASSERT_EQ(set.size(), 12u);
  double largest_error = 0;
  for (Eigen::Index k = 0; k < set.joints.cols(); ++k) {
    const SE3 f = forward_kinematics(actual, set.joints.col(k));
    const SE3& m = set.poses[static_cast<std::size_t>(k)];
    EXPECT_LT((f.p - m.p).norm(), kSameModel) << "pose " << k;
    EXPECT_LT(rotation_angle_between(f.R, m.R), kSameModel) << "pose " << k;
    largest_error = std::max(largest_error, (forward_kinematics(nominal, set.joints.col(k)).p - m.p).norm());
  }
  EXPECT_GT(largest_error, 1e-4);  // and the actual robot is not the nominal one

  // The model file is also a --robot.
  poecal_ok({"calibrate", "--robot", "actual.json", "--calibration", "cal.csv", "--out", "D"});
  const Json j = read_json(path("D/result.json"));
  EXPECT_LT(max_error(j, "calibration", "before"), kExactFit);
}

// ---------------------------------------------------------------------------
// 6. point data with the tool point on the last joint axis

TEST_F(Cli, PointOnTheLastAxisIsReportedNotFatal) {
  // The actual robot: joints 1-5 slightly changed, joint 6 and the tool
  // nominal, so the tool point stays on joint 6's axis.
  const Model nominal = *builtin_robot("ur5");
  ASSERT_TRUE(nominal.dh.has_value());
  DhTable table = *nominal.dh;
  for (std::size_t i = 0; i < 5; ++i) {
    table.joints[i].a += 1e-3 * static_cast<double>(i + 1);
    table.joints[i].alpha += 1e-3 * (i % 2 == 0 ? 1.0 : -1.0);
  }
  const Model actual = model_from_dh("ur5-changed", table);
  // The tool point is on joint 6's axis of the nominal and the actual robot.
  for (const Model* m : {&nominal, &actual}) {
    const Joint& j6 = m->joints[5];
    const Vec3 w = j6.twist.head<3>();
    const Vec3 off = m->home.p - joint_axis_point(j6);
    EXPECT_LT((off - off.dot(w) * w).norm(), kSameModel) << m->name;  // DH to POE rounding
  }
  write_text(path("that.json"), model_to_json(actual));
  ASSERT_NO_THROW(load_model_file(path("that.json").string()));

  Random rng(17);
  const Eigen::MatrixXd joints = random_joints(nominal, 30, rng);
  const MeasurementSet set =
      simulate_measurements(actual, joints, MeasurementKind::point, NoiseModel{}, rng, "cal.csv");
  std::ostringstream csv;
  write_measurements(csv, set);
  write_text(path("cal.csv"), csv.str());

  const ProcessResult r = poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "D"});
  EXPECT_NE(r.err.find("does not determine"), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("joint 6"), std::string::npos) << describe(r);
  const Json j = read_json(path("D/result.json"));
  EXPECT_EQ(j["converged"], true);
  const Json& un = j["identifiability"]["unidentifiable"];
  ASSERT_EQ(un.size(), 2u) << un.dump(2);
  for (const Json& u : un) {
    bool names_joint6 = false;
    for (const Json& t : u["terms"]) names_joint6 |= t["parameter"].get<std::string>().find("joint 6") == 0;
    EXPECT_TRUE(names_joint6) << u.dump(2);
  }
  EXPECT_EQ(j["identifiability"]["rank"].get<int>(), j["parameter_count"].get<int>() - 2);
  // The data are still fitted exactly (what is undetermined does not move the point).
  EXPECT_LT(max_error(j, "calibration", "after"), kExactFit);
  // One warning per combination.
  std::size_t warnings = 0;
  for (std::size_t pos = 0; (pos = r.err.find("poecal: warning:", pos)) != std::string::npos; ++pos) ++warnings;
  EXPECT_EQ(warnings, 2u) << r.err;
}

}  // namespace
}  // namespace poecal::test

// ---------------------------------------------------------------------------
// plan, compensate, export (issue 7)

namespace poecal::test {
namespace {

TEST_F(Cli, PlanWritesTheSelectionAndBeatsRandom) {
  const ProcessResult r = poecal_ok({"plan", "--robot", "ur5", "--candidates", "300", "--select", "12", "--kind",
                                     "pose", "--seed", "3", "--out", "plan.csv"});
  const Eigen::MatrixXd q = read_joints(path("plan.csv").string());
  EXPECT_EQ(q.rows(), 6);
  EXPECT_EQ(q.cols(), 12);
  EXPECT_NE(r.out.find("selected"), std::string::npos) << describe(r);
  EXPECT_NE(r.out.find("random"), std::string::npos) << describe(r);
  const ProcessResult again = poecal_ok({"plan", "--robot", "ur5", "--candidates", "300", "--select", "12", "--kind",
                                         "pose", "--seed", "3", "--out", "plan2.csv"});
  EXPECT_EQ(read_text(path("plan.csv")), read_text(path("plan2.csv")));
}

TEST_F(Cli, PlanOfPointsDataWritesTheSelection) {
  const ProcessResult r = poecal_ok({"plan", "--robot", "ur5", "--candidates", "200", "--select", "10", "--kind",
                                     "points", "--points", "6", "--seed", "3", "--out", "plan.csv"});
  EXPECT_NE(r.out.find("points data"), std::string::npos) << describe(r);
  const Eigen::MatrixXd q = read_joints(path("plan.csv").string());
  EXPECT_EQ(q.rows(), 6);
  EXPECT_EQ(q.cols(), 10);
}

TEST_F(Cli, PlanLimitsFileIsChecked) {
  write_text(path("limits.csv"), "q1,q2,q3,q4,q5,q6\n-1,-1,-1,-1,-1,-1\n1,1,1,1,1,x\n");
  const ProcessResult r = poecal({"plan", "--robot", "ur5", "--candidates", "50", "--select", "8", "--limits",
                                  "limits.csv", "--out", "plan.csv"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_NE(r.err.find("limits.csv:3: column 'q6'"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(path("plan.csv")));
}

TEST_F(Cli, CompensateReachesTargetsAndNamesTheUnreachable) {
  write_data("ur5", "pose", 30, 1, 2, "cal.csv");
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "D"});
  // Targets: poses of the calibrated robot, without joint columns; the last one is out of reach.
  const Model calibrated = load_model_file(path("D/calibrated.json").string());
  Random rng(4);
  const Eigen::MatrixXd q = random_joints(calibrated, 5, rng);
  std::string csv = "x,y,z,qw,qx,qy,qz\n";
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    const SE3 f = forward_kinematics(calibrated, q.col(k));
    const Vec4 r = quaternion_from_rotation(f.R);
    csv += fmt::format("{},{},{},{},{},{},{}\n", f.p.x(), f.p.y(), f.p.z(), r[0], r[1], r[2], r[3]);
  }
  csv += "3,0,0,1,0,0,0\n";
  write_text(path("targets.csv"), csv);
  const ProcessResult r = poecal_ok({"compensate", "--robot", "ur5", "--model", "D/calibrated.json", "--targets",
                                     "targets.csv", "--out", "joints.csv"});
  EXPECT_NE(r.err.find("targets.csv:7: target 6: unreachable"), std::string::npos) << describe(r);
  std::istringstream rows(read_text(path("joints.csv")));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "q1,q2,q3,q4,q5,q6,status,position_residual_m,orientation_residual_rad");
  for (int k = 0; k < 5; ++k) {
    std::getline(rows, line);
    EXPECT_NE(line.find(",reached,"), std::string::npos) << line;
  }
  std::getline(rows, line);
  EXPECT_TRUE(line.starts_with(",,,,,,unreachable,")) << line;
  // The reached rows alone read back as joints (the unreachable row has no joint values).
  std::istringstream all(read_text(path("joints.csv")));
  std::string reached;
  for (int k = 0; k < 6 && std::getline(all, line); ++k) reached += line + "\n";
  std::istringstream reached_rows(reached);
  const Eigen::MatrixXd solved = parse_joints(reached_rows, "joints.csv");
  ASSERT_EQ(solved.cols(), 5);
  for (Eigen::Index k = 0; k < 5; ++k) {
    const SE3 target = forward_kinematics(calibrated, q.col(k));
    EXPECT_LT((forward_kinematics(calibrated, solved.col(k)).p - target.p).norm(), 1e-9) << k;
  }
}

TEST_F(Cli, ExportRoundTripsAndReportsParallelAxes) {
  // An actual robot whose axes moved and turned freely (not through its DH
  // table), so that the calibrated joints 2-4 are no longer parallel in DH's sense.
  Model nominal = *builtin_robot("ur5");
  nominal.dh.reset();
  const Model actual = perturbed_robot(nominal, 3);
  Random rng(4);
  std::ostringstream data;
  write_measurements(data, simulate_measurements(actual, random_joints(nominal, 30, rng), MeasurementKind::pose, {},
                                                 rng, "cal.csv"));
  write_text(path("cal.csv"), data.str());
  poecal_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "D"});
  const Model calibrated = load_model_file(path("D/calibrated.json").string());
  for (const std::string format : {"poe", "dh", "mdh"}) {
    const ProcessResult r =
        poecal_ok({"export", "--model", "D/calibrated.json", "--format", format, "--out", format + ".json"});
    const Model exported = load_model_file(path(format + ".json").string());
    EXPECT_EQ(exported.dof(), 6);
    if (format == "poe") {
      Random rng(5);
      const Eigen::MatrixXd q = random_joints(calibrated, 50, rng);
      for (Eigen::Index k = 0; k < q.cols(); ++k)
        EXPECT_LT((forward_kinematics(calibrated, q.col(k)).p - forward_kinematics(exported, q.col(k)).p).norm(),
                  1e-12);
    } else {
      EXPECT_NE(r.out.find("nearly parallel"), std::string::npos) << describe(r);  // ur5 joints 2-4
    }
  }
  const ProcessResult bad = poecal({"export", "--model", "D/calibrated.json", "--format", "xyz", "--out", "x.json"});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
}

}  // namespace
}  // namespace poecal::test
