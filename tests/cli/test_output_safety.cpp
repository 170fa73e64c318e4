// Crash-safe output folders (docs/reliability.md: output is written to a temporary name
// and renamed): a run killed at any moment leaves the previous or the new
// complete folder; leftovers of killed runs are removed by the next run; a
// folder poecal did not write is refused unless --force, and its files kept.
#include "poecal/core/random.hpp"

#include "cli_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;

constexpr int kKills = 20;
constexpr std::uint64_t kKillSeed = 8;

/// The demo with renders and without: two complete outputs with different
/// files and bytes, so a mixture of both cannot pass for either.
const std::vector<std::string> kFull{"demo", "--out", "D"};
const std::vector<std::string> kNoRender{"demo", "--out", "D", "--no-render"};

class OutputSafety : public CliFolder {
 protected:
  /// Runs `args` to completion in a folder of its own; returns that folder's
  /// snapshot and how long the run took.
  Snapshot complete_output(std::vector<std::string> args, const std::string& folder, double& seconds) {
    fs::create_directories(path(folder));
    const auto start = std::chrono::steady_clock::now();
    const ProcessResult r = run_poecal(path(folder), args);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return snapshot(path(folder) / "D");
  }

  /// The entries beside D in `folder` other than D itself.
  std::vector<std::string> beside(const std::string& folder) const {
    std::vector<std::string> found;
    for (const fs::directory_entry& e : fs::directory_iterator(path(folder)))
      if (e.path().filename() != "D") found.push_back(e.path().filename().string());
    return found;
  }

  /// A process id that is surely not running: a child that has exited.
  static pid_t dead_pid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return pid;
  }
};

TEST_F(OutputSafety, KillAtRandomTimesLeavesTheOldOrTheNewOutput) {
  double full_seconds = 0, no_render_seconds = 0;
  const Snapshot full = complete_output(kFull, "full", full_seconds);
  const Snapshot no_render = complete_output(kNoRender, "no-render", no_render_seconds);
  ASSERT_NE(full, no_render);
  ASSERT_TRUE(full.contains("figures/robot_overlay_iso.png"));
  ASSERT_FALSE(no_render.contains("figures/robot_overlay_iso.png"));
  double unused = 0;
  ASSERT_EQ(complete_output(kFull, "runs", unused), full);

  // Kill times uniform over the whole run and a little beyond, so that some
  // land in the commit at the end and some after it.
  Random rng(kKillSeed);
  const double longest = std::max(full_seconds, no_render_seconds);
  int old_kept = 0, new_found = 0;
  Snapshot previous = full;
  for (int i = 0; i < kKills; ++i) {
    const bool render = i % 2 == 1;
    const Snapshot& next = render ? full : no_render;
    const double delay = rng.uniform(0.0, 1.2 * longest);
    const pid_t pid = spawn_poecal(path("runs"), render ? kFull : kNoRender);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    const int code = wait_exit_code(pid);
    const Snapshot now = snapshot(path("runs/D"));
    const std::string context = fmt::format("kill {} after {:.3f} s (exit code {})", i, delay, code);
    ASSERT_TRUE(now == previous || now == next) << context << ": changed: " << joined(changes(previous, now));
    (now == next && next != previous ? new_found : old_kept) += 1;
    previous = now;
    for (const std::string& name : beside("runs"))
      EXPECT_TRUE(name.starts_with(".D.poecal-")) << context << ": unexpected " << name;
  }
  // The next complete run removes what the killed ones left.
  EXPECT_EQ(complete_output(kNoRender, "runs", unused), no_render);
  EXPECT_TRUE(beside("runs").empty()) << joined(beside("runs"));
  RecordProperty("kills_keeping_the_old_output", old_kept);
  RecordProperty("kills_after_the_new_output", new_found);
  std::printf("%d kills: %d left the previous output, %d the new one\n", kKills, old_kept, new_found);
}

