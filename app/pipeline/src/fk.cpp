#include "poecal/pipeline/fk.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/read_options.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>
#include <system_error>

namespace poecal::pipeline {

namespace {

/// A file the user may still want (a measurement file) is only replaced when asked.
void refuse_existing(const std::string& out, bool force) {
  std::error_code ec;
  if (!force && std::filesystem::exists(out, ec))
    throw UsageError(fmt::format("--out '{}': the file exists; give a new file, or --force to replace it", out));
}

}  // namespace

FkRun run_fk(const FkOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot.robot}, {"--joints", o.joints}});
  refuse_existing(o.out, o.force);
  const Model model = load_robot(o.robot, log);
  const Eigen::MatrixXd joints = read_model_joints(o.joints, o.read, model, log);
  FkRun run{model.name, {}};
  Random unused(0);  // no noise is drawn
  run.set = simulate_measurements(model, joints, o.kind, {}, unused, o.out, o.points);
  std::ostringstream csv;
  write_measurements(csv, run.set);
  write_file_atomically(o.out, csv.str());
  return run;
}

}  // namespace poecal::pipeline
