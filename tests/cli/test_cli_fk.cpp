// `poecal fk` and `simulate --actual/--joints` end to end: fk of simulate's
// actual robot at its joints reproduces its noise-free file for every data
// kind, agrees with the model's forward kinematics, reads joint files in any
// unit (a measurement file too), refuses bad input and existing outputs; and
// noise-free data simulated of a given model calibrates back to that model.
#include "cli_support.hpp"

#include "poecal/core/kinematics.hpp"
#include "poecal/io/model_file.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

using ::testing::HasSubstr;

constexpr int kUsage = 2;
constexpr int kBadInput = 3;
/// fk and simulate compute the same doubles; the files' shortest round-trip
/// digits read back exactly, so only a unit conversion may add rounding.
constexpr double kSame = 1e-12;

/// A CSV file's header and its rows as numbers.
struct Table {
  std::string header;
  std::vector<std::vector<double>> rows;
};

Table table_of(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::getline(in, t.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    t.rows.push_back(row);
  }
  return t;
}

/// Same header, same shape, every value within `tolerance`.
void expect_same_table(const Table& a, const Table& b, double tolerance) {
  EXPECT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].size(), b.rows[i].size()) << "row " << i + 1;
    for (std::size_t j = 0; j < a.rows[i].size(); ++j)
      EXPECT_NEAR(a.rows[i][j], b.rows[i][j], tolerance) << "row " << i + 1 << ", column " << j + 1;
  }
}

class Fk : public CliFolder {
 protected:
  ProcessResult run(const std::vector<std::string>& args) const { return run_poecal(dir_, args); }
  void run_ok(const std::vector<std::string>& args) const {
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  Table table(const std::string& name) const { return table_of(read_text(path(name))); }

  /// ur5 with random kinematic errors (actual.json) and its noise-free pose data at 8 random joints.
  void simulate_actual() const {
    run_ok({"simulate", "--robot", "ur5", "--poses", "8", "--seed", "3", "--actual-seed", "4", "--noise", "none",
            "--out", "sim.csv", "--write-actual", "actual.json"});
  }
};

struct KindCase {
  std::string kind;
  std::vector<std::string> options;  // --points
  std::size_t values;                // data columns per row
};

void PrintTo(const KindCase& c, std::ostream* os) { *os << c.kind; }

class FkKinds : public Fk, public ::testing::WithParamInterface<KindCase> {};

TEST_P(FkKinds, OfSimulatesActualRobotReproducesItsNoiseFreeFile) {
  const KindCase& c = GetParam();
  std::vector<std::string> sim{"simulate", "--robot", "ur5",     "--kind",         c.kind,       "--poses",
                               "9",        "--seed",  "5",       "--actual-seed",  "6",          "--noise",
                               "none",     "--out",   "sim.csv", "--write-actual", "actual.json"};
  sim.insert(sim.end(), c.options.begin(), c.options.end());
  run_ok(sim);
  std::vector<std::string> fk{"fk",     "--robot", "actual.json", "--joints", "sim.csv",
                              "--kind", c.kind,    "--out",       "fk.csv"};
  fk.insert(fk.end(), c.options.begin(), c.options.end());
  const ProcessResult r = run(fk);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.out, HasSubstr("wrote 9 poses of " + c.kind + " data"));
  EXPECT_EQ(r.err, "");  // the measurement file's data columns are ignored without a warning
  const Table fk_table = table("fk.csv"), sim_table = table("sim.csv");
  expect_same_table(fk_table, sim_table, kSame);
  ASSERT_FALSE(fk_table.rows.empty());
  EXPECT_EQ(fk_table.rows[0].size(), 6 + c.values);
}

INSTANTIATE_TEST_SUITE_P(EveryKind, FkKinds,
                         ::testing::Values(KindCase{"pose", {}, 7}, KindCase{"point", {}, 3}, KindCase{"smr3", {}, 9},
                                           KindCase{"points", {"--points", "6"}, 18}),
                         [](const auto& info) { return info.param.kind; });

