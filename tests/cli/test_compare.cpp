// `poecal compare` end to end: a small study writes every file, compare.json
// agrees with `simulate` + `calibrate` run on a trial's seeds, reruns and
// thread counts give the same bytes, and each bad input is a usage error.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::json;

constexpr int kUsage = 2;
// compare.json and result.json of the same data: only the CSV's round-trip
// digits and the quaternion's normalisation separate the inputs (~1e-16
// relative). ML's weights settle to 1e-6 relative (variance components), and
// where the stopping rule falls within that, so does its result (seen: 2e-8).
constexpr double kSameData = 1e-6;

const std::vector<std::string> kSmallStudy{"compare", "--trials",       "3", "--methods", "tim,mim,ml", "--poses",
                                           "20",      "--verification", "8", "--seed",    "11"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

class Compare : public CliFolder {
 protected:
  ProcessResult run(const std::vector<std::string>& args) const { return run_poecal(dir_, args); }
  void run_ok(const std::vector<std::string>& args) const {
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
};

TEST_F(Compare, SmallStudyWritesEveryFile) {
  const ProcessResult r = run(with(kSmallStudy, {"--out", "out"}));
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* f : {"compare.json", "run_log.json", "compare.pdf", "figures/convergence.png",
                        "figures/verification.png", "figures/floor_ratio.png", "figures/cost.png", ".poecal-output"})
    EXPECT_TRUE(fs::exists(path("out") / f)) << f;
  EXPECT_THAT(r.out, HasSubstr("statistical floor"));
  EXPECT_THAT(r.err, HasSubstr("poecal: 3/3 trials (100%)"));  // not a terminal: plain lines

  const Json j = read_json(path("out/compare.json"));
  EXPECT_EQ(j["schema"], "poecal.compare/1");
  EXPECT_EQ(j["robot"], "kr500");
  EXPECT_EQ(j["settings"]["kind"], "pose");
  EXPECT_EQ(j["settings"]["noise"]["type"], "gauss");
  EXPECT_DOUBLE_EQ(j["settings"]["floor_sigma"]["position_m"].get<double>(), 5e-4);
  EXPECT_EQ(j["methods"], Json::parse(R"(["tim", "mim", "ml"])"));
  ASSERT_EQ(j["summary"].size(), 3u);
  ASSERT_EQ(j["trials"].size(), 3u);
  for (const Json& t : j["trials"]) {
    ASSERT_EQ(t["runs"].size(), 3u);
    const double floor = t["floor"]["position_rms_m"].get<double>();
    EXPECT_GT(floor, 0);
    for (const Json& run : t["runs"]) {
      EXPECT_GE(run["iterations"].size(), 2u);
      EXPECT_EQ(run["iterations"][0]["index"], 0);
    }
    // ML beats the nominal model on the verification poses (TIM, from 20 poses
    // with 5 mrad of noise, need not: its twist residual mixes units).
    EXPECT_LT(t["runs"][2]["verification"]["position_m"]["rms"].get<double>(),
              t["before"]["position_m"]["rms"].get<double>());
  }
  // The summary's median is the middle of the three trials' values.
  std::vector<double> ml;
  for (const Json& t : j["trials"]) ml.push_back(t["runs"][2]["verification"]["position_m"]["rms"].get<double>());
  std::sort(ml.begin(), ml.end());
  EXPECT_EQ(j["summary"][2]["method"], "ml");
  EXPECT_DOUBLE_EQ(j["summary"][2]["verification"]["position_rms_m"]["median"].get<double>(), ml[1]);

  const Json log = read_json(path("out/run_log.json"));
  EXPECT_EQ(log["methods"].size(), 3u);
  EXPECT_GT(log["methods"][0]["seconds"]["median"].get<double>(), 0);
  EXPECT_EQ(read_text(path("out/compare.json")).find("seconds"), std::string::npos);
}

// Trial 0 rebuilt as files from its recorded seeds and calibrated by `poecal
// calibrate`: the same verification errors and iterations as compare.json.
TEST_F(Compare, AgreesWithCalibrateOnTheSameSeeds) {
  run_ok(with(kSmallStudy, {"--out", "out"}));
  const Json j = read_json(path("out/compare.json"));
  const Json& trial = j["trials"][0];
  const std::string actual = fmt::format("{}", trial["seeds"]["actual"].get<std::uint64_t>());
  const std::string cal = fmt::format("{}", trial["seeds"]["calibration"].get<std::uint64_t>());
  const std::string ver = fmt::format("{}", trial["seeds"]["verification"].get<std::uint64_t>());
  run_ok({"simulate", "--robot", "kr500", "--kind", "pose", "--poses", "20", "--noise", "gauss:0.0005,0.005", "--seed",
          cal, "--actual-seed", actual, "--out", "cal.csv"});
  run_ok({"simulate", "--robot", "kr500", "--kind", "pose", "--poses", "8", "--noise", "none", "--seed", ver,
          "--actual-seed", actual, "--out", "ver.csv"});
  for (const Json& run : trial["runs"]) {
    const std::string method = run["method"].get<std::string>();
    run_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--verification", "ver.csv", "--method",
            method, "--no-register", "--no-report", "--no-render", "--out", method});
    const Json result = read_json(path(method + "/result.json"));
    for (const char* unit : {"position_m", "orientation_rad"})
      for (const char* stat : {"mean", "max", "rms"}) {
        const double expected = result["verification"]["after"][unit][stat].get<double>();
        EXPECT_NEAR(run["verification"][unit][stat].get<double>(), expected, kSameData * expected)
            << method << " " << unit << " " << stat;
      }
    for (std::size_t k : {0u, 1u}) {  // the nominal model, and the first step
      const double rms = result["iterations"][k]["position_rms_m"].get<double>();
      EXPECT_NEAR(run["iterations"][k]["position_rms_m"].get<double>(), rms, kSameData * rms) << method << " " << k;
    }
    const double before = result["verification"]["before"]["position_m"]["rms"].get<double>();
    EXPECT_NEAR(trial["before"]["position_m"]["rms"].get<double>(), before, kSameData * before);
  }
}