TEST_F(OutputSafety, LeftoversOfDeadRunsAreRemovedAndABackupIsRestored) {
  double unused = 0;
  const Snapshot full = complete_output(kFull, "a", unused);
  // As a kill between the two renames of the fallback swap leaves it: no D,
  // the old output as a backup, and a staging folder.
  const pid_t dead = dead_pid();
  fs::rename(path("a/D"), path(fmt::format("a/.D.poecal-old-{}", dead)));
  fs::create_directories(path(fmt::format("a/.D.poecal-staging-{}", dead)));
  write_text(path(fmt::format("a/.D.poecal-staging-{}/result.json", dead)), "half");
  write_text(path(fmt::format("a/.cal.csv.poecal-tmp-{}", dead)), "half");
  // A run that fails after opening the output folder: the backup is back, the rest gone.
  write_text(path("a/bad.json"), "{");
  const ProcessResult r = run_poecal(path("a"), {"report", "--result", "bad.json", "--out", "D"});
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_EQ(snapshot(path("a/D")), full);
  for (const std::string& name : beside("a")) EXPECT_TRUE(name == "bad.json" || name.starts_with(".cal.csv")) << name;
  // simulate cleans the temporary files of its --out.
  const ProcessResult s = run_poecal(path("a"), {"simulate", "--robot", "ur5", "--poses", "3", "--out", "cal.csv"});
  EXPECT_EQ(s.exit_code, 0) << describe(s);
  EXPECT_FALSE(fs::exists(path(fmt::format("a/.cal.csv.poecal-tmp-{}", dead))));
}

TEST_F(OutputSafety, AFolderPoecalDidNotWriteIsRefusedUnlessForced) {
  fs::create_directories(path("mine/notes"));
  write_text(path("mine/notes/todo.txt"), "keep me");
  write_text(path("mine/result.json"), "{\"mine\": true}");
  const Snapshot before = snapshot(path("mine"));
  const ProcessResult refused = run_poecal(dir_, {"demo", "--out", "mine", "--no-report", "--no-render"});
  EXPECT_EQ(refused.exit_code, 3) << describe(refused);
  EXPECT_NE(refused.err.find("--out 'mine': the folder exists and poecal did not write it (it has no .poecal-output "
                             "file); give a new folder, or --force to write into it"),
            std::string::npos)
      << describe(refused);
  EXPECT_EQ(snapshot(path("mine")), before);

  const ProcessResult forced = run_poecal(dir_, {"demo", "--out", "mine", "--no-report", "--no-render", "--force"});
  ASSERT_EQ(forced.exit_code, 0) << describe(forced);
  EXPECT_EQ(read_text(path("mine/notes/todo.txt")), "keep me");
  EXPECT_NE(read_text(path("mine/result.json")), "{\"mine\": true}");  // --force lets poecal's file replace it
  EXPECT_EQ(read_text(path("mine/.poecal-output")),
            "# poecal output folder: the files below are replaced by the next run\ncalibrated.json\nresult.json\n");
  // Now it is poecal's folder: no --force needed, the user's file still kept.
  const ProcessResult again = run_poecal(dir_, {"demo", "--out", "mine", "--no-report", "--no-render"});
  EXPECT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_EQ(read_text(path("mine/notes/todo.txt")), "keep me");
}

TEST_F(OutputSafety, AnEmptyFolderIsAccepted) {
  fs::create_directories(path("empty"));
  const ProcessResult r = run_poecal(dir_, {"demo", "--out", "empty", "--no-report", "--no-render"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_regular_file(path("empty/result.json")));
}

TEST_F(OutputSafety, FilesOfAnEarlierRunThatThisRunDoesNotWriteAreRemoved) {
  double unused = 0;
  complete_output(kFull, "a", unused);
  write_text(path("a/D/figures/mine.png"), "user's");
  const Snapshot no_render = complete_output(kNoRender, "b", unused);
  Snapshot expected = no_render;
  expected["figures/mine.png"] = "user's";
  EXPECT_EQ(complete_output(kNoRender, "a", unused), expected);
}

TEST_F(OutputSafety, AnOutLinkReplacesTheFolderItPointsTo) {
  double unused = 0;
  complete_output(kNoRender, "a", unused);
  fs::create_directory_symlink("D", path("a/link"));
  const ProcessResult r = run_poecal(path("a"), {"demo", "--out", "link"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_symlink(path("a/link")));
  EXPECT_TRUE(fs::is_regular_file(path("a/D/figures/robot_overlay_iso.png")));
}

}  // namespace
}  // namespace poecal::test