TEST_F(Fk, PosesAreTheModelsForwardKinematics) {
  simulate_actual();
  run_ok({"fk", "--robot", "actual.json", "--joints", "sim.csv", "--out", "fk.csv"});
  // Independently of simulate: the model file's kinematics at each row's joints.
  const Model actual = load_model_file(path("actual.json").string());
  const Table t = table("fk.csv");
  EXPECT_EQ(t.header, "q1,q2,q3,q4,q5,q6,x,y,z,qw,qx,qy,qz");
  ASSERT_EQ(t.rows.size(), 8u);
  for (const std::vector<double>& row : t.rows) {
    const SE3 f = forward_kinematics(actual, Eigen::Map<const Eigen::VectorXd>(row.data(), 6));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(row[6 + static_cast<std::size_t>(i)], f.p[i], kSame);
    const Eigen::Quaterniond q(row[9], row[10], row[11], row[12]);
    EXPECT_NEAR(q.norm(), 1.0, kSame);
    EXPECT_LT((q.toRotationMatrix() - f.R).norm(), 1e-12);
  }
}

TEST_F(Fk, AJointFileInDegreesGivesTheRadianFilesOutput) {
  simulate_actual();
  const Table sim = table("sim.csv");
  std::string radians = "q1,q2,q3,q4,q5,q6\n", degrees = "# joints in degrees\nq1,q2,q3,q4,q5,q6\n";
  for (const std::vector<double>& row : sim.rows) {
    for (std::size_t j = 0; j < 6; ++j) {
      radians += fmt::format("{}{}", j ? "," : "", row[j]);
      degrees += fmt::format("{}{}", j ? "," : "", row[j] * 180 / M_PI);
    }
    radians += "\n";
    degrees += "\n";
  }
  write_text(path("rad.csv"), radians);
  write_text(path("deg.csv"), degrees);
  run_ok({"fk", "--robot", "actual.json", "--joints", "rad.csv", "--out", "from_rad.csv"});
  run_ok({"fk", "--robot", "actual.json", "--joints", "deg.csv", "--angle-unit", "deg", "--out", "from_deg.csv"});
  // A joints-only file gives what the measurement file gave: the same poses simulate wrote.
  expect_same_table(table("from_rad.csv"), sim, kSame);
  expect_same_table(table("from_deg.csv"), table("from_rad.csv"), kSame);
}

TEST_F(Fk, BadJointFilesAreInputErrorsNamingFileAndLine) {
  simulate_actual();
  const ProcessResult missing = run({"fk", "--robot", "actual.json", "--joints", "none.csv", "--out", "fk.csv"});
  EXPECT_EQ(missing.exit_code, kBadInput) << describe(missing);
  EXPECT_THAT(missing.err, HasSubstr("none.csv"));

  write_text(path("five.csv"), "# five joints\nq1,q2,q3,q4,q5\n0,0,0,0,0\n");
  const ProcessResult five = run({"fk", "--robot", "actual.json", "--joints", "five.csv", "--out", "fk.csv"});
  EXPECT_EQ(five.exit_code, kBadInput) << describe(five);
  EXPECT_THAT(five.err, HasSubstr("five.csv:2"));
  EXPECT_THAT(five.err, HasSubstr("expected 6 joint columns"));

  write_text(path("bad.csv"), "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0,0,x,0,0,0\n");
  const ProcessResult bad = run({"fk", "--robot", "actual.json", "--joints", "bad.csv", "--out", "fk.csv"});
  EXPECT_EQ(bad.exit_code, kBadInput) << describe(bad);
  EXPECT_THAT(bad.err, HasSubstr("bad.csv:3"));
  EXPECT_THAT(bad.err, HasSubstr("q3"));
  EXPECT_FALSE(std::filesystem::exists(path("fk.csv")));
}

TEST_F(Fk, AnExistingOutIsReplacedOnlyWithForce) {
  simulate_actual();
  write_text(path("mine.csv"), "measured,by,hand\n");
  const ProcessResult refused = run({"fk", "--robot", "actual.json", "--joints", "sim.csv", "--out", "mine.csv"});
  EXPECT_EQ(refused.exit_code, kUsage) << describe(refused);
  EXPECT_THAT(refused.err, HasSubstr("--out 'mine.csv': the file exists"));
  EXPECT_EQ(read_text(path("mine.csv")), "measured,by,hand\n");

  run_ok({"fk", "--robot", "actual.json", "--joints", "sim.csv", "--out", "mine.csv", "--force"});
  expect_same_table(table("mine.csv"), table("sim.csv"), kSame);

  // An input is never the output, --force or not.
  const std::string before = read_text(path("sim.csv"));
  const ProcessResult input =
      run({"fk", "--robot", "actual.json", "--joints", "sim.csv", "--out", "sim.csv", "--force"});
  EXPECT_EQ(input.exit_code, kUsage) << describe(input);
  EXPECT_THAT(input.err, HasSubstr("poecal does not overwrite what it reads"));
  EXPECT_EQ(read_text(path("sim.csv")), before);
}