TEST_F(Compare, RerunsAndThreadCountsWriteTheSameResults) {
  run_ok(with(kSmallStudy, {"--threads", "1", "--out", "one"}));
  run_ok(with(kSmallStudy, {"--threads", "2", "--out", "two"}));
  run_ok(with(kSmallStudy, {"--threads", "2", "--out", "three"}));
  // Run times differ from run to run: run_log.json, cost.png and the PDF that shows them.
  for (const char* f :
       {"compare.json", "figures/convergence.png", "figures/verification.png", "figures/floor_ratio.png"}) {
    EXPECT_EQ(read_text(path("one") / f), read_text(path("two") / f)) << f;
    EXPECT_EQ(read_text(path("two") / f), read_text(path("three") / f)) << f;
  }
  EXPECT_EQ(read_json(path("one/run_log.json"))["threads"], 1);
  EXPECT_EQ(read_json(path("two/run_log.json"))["threads"], 2);
}

TEST_F(Compare, SkipsMethodsThatCannotHandleTheKind) {
  const ProcessResult r = run({"compare", "--kind", "point", "--trials", "2", "--poses", "20", "--verification", "5",
                               "--no-report", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.out, HasSubstr("skipped mim: mim identifies the orientation parameters"));
  const Json j = read_json(path("out/compare.json"));
  EXPECT_EQ(j["skipped"][0]["method"], "mim");
  EXPECT_EQ(j["summary"].size(), j["methods"].size());
  EXPECT_FALSE(fs::exists(path("out/compare.pdf")));
}

TEST_F(Compare, PointsDataAgreesWithCalibrateAndSkipsRobustForFivePoints) {
  const ProcessResult r = run({"compare", "--kind", "points", "--points", "5", "--trials", "2", "--methods", "tim,ml",
                               "--poses", "20", "--verification", "8", "--seed", "11", "--no-report", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const Json j = read_json(path("out/compare.json"));
  EXPECT_EQ(j["settings"]["kind"], "points");
  EXPECT_DOUBLE_EQ(j["settings"]["floor_sigma"]["position_m"].get<double>(), 5e-4);
  ASSERT_EQ(j["trials"].size(), 2u);
  // Trial 1 rebuilt from its seeds: five markers per pose, as simulate writes them.
  const Json& trial = j["trials"][1];
  const auto seed = [&](const char* name) { return fmt::format("{}", trial["seeds"][name].get<std::uint64_t>()); };
  run_ok({"simulate", "--robot", "kr500", "--kind", "points", "--points", "5", "--poses", "20", "--noise",
          "gauss:0.0005,0.005", "--seed", seed("calibration"), "--actual-seed", seed("actual"), "--out", "cal.csv"});
  run_ok({"simulate", "--robot", "kr500", "--poses", "8", "--noise", "none", "--seed", seed("verification"),
          "--actual-seed", seed("actual"), "--out", "ver.csv"});
  EXPECT_THAT(read_text(path("cal.csv")), HasSubstr(",p5x,p5y,p5z\n"));
  ASSERT_EQ(trial["runs"].size(), 2u);
  for (const Json& run : trial["runs"]) {
    const std::string method = run["method"].get<std::string>();
    run_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--verification", "ver.csv", "--method",
            method, "--no-register", "--no-report", "--no-render", "--out", method});
    const Json result = read_json(path(method + "/result.json"));
    const double expected = result["verification"]["after"]["position_m"]["rms"].get<double>();
    EXPECT_NEAR(run["verification"]["position_m"]["rms"].get<double>(), expected, kSameData * expected) << method;
  }

  // Every method by default: robust takes three points per pose only, and is left out saying so.
  const ProcessResult all = run({"compare", "--kind", "points", "--points", "5", "--trials", "1", "--poses", "20",
                                 "--verification", "5", "--no-report", "--out", "all"});
  ASSERT_EQ(all.exit_code, 0) << describe(all);
  EXPECT_THAT(all.out, HasSubstr("skipped robust: method robust cannot handle points data with 5 points per pose"));
  const ProcessResult robust = run({"compare", "--kind", "points", "--points", "5", "--trials", "1", "--methods",
                                    "robust", "--no-report", "--out", "robust"});
  EXPECT_EQ(robust.exit_code, kUsage) << describe(robust);
  EXPECT_THAT(robust.err, HasSubstr("--methods: robust cannot handle points data"));
}

struct BadInput {
  std::string name;
  std::vector<std::string> args;
  std::string message;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CompareBadInput : public CliFolder, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CompareBadInput, IsAUsageErrorThatSaysWhy) {
  const BadInput& c = GetParam();
  const ProcessResult r = run_poecal(dir_, with(with({"compare", "--trials", "2"}, c.args), {"--out", "out"}));
  EXPECT_EQ(r.exit_code, kUsage) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(c.message)) << describe(r);
  EXPECT_FALSE(fs::exists(path("out")));
  EXPECT_TRUE(staging_leftovers(dir_).empty());
}

