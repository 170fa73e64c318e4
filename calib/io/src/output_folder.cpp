#include "poecal/io/output_folder.hpp"

#include "folder_swap.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

namespace poecal {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
}

}  // namespace

OutputDir::OutputDir(fs::path target, bool force) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" names the folder "out"
  if (target_.empty()) throw InputError("--out: expected a folder name, got an empty one");
  // The folder a link points to is the output: replacing the link would leave it stale.
  if (fs::is_symlink(target_) && fs::is_directory(target_)) target_ = fs::canonical(target_);
  if (fs::exists(target_) && !fs::is_directory(target_))
    throw InputError(fmt::format("--out '{}': exists and is not a folder", target_.string()));
  detail::check_writable_folder(target_, force);
  staging_ = detail::sibling_path(target_, "staging");
  try {
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    detail::clean_leftovers(target_);
    fs::remove_all(staging_);
    fs::create_directory(staging_);
  } catch (const fs::filesystem_error& e) {
    throw InputError(fmt::format("--out '{}': cannot create the output folder: {}", target_.string(),
                                 e.code().message()));
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void OutputDir::write(const std::string& name, std::string_view content) {
  const fs::path path = staging_ / name;
  fs::create_directories(path.parent_path());
  write_file(path, content);
  files_.push_back(name);
}

void OutputDir::commit() {
  // The staging folder becomes the whole new output: the manifest, and the
  // files of the old folder that are not poecal's, then one swap.
  write_file(staging_ / kManifestName, detail::manifest_text(files_));
  detail::carry_over_other_files(target_, staging_, files_);
  detail::swap_into_place(staging_, target_);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  if (path.empty() || path.filename().empty())
    throw InputError(fmt::format("'{}': expected a file name", path.string()));
  if (fs::is_directory(path)) throw InputError(fmt::format("'{}': is a folder, expected a file name", path.string()));
  const fs::path temporary = detail::sibling_path(path, "tmp");
  try {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    detail::clean_leftovers(path);
    write_file(temporary, content);
    fs::rename(temporary, path);
  } catch (const fs::filesystem_error& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError(fmt::format("'{}': cannot write: {}", path.string(), e.code().message()));
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

}  // namespace poecal
