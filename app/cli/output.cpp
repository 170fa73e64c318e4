#include "output.hpp"
#include "output_folder.hpp"

#include "poecal/core/joint_limits.hpp"
#include "poecal/core/rigid_body.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <system_error>

namespace poecal::app {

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
  check_writable_folder(target_, force);
  staging_ = sibling_path(target_, "staging");
  try {
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    clean_leftovers(target_);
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

void OutputDir::commit() {
  // The staging folder becomes the whole new output: the manifest, and the
  // files of the old folder that are not poecal's, then one swap.
  write_file(staging_ / kManifestName, manifest_text(files_));
  carry_over_other_files(target_, staging_, files_);
  swap_into_place(staging_, target_);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  if (path.empty() || path.filename().empty())
    throw InputError(fmt::format("'{}': expected a file name", path.string()));
  if (fs::is_directory(path)) throw InputError(fmt::format("'{}': is a folder, expected a file name", path.string()));
  const fs::path temporary = sibling_path(path, "tmp");
  try {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    clean_leftovers(path);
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
  print_bad_pose_warnings(out, r.calibration);
  if (r.verification) print_bad_pose_warnings(out, *r.verification);
}

void print_bad_pose_warnings(std::FILE* out, const SetReport& set) {
  for (const BadPose& b : set.bad_poses)
    fmt::print(out,
               "poecal: warning: {}:{}: pose {}: bad pose: its points are {:.4f} mm RMS from the body's shape, more "
               "than {}x the median and {} sigma above it (a marker lost, swapped or moved?)\n",
               set.file, b.line, b.index + 1, 1e3 * b.rigidity, kBadPoseMedianFactor, kBadPoseSigmas);
}

void print_joint_limit_warnings(std::FILE* out, const MeasurementSet& set, const Model& model) {
  // The first rows say what is wrong; a whole file in degrees would bury the rest of the output.
  constexpr std::size_t kShown = 10;
  const std::vector<JointLimitViolation> found = joint_limit_violations(set, model);
  for (std::size_t i = 0; i < std::min(found.size(), kShown); ++i) {
    const JointLimitViolation& v = found[i];
    fmt::print(out, "poecal: warning: {}:{}: column 'q{}': {} is far outside the limits [{}, {}] of joint {} of '{}'\n",
               set.source, v.line, v.joint + 1, v.value, v.limits.lower, v.limits.upper, v.joint + 1, model.name);
  }
  if (found.size() > kShown)
    fmt::print(out, "poecal: warning: {}: {} more joint values far outside the limits\n", set.source,
               found.size() - kShown);
}

}  // namespace poecal::app
