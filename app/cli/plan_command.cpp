#include "plan_command.hpp"
#include "input_guard.hpp"
#include "output.hpp"
#include "sigma_option.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/estimate/pose_plan.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/estimate/statistical_floor.hpp"
#include "poecal/io/measurement_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace poecal::app {

namespace {

/// Configurations drawn for the predicted verification floor.
constexpr int kVerificationPoses = 200;
/// Draws allowed per wanted configuration before the workspace filter counts as too strict.
constexpr int kDrawsPerPose = 100;

MeasurementKind kind_of(const std::string& name) {
  return name == "pose" ? MeasurementKind::pose : name == "smr3" ? MeasurementKind::smr3 : MeasurementKind::point;
}

/// Row 1 of the file: lower limits; row 2: upper limits.
void apply_limits(Model& model, const std::string& path) {
  const Eigen::MatrixXd l = read_joints(path);
  if (l.rows() != model.dof() || l.cols() != 2)
    throw_input_error(path, 0, "", "expected {} joint columns q1..q{} and two rows (lower, upper limits), got {} and {}",
                      model.dof(), model.dof(), l.rows(), l.cols());
  for (int i = 0; i < model.dof(); ++i) {
    if (!(l(i, 0) < l(i, 1)))
      throw_input_error(path, 0, fmt::format("q{}", i + 1), "the lower limit {} must be below the upper limit {}", l(i, 0),
                        l(i, 1));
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

void print_row(const char* name, const Observability& o, const StatisticalFloor& f) {
  fmt::print("  {:<10} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g} {:>12.4g}", name, o.log_det, o.o1, o.o5, o.condition_number,
             f.position_rms * 1e3);
  if (f.orientation_rms) fmt::print(" {:>12.4g}", *f.orientation_rms * 1e3);
  fmt::print("\n");
}

}  // namespace

void add_plan_command(CLI::App& app, PlanCommandOptions& o) {
  CLI::App* c = app.add_subcommand("plan", "Choose the configurations to measure: greedy selection on an observability "
                                           "criterion with exchange refinement");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--candidates", o.candidates, "Random candidate configurations within the joint limits")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  c->add_option("--candidates-file", o.candidates_file, "Candidates from a CSV q1..qn instead");
  c->add_option("--select", o.select, "Configurations to select")->check(CLI::Range(1, 1000000))->capture_default_str();
  c->add_option("--kind", o.kind, "Measurements planned: pose, smr3 or point")
      ->check(CLI::IsMember({"pose", "smr3", "point"}))
      ->capture_default_str();
  c->add_option("--criterion", o.criterion, "o1 (Borm and Menq), d (log det J^T J) or o5 (noise amplification)")
      ->check(CLI::IsMember({"o1", "d", "o5"}))
      ->capture_default_str();
  c->add_option("--limits", o.limits, "Joint limits: CSV q1..qn with the lower limits in row 1 and the upper in row 2 "
                                      "(default: the model's)");
  c->add_option("--z-min", o.z_min, "Keep candidates whose tool origin is above this plane z (m, in {S})");
  c->add_option("--sigma", o.sigma, "SP,SR: noise sigmas (m, rad) that weight the rows and predict the floor")
      ->check(sigma_validator())
      ->capture_default_str();
  c->add_option("--exchange-passes", o.exchange_passes, "Exchange refinement passes after the greedy selection")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the candidates and the random baseline")->capture_default_str();
  c->add_option("--out", o.out, "CSV q1..qn of the selected configurations")->required();
}

int run_plan(const PlanCommandOptions& o) {
  refuse_overwriting_inputs({"--out", o.out},
                            {{"--robot", o.robot}, {"--candidates-file", o.candidates_file}, {"--limits", o.limits}});
  Model model = load_robot(o.robot, o.urdf);
  if (!o.limits.empty()) apply_limits(model, o.limits);
  PlanOptions options;
  options.kind = kind_of(o.kind);
  options.criterion = *parse_plan_criterion(o.criterion);
  options.sigma = *parse_sigma(o.sigma);
  options.exchange_passes = o.exchange_passes;
  Random rng(o.seed);
  const Eigen::MatrixXd candidates =
      o.candidates_file.empty() ? draw_configurations(model, o.candidates, o.z_min, rng) : read_joints(o.candidates_file);
  if (candidates.rows() != model.dof())
    throw_input_error(o.candidates_file, 1, "", "expected {} joint columns for robot '{}', got {}", model.dof(), model.name,
                      candidates.rows());
  if (o.select > candidates.cols())
    throw InputError(fmt::format("--select {}: only {} candidates", o.select, candidates.cols()));

  const auto start = std::chrono::steady_clock::now();
  const MinimalModel minimal(model);
  const CandidateSet set(minimal, candidates, options);
  const PoseSelection chosen = select_poses(set, o.select, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<int> random = random_selection(set.size(), o.select, rng);

  const Eigen::MatrixXd verification = draw_configurations(model, kVerificationPoses, o.z_min, rng);
  const Eigen::VectorXd eta = Eigen::VectorXd::Zero(minimal.parameter_count());
  const auto floor_of = [&](const std::vector<int>& which) {
    Random none(0);
    const MeasurementSet set_of = simulate_measurements(model, columns(candidates, which), options.kind, {}, none, "plan");
    return statistical_floor(minimal, eta, set_of, options.sigma, verification);
  };
  fmt::print("plan: {} of {} candidates for {} ({} data, criterion {}), {} exchanges, {:.3f} s\n", o.select,
             candidates.cols(), model.name, o.kind, o.criterion, chosen.exchanges, seconds);
  fmt::print("  {:<10} {:>10} {:>10} {:>10} {:>10} {:>12}{}\n", "", "log det", "O1", "O5", "condition", "floor (mm)",
             options.kind != MeasurementKind::point ? "  floor (mrad)" : "");
  print_row("selected", chosen.observability, floor_of(chosen.selected));
  print_row("random", set.observability(random), floor_of(random));

  std::ostringstream csv;
  write_joints(csv, columns(candidates, chosen.selected));
  write_file_atomically(o.out, csv.str());
  fmt::print("wrote {} configurations to {}\n", o.select, o.out);
  return 0;
}

}  // namespace poecal::app