TEST_F(Fk, SimulateOfAGivenModelAtGivenJointsIsFk) {
  simulate_actual();
  run_ok({"simulate", "--robot", "ur5", "--poses", "40", "--seed", "9", "--out", "joints.csv"});
  for (const std::string kind : {"pose", "points"}) {
    run_ok({"simulate", "--robot", "ur5", "--actual", "actual.json", "--joints", "joints.csv", "--kind", kind, "--out",
            kind + "_sim.csv"});
    run_ok({"fk", "--robot", "actual.json", "--joints", "joints.csv", "--kind", kind, "--out", kind + "_fk.csv"});
    expect_same_table(table(kind + "_sim.csv"), table(kind + "_fk.csv"), kSame);
  }
  // With noise the rows are the given joints' still, the values not the model's.
  run_ok({"simulate", "--robot", "ur5", "--actual", "actual.json", "--joints", "joints.csv", "--noise",
          "gauss:0.0001,0.001", "--out", "noisy.csv"});
  const Table noisy = table("noisy.csv"), exact = table("pose_fk.csv");
  ASSERT_EQ(noisy.rows.size(), 40u);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(noisy.rows[7][j], exact.rows[7][j]);
  EXPECT_GT(std::abs(noisy.rows[7][6] - exact.rows[7][6]), 1e-9);
}

TEST_F(Fk, NoiseFreeDataOfAGivenModelCalibratesBackToIt) {
  simulate_actual();
  run_ok({"simulate", "--robot", "ur5", "--poses", "40", "--seed", "9", "--out", "joints.csv"});
  run_ok({"simulate", "--robot", "ur5", "--poses", "20", "--seed", "10", "--out", "other.csv"});
  run_ok({"simulate", "--robot", "ur5", "--actual", "actual.json", "--joints", "joints.csv", "--out", "cal.csv"});
  run_ok({"calibrate", "--robot", "ur5", "--calibration", "cal.csv", "--out", "out", "--no-report", "--no-render"});
  const nlohmann::json result = read_json(path("out/result.json"));
  EXPECT_GT(result["calibration"]["before"]["position_m"]["rms"].get<double>(), 1e-4);
  EXPECT_LT(result["calibration"]["after"]["position_m"]["rms"].get<double>(), 1e-9);
  // The calibrated model is the given one: their poses agree at other joints too.
  run_ok({"fk", "--robot", "out/calibrated.json", "--joints", "other.csv", "--out", "calibrated_poses.csv"});
  run_ok({"fk", "--robot", "actual.json", "--joints", "other.csv", "--out", "actual_poses.csv"});
  expect_same_table(table("calibrated_poses.csv"), table("actual_poses.csv"), 1e-9);
}

TEST_F(Fk, SimulateRefusesJointsWithPosesAndAnActualModelWithItsSeed) {
  simulate_actual();
  const ProcessResult poses =
      run({"simulate", "--robot", "ur5", "--joints", "sim.csv", "--poses", "5", "--out", "x.csv"});
  EXPECT_EQ(poses.exit_code, kUsage) << describe(poses);
  const ProcessResult seed =
      run({"simulate", "--robot", "ur5", "--actual", "actual.json", "--actual-seed", "2", "--out", "x.csv"});
  EXPECT_EQ(seed.exit_code, kUsage) << describe(seed);
  const ProcessResult actual =
      run({"simulate", "--robot", "scara", "--actual", "actual.json", "--poses", "3", "--out", "x.csv"});
  EXPECT_EQ(actual.exit_code, kBadInput) << describe(actual);
  EXPECT_THAT(actual.err, HasSubstr("actual.json"));
  const ProcessResult scara = run({"simulate", "--robot", "scara", "--joints", "sim.csv", "--out", "x.csv"});
  EXPECT_EQ(scara.exit_code, kBadInput) << describe(scara);
  EXPECT_THAT(scara.err, HasSubstr("sim.csv:1"));
}

}  // namespace
}  // namespace poecal::test
