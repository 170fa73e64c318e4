#include "compensate_command.hpp"
#include "input_guard.hpp"
#include "output.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/inverse_kinematics.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/measurement_csv.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <iterator>

namespace poecal::app {

void add_compensate_command(CLI::App& app, CompensateOptions& o) {
  CLI::App* c = app.add_subcommand("compensate", "Joint commands that put the calibrated robot at target tool poses");
  c->add_option("--robot", o.robot, "The nominal robot: built-in name, model file or URDF (its inverse solution is the seed)")
      ->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--model", o.model, "The calibrated model (calibrated.json of `poecal calibrate`)")->required();
  c->add_option("--targets", o.targets, "Target tool poses: CSV [q1..qn,]x,y,z,qw,qx,qy,qz (joint columns seed the solution)")
      ->required();
  c->add_option("--seed-joints", o.seed_joints, "Seeds: CSV q1..qn, one row per target");
  c->add_option("--out", o.out, "CSV to write: q1..qn,status,position_residual_m,orientation_residual_rad")->required();
}

namespace {

/// The seed of each target (dof x m): the targets' own joint columns, the
/// --seed-joints file, or else the nominal robot's inverse solution.
Eigen::MatrixXd seeds(const CompensateOptions& o, const Model& nominal, const MeasurementSet& targets) {
  const auto dof = static_cast<Eigen::Index>(nominal.dof());
  if (!o.seed_joints.empty()) {
    Eigen::MatrixXd q = read_joints(o.seed_joints);
    if (q.rows() != dof || q.cols() != targets.joints.cols())
      throw_input_error(o.seed_joints, 1, "", "expected {} joint columns and {} rows (one per target), got {} and {}", dof,
                        targets.joints.cols(), q.rows(), q.cols());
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

}  // namespace

int run_compensate(const CompensateOptions& o) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot},
                                               {"--model", o.model},
                                               {"--targets", o.targets},
                                               {"--seed-joints", o.seed_joints}});
  const Model nominal = load_robot(o.robot, o.urdf);
  const Model calibrated = load_model_file(o.model);
  if (calibrated.dof() != nominal.dof())
    throw_input_error(o.model, 0, "", "the calibrated model has {} joints, robot '{}' {}", calibrated.dof(), nominal.name,
                      nominal.dof());
  const MeasurementSet targets = read_targets(o.targets);
  const auto start = std::chrono::steady_clock::now();
  const Eigen::MatrixXd seed = seeds(o, nominal, targets);

  fmt::memory_buffer csv;
  for (int j = 0; j < calibrated.dof(); ++j) fmt::format_to(std::back_inserter(csv), "q{},", j + 1);
  fmt::format_to(std::back_inserter(csv), "status,position_residual_m,orientation_residual_rad\n");
  InverseKinematics ik(calibrated);
  int counts[3] = {0, 0, 0};
  double worst_p = 0, worst_w = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const IkSolution s = ik.solve(targets.poses[k], seed.col(static_cast<Eigen::Index>(k)));
    append_row(csv, s);
    ++counts[static_cast<int>(s.status)];
    if (s.status != IkStatus::reached)
      fmt::print(stderr, "poecal: warning: {}:{}: target {}: {} (residual {:.3g} m, {:.3g} rad)\n", targets.source,
                 targets.lines[k], k + 1, ik_status_name(s.status), s.position_residual, s.orientation_residual);
    else
      worst_p = std::max(worst_p, s.position_residual), worst_w = std::max(worst_w, s.orientation_residual);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(o.out, std::string_view(csv.data(), csv.size()));
  fmt::print("{} targets: {} reached (largest residual {:.2g} m, {:.2g} rad), {} singular, {} unreachable; {:.3f} s; wrote {}\n",
             targets.size(), counts[0], worst_p, worst_w, counts[1], counts[2], seconds, o.out);
  return 0;
}

}  // namespace poecal::app
