#include "poecal/pipeline/plan.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/input_guard.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/read_options.hpp"

#include <fmt/format.h>

#include <chrono>
#include <sstream>

namespace poecal::pipeline {

namespace {

/// Configurations drawn for the predicted verification floor.
constexpr int kVerificationPoses = 200;
/// Draws allowed per wanted configuration before the workspace filter counts as too strict.
constexpr int kDrawsPerPose = 100;

/// Row 1 of the file: lower limits; row 2: upper limits.
void apply_limits(Model& model, const std::string& path, const ReadOptions& read) {
  const Eigen::MatrixXd l = read_joints(path, read_options_for(read, model));
  if (l.rows() != model.dof() || l.cols() != 2)
    throw_input_error(path, 0, "",
                      "expected {} joint columns q1..q{} and two rows (lower, upper limits), got {} and {}",
                      model.dof(), model.dof(), l.rows(), l.cols());
  for (int i = 0; i < model.dof(); ++i) {
    if (!(l(i, 0) < l(i, 1)))
      throw_input_error(path, 0, fmt::format("q{}", i + 1), "the lower limit {} must be below the upper limit {}",
                        l(i, 0), l(i, 1));
    model.joints[static_cast<std::size_t>(i)].limits = {l(i, 0), l(i, 1)};
  }
}

/// `count` configurations within the limits whose tool origin is above z_min.
Eigen::MatrixXd draw_configurations(const Model& model, int count, double z_min, Random& rng) {
  Eigen::MatrixXd q(model.dof(), count);
  int kept = 0;
  for (long draws = 0; kept < count; ++draws) {
    if (draws > static_cast<long>(kDrawsPerPose) * count)
      throw InputError(fmt::format("--z-min {}: only {} of {} draws put the tool above the plane", z_min, kept, draws));
    const Eigen::VectorXd x = random_joints(model, 1, rng).col(0);
    if (forward_kinematics(model, x).p.z() > z_min) q.col(kept++) = x;
  }
  return q;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& q, const std::vector<int>& which) {
  Eigen::MatrixXd out(q.rows(), static_cast<Eigen::Index>(which.size()));
  for (std::size_t i = 0; i < which.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = q.col(which[i]);
  return out;
}

Eigen::MatrixXd read_candidates(const PlanCommandOptions& o, const Model& model, Random& rng) {
  const Eigen::MatrixXd candidates = o.candidates_file.empty()
                                         ? draw_configurations(model, o.candidates, o.z_min, rng)
                                         : read_joints(o.candidates_file, read_options_for(o.read, model));
  if (candidates.rows() != model.dof())
    throw_input_error(o.candidates_file, 1, "", "expected {} joint columns for robot '{}', got {}", model.dof(),
                      model.name, candidates.rows());
  if (o.select > candidates.cols())
    throw InputError(fmt::format("--select {}: only {} candidates", o.select, candidates.cols()));
  return candidates;
}

}  // namespace

PlanRun run_plan(const PlanCommandOptions& o, const Log& log) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot.robot},
                                               {"--candidates-file", o.candidates_file},
                                               {"--limits", o.limits}});
  Model model = load_robot(o.robot, log);
  if (!o.limits.empty()) apply_limits(model, o.limits, o.read);
  Random rng(o.seed);
  const Eigen::MatrixXd candidates = read_candidates(o, model, rng);

  PlanRun run;
  run.robot = model.name;
  run.candidates = candidates.cols();
  const auto start = std::chrono::steady_clock::now();
  const MinimalModel minimal(model);
  const CandidateSet set(minimal, candidates, o.plan);
  run.selected = select_poses(set, o.select, o.plan);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<int> random = random_selection(set.size(), o.select, rng);
  run.random = set.observability(random);
  const Eigen::MatrixXd verification = draw_configurations(model, kVerificationPoses, o.z_min, rng);
  const Eigen::VectorXd eta = Eigen::VectorXd::Zero(minimal.parameter_count());
  const auto floor_of = [&](const std::vector<int>& which) {
    Random none(0);
    const MeasurementSet set_of =
        simulate_measurements(model, columns(candidates, which), o.plan.kind, {}, none, "plan", o.plan.points);
    return statistical_floor(minimal, eta, set_of, o.plan.sigma, verification);
  };
  run.selected_floor = floor_of(run.selected.selected);
  run.random_floor = floor_of(random);

  std::ostringstream csv;
  write_joints(csv, columns(candidates, run.selected.selected));
  write_file_atomically(o.out, csv.str());
  return run;
}

}  // namespace poecal::pipeline
