// What the app writes: output folders that appear complete or not at all, and
// the before/after table it prints.
#pragma once

#include "poecal/estimate/calibration.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::app {

/// Files are written into a staging folder beside the target, which commit()
/// swaps in whole (output_folder.hpp), so a failed or killed run leaves no
/// half-written output and never replaces a good file with a broken one. An
/// uncommitted staging folder is removed. An existing folder poecal did not
/// write (no manifest) is refused unless `force`.
class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path target, bool force = false);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// `name` may have folders ("figures/convergence.png").
  void write(const std::string& name, std::string_view content);
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, staging_;
  std::vector<std::string> files_;
  bool committed_ = false;
};

/// Writes one file through a temporary name beside it and a rename.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// The before/after table of a calibration, in mm and mrad.
void print_calibration_summary(std::FILE* out, const CalibrationResult& result);

/// Warnings: not converged, and each parameter combination the data does not determine.
void print_warnings(std::FILE* out, const CalibrationResult& result);
/// A warning, with its line, per bad pose of smr3 or points data (rigid_body.hpp).
void print_bad_pose_warnings(std::FILE* out, const SetReport& set);

/// A warning per row (the first few) whose joint values are far outside the model's limits.
void print_joint_limit_warnings(std::FILE* out, const MeasurementSet& set, const Model& model);

}  // namespace poecal::app
