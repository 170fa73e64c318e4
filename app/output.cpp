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
  if (fs::exists(target_) && !fs::is_directory(target_))
    throw InputError(fmt::format("--out '{}': exists and is not a folder", target_.string()));
  staging_ = sibling(target_, "poecal-staging");
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  fs::remove_all(staging_);
  fs::create_directory(staging_);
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
  for (const std::string& name : files_) {
    const fs::path destination = target_ / name;
    fs::create_directories(destination.parent_path());
    fs::rename(staging_ / name, destination);
  }
  fs::remove_all(staging_);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path temporary = sibling(path, "tmp");
  try {
    write_file(temporary, content);
    fs::rename(temporary, path);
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

void print_identifiability_warnings(std::FILE* out, const CalibrationResult& r) {
  for (const UnidentifiableCombination& u : r.identification.identifiability.unidentifiable) {
    std::string terms;
    for (const auto& [k, w] : u.terms)
      terms += fmt::format("{}{:.3f} {}", terms.empty() ? "" : " ", w, r.parameter_names[static_cast<std::size_t>(k)]);
    fmt::print(out, "poecal: warning: the data does not determine the combination [{}]; it stays nominal\n", terms);
  }
}

}  // namespace poecal::app
