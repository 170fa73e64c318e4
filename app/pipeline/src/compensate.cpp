#include "poecal/pipeline/compensate.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/inverse_kinematics.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/read_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iterator>

namespace poecal::pipeline {

namespace {

/// The seed of each target (dof x m): the targets' own joint columns, the
/// --seed-joints file, or else the nominal robot's inverse solution.
Eigen::MatrixXd seeds(const CompensateOptions& o, const Model& nominal, const MeasurementSet& targets) {
  const auto dof = static_cast<Eigen::Index>(nominal.dof());
  if (!o.seed_joints.empty()) {
    Eigen::MatrixXd q = read_joints(o.seed_joints, read_options_for(o.read, nominal));
    if (q.rows() != dof || q.cols() != targets.joints.cols())
      throw_input_error(o.seed_joints, 1, "", "expected {} joint columns and {} rows (one per target), got {} and {}",
                        dof, targets.joints.cols(), q.rows(), q.cols());
    return q;
  }
  if (targets.dof() > 0) {
    check_joint_count(targets, nominal);
    return targets.joints;
  }
  InverseKinematics ik(nominal);
  Eigen::MatrixXd q(dof, static_cast<Eigen::Index>(targets.size()));
  for (std::size_t k = 0; k < targets.size(); ++k)
    q.col(static_cast<Eigen::Index>(k)) = ik.solve(targets.poses[k], Eigen::VectorXd::Zero(dof)).q;
  return q;
}

/// An unreachable row gets empty joint fields: a controller reading the file
/// must not move there.
void append_row(fmt::memory_buffer& csv, const IkSolution& s) {
  for (Eigen::Index j = 0; j < s.q.size(); ++j) {
    if (j) csv.push_back(',');
    if (s.status != IkStatus::unreachable) fmt::format_to(std::back_inserter(csv), "{}", s.q[j]);
  }
  fmt::format_to(std::back_inserter(csv), ",{},{},{}\n", ik_status_name(s.status), s.position_residual,
                 s.orientation_residual);
}

void add_solution(CompensationRun& run, const IkSolution& s) {
  switch (s.status) {
    case IkStatus::reached:
      ++run.reached;
      run.worst_position = std::max(run.worst_position, s.position_residual);
      run.worst_orientation = std::max(run.worst_orientation, s.orientation_residual);
      break;
    case IkStatus::singular: ++run.singular; break;
    case IkStatus::unreachable: ++run.unreachable; break;
  }
}

}  // namespace

CompensationRun run_compensation(const CompensateOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot.robot},
                                               {"--model", o.model},
                                               {"--targets", o.targets},
                                               {"--seed-joints", o.seed_joints}});
  const Model nominal = load_robot(o.robot, log);
  const Model calibrated = load_model_file(o.model);
  if (calibrated.dof() != nominal.dof())
    throw_input_error(o.model, 0, "", "the calibrated model has {} joints, robot '{}' {}", calibrated.dof(),
                      nominal.name, nominal.dof());
  ReadNotes notes;
  const MeasurementSet targets = read_targets(o.targets, read_options_for(o.read, nominal), &notes);
  warn_all(notes, log);
  const auto start = std::chrono::steady_clock::now();
  const Eigen::MatrixXd seed = seeds(o, nominal, targets);

  fmt::memory_buffer csv;
  for (int j = 0; j < calibrated.dof(); ++j) fmt::format_to(std::back_inserter(csv), "q{},", j + 1);
  fmt::format_to(std::back_inserter(csv), "status,position_residual_m,orientation_residual_rad\n");
  InverseKinematics ik(calibrated);
  CompensationRun run;
  run.targets = targets.size();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const IkSolution s = ik.solve(targets.poses[k], seed.col(static_cast<Eigen::Index>(k)));
    append_row(csv, s);
    add_solution(run, s);
    if (s.status != IkStatus::reached)
      log.warn(fmt::format("{}:{}: target {}: {} (residual {:.3g} m, {:.3g} rad)", targets.source, targets.lines[k],
                           k + 1, ik_status_name(s.status), s.position_residual, s.orientation_residual));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(o.out, std::string_view(csv.data(), csv.size()));
  return run;
}

}  // namespace poecal::pipeline
