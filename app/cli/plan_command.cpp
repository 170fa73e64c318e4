// `poecal plan`: which configurations to measure.
#include "commands.hpp"

#include "poecal/pipeline/plan.hpp"

#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct PlanArgs {
  RobotArgs robot;
  pipeline::PlanCommandOptions options;
  std::string kind = "pose", criterion = "o1";  // as given, for the summary line
};

const std::vector<std::pair<std::string, PlanCriterion>> kCriteria{{"o1", PlanCriterion::o1},
                                                                   {"d", PlanCriterion::d},
                                                                   {"o5", PlanCriterion::o5}};

void print_row(const char* name, const Observability& o, const StatisticalFloor& f) {
  fmt::print("  {:<10} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g} {:>12.4g}", name, o.log_det, o.o1, o.o5,
             o.condition_number, f.position_rms * 1e3);
  if (f.orientation_rms) fmt::print(" {:>12.4g}", *f.orientation_rms * 1e3);
  fmt::print("\n");
}

int run(PlanArgs& a) {
  pipeline::PlanCommandOptions& o = a.options;
  o.robot = robot_source(a.robot);
  const pipeline::PlanRun run = pipeline::run_plan(o, console_log());
  fmt::print("plan: {} of {} candidates for {} ({} data, criterion {}), {} exchanges, {:.3f} s\n", o.select,
             run.candidates, run.robot, a.kind, a.criterion, run.selected.exchanges, run.seconds);
  fmt::print("  {:<10} {:>10} {:>10} {:>10} {:>10} {:>12}{}\n", "", "log det", "O1", "O5", "condition", "floor (mm)",
             o.plan.kind != MeasurementKind::point ? "  floor (mrad)" : "");
  print_row("selected", run.selected.observability, run.selected_floor);
  print_row("random", run.random, run.random_floor);
  fmt::print("wrote {} configurations to {}\n", o.select, o.out);
  return 0;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  PlanArgs& a = *args;
  pipeline::PlanCommandOptions& o = a.options;
  CLI::App* c = app.add_subcommand("plan", "Choose the configurations to measure: greedy selection on an observability "
                                           "criterion with exchange refinement");
  add_robot_options(*c, a.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  c->add_option("--candidates", o.candidates, "Random candidate configurations within the joint limits")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  c->add_option("--candidates-file", o.candidates_file, "Candidates from a CSV q1..qn instead");
  c->add_option("--select", o.select, "Configurations to select")->check(CLI::Range(1, 1000000))->capture_default_str();
  add_named_option(*c, "--kind", o.plan.kind, kind_values(true),
                   "Measurements planned: pose, smr3, point or points (a rigid body of --points markers)", &a.kind)
      ->default_str(a.kind);
  c->add_option("--points", o.plan.points,
                "k, the points of the rigid body of --kind points, laid out as simulate lays them out")
      ->check(CLI::Range(3, 80))
      ->capture_default_str();
  add_named_option(*c, "--criterion", o.plan.criterion, kCriteria,
                   "o1 (Borm and Menq), d (log det J^T J) or o5 (noise amplification)", &a.criterion)
      ->default_str(a.criterion);
  c->add_option("--limits", o.limits,
                "Joint limits: CSV q1..qn with the lower limits in row 1 and the upper in row 2 "
                "(default: the model's)");
  add_read_options(*c, o.read, false);
  c->add_option("--z-min", o.z_min, "Keep candidates whose tool origin is above this plane z (m, in {S})");
  add_parsed_option(*c, "--sigma", o.plan.sigma, pipeline::parse_sigma,
                    "SP,SR: noise sigmas (m, rad) that weight the rows and predict the floor")
      ->type_name("SP,SR")
      ->default_str("0.0005,0.005");
  c->add_option("--exchange-passes", o.plan.exchange_passes, "Exchange refinement passes after the greedy selection")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the candidates and the random baseline")->capture_default_str();
  c->add_option("--out", o.out, "CSV q1..qn of the selected configurations")->required();
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