INSTANTIATE_TEST_SUITE_P(
    Compare, CompareBadInput,
    ::testing::Values(
        BadInput{"UnknownMethod",
                 {"--methods", "ml,fancy"},
                 "--methods: unknown method 'fancy'; expected a comma-separated list of tim, mim, ml"},
        BadInput{"EmptyMethodName", {"--methods", "ml,"}, "unknown method ''"},
        BadInput{"UnparsableNoise",
                 {"--noise", "gauss:0.5"},
                 "invalid noise 'gauss:0.5': expected none, uniform:A,B, gauss:SP,SR"},
        BadInput{"NegativeNoise", {"--noise", "uniform:-1,1"}, "invalid noise 'uniform:-1,1'"},
        BadInput{"ZeroTrials", {"--trials", "0"}, "--trials: Value 0 not in range 1 to 100000"},
        BadInput{"TooManyPoses", {"--poses", "100001"}, "--poses: Value 100001 not in range 1 to 100000"},
        BadInput{"NoVerificationPoses", {"--verification", "0"}, "--verification: Value 0 not in range 1 to 100000"},
        BadInput{"TooFewPoses",
                 {"--poses", "5"},
                 "--poses: 5 poses of pose data cannot determine the 30 parameters of kr500; expected 6 to 100000"},
        BadInput{"TooFewPointPoses", {"--kind", "point", "--poses", "9"}, "expected 10 to 100000"},
        BadInput{"MethodCannotHandleTheKind",
                 {"--kind", "point", "--methods", "ml,mim"},
                 "--methods: mim cannot handle point data: mim identifies the orientation parameters from the "
                 "orientation errors first"},
        BadInput{"UnknownKind", {"--kind", "euler"}, "--kind: euler not in {pose,smr3,point,points}"},
        BadInput{"TwoPoints", {"--kind", "points", "--points", "2"}, "--points: Value 2 not in range 3 to 80"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
}  // namespace poecal::test
