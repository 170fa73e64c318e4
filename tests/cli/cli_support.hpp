// Running the `poecal` executable from tests (fork/exec in a given folder) and
// comparing folder contents: shared by the CLI suites.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/types.h>

namespace poecal::test {

struct ProcessResult {
  std::string command;  // for messages
  int exit_code = -1;   // the exit status, or 128 + signal number
  std::string out, err;
};

/// Runs POECAL_EXE with `args` in `cwd`; stdout and stderr are captured through
/// pipes (polled together, so neither can fill up and block the child).
/// `env` entries ("LC_ALL=de_DE.UTF-8") are added to the environment.
ProcessResult run_poecal(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                         const std::vector<std::string>& env = {});

/// Starts POECAL_EXE with `args` in `cwd`, output discarded; the caller waits.
pid_t spawn_poecal(const std::filesystem::path& cwd, const std::vector<std::string>& args);

/// The exit status of `pid` (waited for), or 128 + signal number.
int wait_exit_code(pid_t pid);

std::string describe(const ProcessResult& r);

std::string read_text(const std::filesystem::path& path);
void write_text(const std::filesystem::path& path, const std::string& text);
nlohmann::json read_json(const std::filesystem::path& path);

using Snapshot = std::map<std::string, std::string>;

/// Every file and folder under `root` (hidden ones included), relative path ->
/// content ("<dir>" for folders): two equal snapshots mean nothing changed.
Snapshot snapshot(const std::filesystem::path& root);

/// The entries added, removed or changed between two snapshots ("+name",
/// "-name", "~name"); empty when nothing changed.
std::vector<std::string> changes(const Snapshot& before, const Snapshot& after);

std::string joined(const std::vector<std::string>& v);

/// Entries of `dir` that look like OutputDir's staging folders.
std::vector<std::string> staging_leftovers(const std::filesystem::path& dir);

/// A fresh folder per test (removed at the end) to run poecal in.
class CliFolder : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  std::filesystem::path dir_;
};

}  // namespace poecal::test

/// Nothing under `dir` changed since `before`.
#define EXPECT_UNCHANGED(dir, before, context) \
  do { \
    const std::vector<std::string> changed_ = ::poecal::test::changes((before), ::poecal::test::snapshot(dir)); \
    EXPECT_TRUE(changed_.empty()) << "changed: " << ::poecal::test::joined(changed_) << "\n" << (context); \
  } while (false)
