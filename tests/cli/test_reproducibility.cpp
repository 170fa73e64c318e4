// Two runs of every subcommand with the same inputs and seeds write the same
// bytes: result.json (no timestamps or durations in it), calibrated.json, CSV,
// PNGs and the PDF (its creation date is fixed). And a German locale changes
// nothing that poecal writes or prints.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <locale>
#include <stdexcept>
#include <string>
#include <vector>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;

/// A subcommand run twice: `args` with OUT replaced by the output of each run.
struct RerunCase {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> files;  // that the run must have written, relative to OUT
};

void PrintTo(const RerunCase& c, std::ostream* os) { *os << c.name; }

std::vector<std::string> with_out(std::vector<std::string> args, const std::string& out) {
  for (std::string& a : args)
    if (a == "OUT") a = out;
  return args;
}

class Rerun : public CliFolder, public ::testing::WithParamInterface<RerunCase> {
 protected:
  /// Inputs every case may use: cal.csv (kr500 poses), actual.json, and a
  /// complete calibrate output in base/.
  void SetUp() override {
    CliFolder::SetUp();
    run_ok({"simulate", "--robot", "kr500", "--kind", "pose", "--poses", "30", "--noise", "gauss:1e-5,1e-5", "--seed",
            "5", "--actual-seed", "6", "--out", "cal.csv", "--write-actual", "actual.json"});
    run_ok({"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--actual", "actual.json", "--out", "base"});
  }
  void run_ok(const std::vector<std::string>& args) const {
    const ProcessResult r = run_poecal(dir_, args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  /// A snapshot of what a run wrote: the folder, or the one file.
  Snapshot written(const std::string& out) const {
    if (fs::is_directory(path(out))) return snapshot(path(out));
    return {{out.substr(out.find('/') + 1), read_text(path(out))}};
  }
};

TEST_P(Rerun, WritesTheSameBytes) {
  const RerunCase& c = GetParam();
  const bool file = c.files.size() == 1 && c.files[0].empty();
  const std::string first = file ? "one/" + c.name + ".out" : "one", second = file ? "two/" + c.name + ".out" : "two";
  fs::create_directories(path("one"));
  fs::create_directories(path("two"));
  const ProcessResult a = run_poecal(dir_, with_out(c.args, first));
  ASSERT_EQ(a.exit_code, 0) << describe(a);
  const ProcessResult b = run_poecal(dir_, with_out(c.args, second));
  ASSERT_EQ(b.exit_code, 0) << describe(b);
  const Snapshot x = written(first), y = written(second);
  EXPECT_TRUE(x == y) << "differ: " << joined(changes(x, y));
  if (file) return;
  for (const std::string& f : c.files) EXPECT_TRUE(x.contains(f)) << f;
  if (x.contains("result.json")) {
    const std::string& json = x.at("result.json");
    for (const char* word : {"time", "date", "duration", "seconds", "elapsed"})
      EXPECT_EQ(json.find(fmt::format("{}\"", word)), std::string::npos) << word;
  }
  if (x.contains("report.pdf")) {  // cairo's creation date is fixed, not the clock's
    EXPECT_NE(x.at("report.pdf").find("/CreationDate (20240101000000Z)"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EverySubcommand, Rerun,
    ::testing::Values(
        RerunCase{"simulate",
                  {"simulate", "--robot", "ur5", "--kind", "smr3", "--poses", "20", "--noise", "smr:1e-5", "--seed",
                   "3", "--actual-seed", "4", "--out", "OUT"},
                  {""}},
        RerunCase{"calibrate",
                  {"calibrate", "--robot", "kr500", "--calibration", "cal.csv", "--actual", "actual.json", "--out",
                   "OUT"},
                  {"result.json", "calibrated.json", "report.pdf", "figures/convergence.png",
                   "figures/robot_overlay_iso.png", ".poecal-output"}},
        RerunCase{"demo", {"demo", "--out", "OUT"}, {"result.json", "report.pdf", "figures/robot_overlay_tool.png"}},
        RerunCase{"render",
                  {"render", "--robot", "kr500", "--actual", "actual.json", "--calibrated", "base/calibrated.json",
                   "--joints", "0.1,-0.5,0.3,0,0.7,0", "--out", "OUT"},
                  {""}},
        RerunCase{"report",
                  {"report", "--result", "base/result.json", "--out", "OUT", "--svg"},
                  {"report.pdf", "figures/convergence.png", "figures/robot_overlay_iso.png"}}),
    [](const ::testing::TestParamInfo<RerunCase>& info) { return info.param.name; });

bool german_locale_installed() {
  try {
    std::locale("de_DE.UTF-8");
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

// The same file calibrated under LC_ALL=de_DE.UTF-8 and LC_ALL=C: the same
// result.json, calibrated.json and printed table.
TEST_F(CliFolder, GermanLocaleChangesNothing) {
  if (!german_locale_installed()) GTEST_SKIP() << "locale de_DE.UTF-8 is not installed (.ci/setup makes it)";
  const std::vector<std::string> simulate{"simulate", "--robot",         "ur5",   "--kind", "pose", "--poses", "25",
                                          "--noise",  "gauss:1e-5,1e-5", "--out", "cal.csv"};
  ASSERT_EQ(run_poecal(dir_, simulate, {"LC_ALL=C"}).exit_code, 0);
  const std::string csv = read_text(path("cal.csv"));
  ASSERT_EQ(run_poecal(dir_, simulate, {"LC_ALL=de_DE.UTF-8"}).exit_code, 0);
  EXPECT_EQ(read_text(path("cal.csv")), csv);
  // Same --out name in two folders, so that the printed text can be compared whole.
  const auto calibrate = [&](const std::string& locale) {
    fs::create_directories(path(locale));
    const ProcessResult r =
        run_poecal(path(locale),
                   {"calibrate", "--robot", "ur5", "--calibration", "../cal.csv", "--no-render", "--out", "out"},
                   {"LC_ALL=" + locale, "LANG=" + locale});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return r.out + r.err;
  };
  EXPECT_EQ(calibrate("C"), calibrate("de_DE.UTF-8"));
  EXPECT_EQ(snapshot(path("C/out")), snapshot(path("de_DE.UTF-8/out")));
}

}  // namespace
}  // namespace poecal::test
