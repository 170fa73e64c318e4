#include "output.hpp"

#include "poecal/calib/error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace poecal::app {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
}

fs::path sibling(const fs::path& target, std::string_view tag) {
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return parent / fmt::format(".{}.{}-{}", target.filename().string(), tag, ::getpid());
}

}  // namespace

OutputDir::OutputDir(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" names the folder "out"
  if (target_.empty()) throw InputError("--out: expected a folder name, got an empty one");
  if (fs::exists(target_) && !fs::is_directory(target_))
    throw InputError(fmt::format("--out '{}': exists and is not a folder", target_.string()));
  staging_ = sibling(target_, "poecal-staging");
  try {
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    fs::remove_all(staging_);
    fs::create_directory(staging_);
  } catch (const fs::filesystem_error& e) {
    throw InputError(fmt::format("--out '{}': cannot create the output folder: {}", target_.string(), e.code().message()));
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

namespace {

/// Moves `from` to `to`, keeping what was at `to` as `backup` (empty: nothing was there).
void replace_keeping(const fs::path& from, const fs::path& to, fs::path& backup) {
  fs::create_directories(to.parent_path());
  if (fs::exists(to)) {
    backup = sibling(to, "poecal-old");
    fs::rename(to, backup);
  }
  fs::rename(from, to);
}

}  // namespace

void OutputDir::commit() {
  // Check first what could make a move fail halfway: a folder where a file goes.
  for (const std::string& name : files_)
    if (fs::is_directory(target_ / name))
      throw InputError(fmt::format("--out '{}': cannot write '{}': a folder of that name is in the way",
                                   target_.string(), name));
  // Then move every file in, keeping the old ones until all are in place, so
  // that a failure puts the previous output back as it was.
  std::vector<std::pair<fs::path, fs::path>> done;  // destination, backup
  try {
    for (const std::string& name : files_) {
      fs::path backup;
      replace_keeping(staging_ / name, target_ / name, backup);
      done.emplace_back(target_ / name, backup);
    }
  } catch (...) {
    std::error_code ignored;
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      fs::remove(it->first, ignored);
      if (!it->second.empty()) fs::rename(it->second, it->first, ignored);
    }
    throw;
  }
  std::error_code ignored;
  for (const auto& [destination, backup] : done)
    if (!backup.empty()) fs::remove(backup, ignored);
  fs::remove_all(staging_, ignored);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  if (path.empty() || path.filename().empty())
    throw InputError(fmt::format("'{}': expected a file name", path.string()));
  if (fs::is_directory(path)) throw InputError(fmt::format("'{}': is a folder, expected a file name", path.string()));
  const fs::path temporary = sibling(path, "tmp");
  try {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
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

namespace {

void print_rows(std::FILE* out, std::string_view set, const SetReport& r) {
  const auto row = [&](std::string_view label, std::string_view when, const SetStatistics& s) {
    std::string orientation = "       -        -        -";
    if (s.orientation)
      orientation = fmt::format("{:8.4f} {:8.4f} {:8.4f}", s.orientation->mean * 1e3, s.orientation->max * 1e3,
                                s.orientation->rms * 1e3);
    fmt::print(out, "{:<13}{:>6} {:<7}{:9.4f} {:8.4f} {:8.4f}   {}\n", label, when == "before" ? fmt::format("{}", r.poses) : "",
               when, s.position.mean * 1e3, s.position.max * 1e3, s.position.rms * 1e3, orientation);
  };
  row(set, "before", r.before_stats);
  row("", "after", r.after_stats);
}

}  // namespace

void print_calibration_summary(std::FILE* out, const CalibrationResult& r) {
  const IdentificationResult& id = r.identification;
  const std::size_t updates = id.iterations.empty() ? 0 : id.iterations.size() - 1;
  fmt::print(out, "{}: {} parameters, method {}, {} after {} iterations ({})\n", r.nominal.name, id.identified.size(),
             method_name(id.method), id.converged ? "converged" : "NOT converged", updates,
             stop_reason_name(id.stop_reason));
  fmt::print(out, "{:<13}{:>6} {:<7}{:>27}   {:>26}\n", "", "", "", "position (mm)", "orientation (mrad)");
  fmt::print(out, "{:<13}{:>6} {:<7}{:>9} {:>8} {:>8}   {:>8} {:>8} {:>8}\n", "set", "poses", "", "mean", "max", "rms",
             "mean", "max", "rms");
  print_rows(out, "calibration", r.calibration);
  if (r.verification) print_rows(out, "verification", *r.verification);
}

void print_warnings(std::FILE* out, const CalibrationResult& r) {
  if (!r.identification.converged)
    fmt::print(out, "poecal: warning: not converged after {} iterations; the result is the last iterate\n",
               r.identification.iterations.size() - 1);
  for (const UnidentifiableCombination& u : r.identification.identifiability.unidentifiable) {
    std::string terms;
    for (const auto& [k, w] : u.terms)
      terms += fmt::format("{}{:.3f} {}", terms.empty() ? "" : " ", w, r.parameter_names[static_cast<std::size_t>(k)]);
    fmt::print(out, "poecal: warning: the data does not determine the combination [{}]; it stays nominal{}\n", terms,
               u.hint.empty() ? "" : fmt::format(" ({})", u.hint));
  }
}

}  // namespace poecal::app
