// `poecal compare`: a Monte Carlo comparison of the identification methods.
#include "commands.hpp"

#include "poecal/pipeline/compare.hpp"

#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct CompareArgs {
  RobotArgs robot{"kr500", {}, {}, {}, false};
  pipeline::CompareOptions options;
  std::string methods;                       // comma-separated; empty: all
  std::string noise = "gauss:0.0005,0.005";  // the paper's Calibration II, as given
  bool no_report = false;
};

int run(CompareArgs& a) {
  pipeline::CompareOptions& o = a.options;
  o.robot = robot_source(a.robot);
  o.settings.methods = pipeline::parse_method_list(a.methods);
  o.report = !a.no_report;
  const pipeline::CompareRun run = pipeline::run_compare(o, console_log());
  fmt::print("{}", run.study.full_report());
  const std::string d = run.folder.string();
  fmt::print("wrote {}/compare.json and {}/run_log.json (run times: {:.2f} s on {} threads)\n", d, d, run.wall_seconds,
             run.study.threads);
  if (run.report_files > 0)
    fmt::print("wrote {}/compare.pdf and {} figure files into {}/figures/\n", d, run.report_files - 1, d);
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CompareArgs& a = *args;
  StudySettings& s = a.options.settings;
  CLI::App* c = app.add_subcommand(
      "compare", "Compare the identification methods in a Monte Carlo study of simulated calibrations (each trial "
                 "its own actual robot and noise); write compare.json, compare.pdf and figures/*.png");
  add_robot_options(*c, a.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")
      ->capture_default_str();
  add_named_option(*c, "--kind", s.kind, kind_values(true),
                   "Calibration data: pose, smr3, point or points (a rigid body of --points markers)")
      ->default_str("pose");
  c->add_option("--points", s.points, "k, the points of the rigid body of --kind points (as simulate's --points)")
      ->check(CLI::Range(std::size_t{3}, StudySettings::kMaxPoints))
      ->capture_default_str();
  add_noise_option(*c, s.noise, a.noise);
  c->add_option("--poses", s.calibration_poses, "Calibration poses per trial")
      ->check(CLI::Range(1, StudySettings::kMaxPoses))
      ->capture_default_str();
  c->add_option("--verification", s.verification_poses, "Noise-free verification poses per trial")
      ->check(CLI::Range(1, StudySettings::kMaxPoses))
      ->capture_default_str();
  c->add_option("--trials", s.trials, "Trials")->check(CLI::Range(1, StudySettings::kMaxTrials))->capture_default_str();
  c->add_option("--methods", a.methods,
                "Comma-separated methods (" + pipeline::method_names() +
                    "); default: all that can handle the data kind");
  c->add_option("--seed", s.seed,
                "Seed of the study: each trial's robot, poses and noise derive from it and the "
                "trial's index")
      ->capture_default_str();
  c->add_option("--threads", s.threads, "Worker threads (0: one per core); the results do not depend on it")
      ->check(CLI::Range(0, StudySettings::kMaxThreads))
      ->capture_default_str();
  c->add_option("--max-iterations", s.max_iterations, "Most updates of the parameters per calibration")
      ->check(CLI::Range(1, IdentificationOptions::kMaxIterations))
      ->capture_default_str();
  c->add_option("--out", a.options.out, "Output folder")->capture_default_str();
  c->add_flag("--force", a.options.force, std::string(kForceHelp));
  c->add_flag("--no-report", a.no_report, "Do not write compare.pdf and figures/*.png");
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
