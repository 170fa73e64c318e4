#include "folder_swap.hpp"

#include "poecal/io/output_folder.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <csignal>
#include <fcntl.h>
#include <unistd.h>

namespace poecal::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kManifestHeader = "# poecal output folder: the files below are replaced by the next run";

/// The PID of a `.NAME.TAG-PID` sibling of `target`, or 0 when `entry` is not one.
pid_t leftover_pid(const fs::path& target, const std::string& entry) {
  const std::string prefix = fmt::format(".{}.poecal-", target.filename().string());
  if (!entry.starts_with(prefix)) return 0;
  const std::size_t dash = entry.rfind('-');
  if (dash == std::string::npos || dash < prefix.size()) return 0;
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(entry.data() + dash + 1, entry.data() + entry.size(), pid);
  if (ec != std::errc() || end != entry.data() + entry.size() || pid <= 0) return 0;
  return pid;
}

bool process_alive(pid_t pid) { return pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM; }

bool is_poecal_folder(const fs::path& folder) { return fs::is_regular_file(folder / kManifestName); }

}  // namespace

fs::path sibling_path(const fs::path& target, std::string_view tag) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return parent / fmt::format(".{}.poecal-{}-{}", target.filename().string(), tag, ::getpid());
}

void clean_leftovers(const fs::path& target) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  std::vector<fs::path> dead;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t pid = leftover_pid(target, it->path().filename().string());
    if (pid != 0 && !process_alive(pid)) dead.push_back(it->path());
  }
  std::sort(dead.begin(), dead.end());  // deterministic: one backup restored, the same one each time
  for (const fs::path& p : dead) {
    // Killed between the two renames of the fallback swap: the old folder is the output.
    if (p.filename().string().find(".poecal-old-") != std::string::npos && !fs::exists(target) && is_poecal_folder(p)) {
      fs::rename(p, target, ec);
      if (!ec) continue;
    }
    fs::remove_all(p, ec);
  }
}

void check_writable_folder(const fs::path& target, bool force) {
  std::error_code ec;
  if (force || !fs::is_directory(target, ec) || fs::is_empty(target, ec) || is_poecal_folder(target)) return;
  throw InputError(fmt::format("--out '{}': the folder exists and poecal did not write it (it has no {} file); "
                               "give a new folder, or --force to write into it",
                               target.string(), kManifestName));
}

std::vector<std::string> read_manifest(const fs::path& folder) {
  std::vector<std::string> files;
  std::ifstream in(folder / kManifestName, std::ios::binary);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() != '#') files.push_back(line);
  return files;
}

std::string manifest_text(std::vector<std::string> files) {
  std::sort(files.begin(), files.end());
  std::string text(kManifestHeader);
  text += '\n';
  for (const std::string& f : files) text += f + '\n';
  return text;
}

void carry_over_other_files(const fs::path& target, const fs::path& staging, const std::vector<std::string>& written) {
  if (!fs::is_directory(target)) return;
  const std::vector<std::string> old = read_manifest(target);
  const std::set<std::string> poecal_files(old.begin(), old.end());
  std::set<std::string> written_names(written.begin(), written.end());
  written_names.insert(std::string(kManifestName));
  for (auto it = fs::recursive_directory_iterator(target); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = fs::relative(it->path(), target).generic_string();
    const fs::path to = staging / name;
    if (it->is_directory() && !it->is_symlink()) {
      // Folders are made as the files in them are kept; one where poecal writes a file is in the way.
      if (fs::exists(fs::symlink_status(to)) && !fs::is_directory(fs::symlink_status(to)))
        throw InputError(fmt::format("--out '{}': cannot write '{}': a folder of that name is in the way",
                                     target.string(), name));
      continue;
    }
    if (written_names.contains(name) || poecal_files.contains(name)) continue;
    if (fs::exists(fs::symlink_status(to)))
      throw InputError(fmt::format("--out '{}': cannot keep '{}': poecal writes a folder of that name", target.string(),
                                   name));
    fs::create_directories(to.parent_path());
    std::error_code ec;
    if (it->is_symlink()) fs::copy_symlink(it->path(), to);
    else if (fs::create_hard_link(it->path(), to, ec); ec) fs::copy_file(it->path(), to);
  }
}

void swap_into_place(const fs::path& staging, const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target))) {
    fs::rename(staging, target);
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging, ec);  // now the old folder
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw fs::filesystem_error("cannot replace the output folder", staging, target,
                               std::error_code(errno, std::generic_category()));
  const fs::path old = sibling_path(target, "old");
  fs::rename(target, old);
  fs::rename(staging, target);
  fs::remove_all(old, ec);
}

}  // namespace poecal::detail
