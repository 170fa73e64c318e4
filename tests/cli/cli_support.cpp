#include "cli_support.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace poecal::test {

namespace fs = std::filesystem;

namespace {

void drain(int& fd, std::string& into) {
  char buffer[4096];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n > 0) {
    into.append(buffer, static_cast<std::size_t>(n));
  } else if (n == 0 || errno != EINTR) {
    ::close(fd);
    fd = -1;
  }
}

/// argv and envp of a poecal run, built before fork: the child only execs.
struct Command {
  Command(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    storage.push_back(POECAL_EXE);
    storage.insert(storage.end(), args.begin(), args.end());
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    env_storage = env;
    for (std::string& s : env_storage) envp.push_back(s.data());
    for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);  // first entry of a name wins
    envp.push_back(nullptr);
  }
  std::vector<std::string> storage, env_storage;
  std::vector<char*> argv, envp;
};

}  // namespace

int wait_exit_code(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

ProcessResult run_poecal(const fs::path& cwd, const std::vector<std::string>& args,
                         const std::vector<std::string>& env) {
  Command command(args, env);
  const std::string dir = cwd.string();
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    ::close(err_pipe[0]);
    ::close(err_pipe[1]);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execve(command.argv[0], command.argv.data(), command.envp.data());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  ProcessResult run;
  for (const std::string& a : args) run.command += (run.command.empty() ? "poecal " : " ") + a;
  int fds[2] = {out_pipe[0], err_pipe[0]};
  while (fds[0] >= 0 || fds[1] >= 0) {
    pollfd p[2];
    nfds_t count = 0;
    for (int fd : fds)
      if (fd >= 0) p[count++] = {fd, POLLIN, 0};
    if (::poll(p, count, -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("poll failed");
    }
    for (nfds_t i = 0; i < count; ++i) {
      if ((p[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      const bool is_out = p[i].fd == fds[0];
      drain(is_out ? fds[0] : fds[1], is_out ? run.out : run.err);
    }
  }
  run.exit_code = wait_exit_code(pid);
  return run;
}

pid_t spawn_poecal(const fs::path& cwd, const std::vector<std::string>& args) {
  Command command(args, {});
  const std::string dir = cwd.string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execve(command.argv[0], command.argv.data(), command.envp.data());
    ::_exit(127);
  }
  return pid;
}

std::string describe(const ProcessResult& r) {
  return fmt::format("{}\nexit code {}\n--- stdout ---\n{}--- stderr ---\n{}", r.command, r.exit_code, r.out, r.err);
}

// ---------------------------------------------------------------------------
// Files

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_text(path)); }

/// Every file and folder under `root` (hidden ones included), relative path ->
/// content ("<dir>" for folders): two equal snapshots mean nothing changed.
Snapshot snapshot(const fs::path& root) {
  Snapshot files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    files[name] = e.is_directory() ? std::string("<dir>") : read_text(e.path());
  }
  return files;
}

/// The entries added, removed or changed between two snapshots ("+name",
/// "-name", "~name"); empty when nothing changed.
std::vector<std::string> changes(const Snapshot& before, const Snapshot& after) {
  std::vector<std::string> found;
  for (const auto& [name, content] : before) {
    const auto it = after.find(name);
    if (it == after.end()) found.push_back("-" + name);
    else if (it->second != content) found.push_back("~" + name);
  }
  for (const auto& [name, content] : after)
    if (!before.contains(name)) found.push_back("+" + name);
  return found;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

/// Entries of `dir` that look like OutputDir's staging folders.
std::vector<std::string> staging_leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with('.') && name.find("poecal-staging") != std::string::npos) found.push_back(name);
  }
  return found;
}

void CliFolder::SetUp() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = fmt::format("poecal-cli-{}-{}.{}", ::getpid(), info->test_suite_name(), info->name());
  for (char& c : name)
    if (c == '/') c = '_';  // parameterised names
  ASSERT_TRUE(fs::is_regular_file(POECAL_EXE)) << POECAL_EXE << " is missing";
  dir_ = fs::temp_directory_path() / name;
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

void CliFolder::TearDown() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

}  // namespace poecal::test
