#include "compare_command.hpp"

#include "noise_option.hpp"
#include "output.hpp"
#include "output_folder.hpp"
#include "study_progress.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/method_study.hpp"
#include "poecal/reports/compare_report.hpp"
#include "poecal/pipeline/option_values.hpp"
#include "poecal/pipeline/compare_record.hpp"
#include "poecal/record/compare_json.hpp"

#include <fmt/format.h>

#include <chrono>
#include <string_view>
#include <vector>

namespace poecal::app {

namespace {

constexpr int kMaxPoses = 100000;
constexpr int kMaxTrials = 100000;

std::string method_list() {
  std::string names;
  for (Method m : all_methods()) names += fmt::format("{}{}", names.empty() ? "" : ", ", method_name(m));
  return names;
}

/// "tim,mim,ml": each name known, in the order given; empty: all.
std::vector<Method> parse_methods(std::string_view list) {
  std::vector<Method> methods;
  if (list.empty() || list == "all") return methods;
  while (true) {
    const std::size_t comma = list.find(',');
    const std::string_view name = list.substr(0, comma);
    const std::optional<Method> m = parse_method(name);
    if (!m)
      throw UsageError(fmt::format("--methods: unknown method '{}'; expected a comma-separated list of {} (or all)",
                                   name, method_list()));
    methods.push_back(*m);
    if (comma == std::string_view::npos) return methods;
    list.remove_prefix(comma + 1);
  }
}

MeasurementKind parse_kind(const std::string& kind) {
  return kind == "pose" ? MeasurementKind::pose : kind == "smr3" ? MeasurementKind::smr3 : MeasurementKind::point;
}

StudySettings study_settings(const CompareOptions& o, const Model& nominal) {
  StudySettings s;
  s.kind = parse_kind(o.kind);
  s.noise = pipeline::parse_noise(o.noise);
  s.calibration_poses = o.poses;
  s.verification_poses = o.verification;
  s.trials = o.trials;
  s.methods = parse_methods(o.methods);
  s.seed = o.seed;
  s.threads = o.threads;
  s.max_iterations = o.max_iterations;
  const int fewest = minimum_calibration_poses(nominal, s.kind);
  if (o.poses < fewest)
    throw UsageError(fmt::format("--poses: {} poses of {} data cannot determine the {} parameters of {}; expected {} to {}",
                                 o.poses, o.kind, MinimalModel(nominal).parameter_count(), nominal.name, fewest,
                                 kMaxPoses));
  return s;
}

void print_summary(std::FILE* out, const MethodStudy& study) {
  const StudySettings& s = study.settings;
  fmt::print(out, "{}: {} trials, {} data, {} calibration + {} verification poses; verification errors, median "
                  "[quartiles] over the trials\n",
             study.robot, s.trials, kind_name(s.kind), s.calibration_poses, s.verification_poses);
  fmt::print(out, "{:<8} {:>28} {:>28} {:>8} {:>6} {:>7}\n", "method", "position RMS (mm)", "orientation RMS (mrad)",
             "/floor", "iter", "failed");
  const auto cell = [](const Spread& v) {
    return fmt::format("{:.4f} [{:.4f}, {:.4f}]", v.median * 1e3, v.q1 * 1e3, v.q3 * 1e3);
  };
  for (std::size_t i = 0; i < study.methods.size(); ++i) {
    const MethodSummary m = summarize_method(study, i);
    fmt::print(out, "{:<8} {:>28} {:>28} {:>8} {:>6.1f} {:>7}\n", method_name(m.method), cell(m.position_rms),
               m.orientation_rms ? cell(*m.orientation_rms) : "-",
               m.floor_ratio ? fmt::format("{:.2f}", m.floor_ratio->median) : "-", m.iterations.median, m.failed);
  }
  std::vector<double> floor;
  for (const TrialResult& t : study.trials)
    if (t.floor) floor.push_back(t.floor->position_rms);
  if (!floor.empty()) fmt::print(out, "statistical floor (position RMS, median): {:.4f} mm\n", spread(floor).median * 1e3);
  for (const SkippedMethod& k : study.skipped)
    fmt::print(out, "skipped {}: {}\n", method_name(k.method), k.reason);
}

}  // namespace

void add_compare_command(CLI::App& app, CompareOptions& o) {
  CLI::App* c = app.add_subcommand(
      "compare", "Compare the identification methods in a Monte Carlo study of simulated calibrations (each trial "
                 "its own actual robot and noise); write compare.json, compare.pdf and figures/*.png");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")
      ->capture_default_str();
  add_urdf_options(*c, o.urdf);
  c->add_option("--kind", o.kind, "Calibration data: pose, smr3 or point")
      ->check(CLI::IsMember({"pose", "smr3", "point"}))
      ->capture_default_str();
  c->add_option("--noise", o.noise, kNoiseHelp)->check(noise_validator())->capture_default_str();
  c->add_option("--poses", o.poses, "Calibration poses per trial")->check(CLI::Range(1, kMaxPoses))->capture_default_str();
  c->add_option("--verification", o.verification, "Noise-free verification poses per trial")
      ->check(CLI::Range(1, kMaxPoses))
      ->capture_default_str();
  c->add_option("--trials", o.trials, "Trials")->check(CLI::Range(1, kMaxTrials))->capture_default_str();
  c->add_option("--methods", o.methods, "Comma-separated methods (" + method_list() + "); default: all that can "
                                        "handle the data kind");
  c->add_option("--seed", o.seed, "Seed of the study: each trial's robot, poses and noise derive from it and the "
                                  "trial's index")
      ->capture_default_str();
  c->add_option("--threads", o.threads, "Worker threads (0: one per core); the results do not depend on it")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  c->add_option("--max-iterations", o.max_iterations, "Most updates of the parameters per calibration")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  c->add_option("--out", o.out, "Output folder")->capture_default_str();
  c->add_flag("--force", o.force, std::string(kForceHelp));
  c->add_flag("--no-report", o.no_report, "Do not write compare.pdf and figures/*.png");
}

int run_compare(const CompareOptions& o) {
  const Model nominal = load_robot(o.robot, o.urdf);
  const StudySettings settings = study_settings(o, nominal);
  select_methods(settings.methods, nominal, settings.kind);  // a usage error before any work
  OutputDir dir(o.out, o.force);
  ProgressReport progress(stderr, "trials");
  const auto start = std::chrono::steady_clock::now();
  const MethodStudy study = run_method_study(nominal, settings, [&](int done, int total) { progress.update(done, total); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const record::CompareRecord compare = pipeline::compare_record(study);
  const record::RunLog run_log = pipeline::run_log(study, wall);
  dir.write("compare.json", record::to_json(compare));
  dir.write("run_log.json", record::to_json(run_log));
  std::size_t figures = 0;
  if (!o.no_report)
    for (const reports::ReportFile& f : reports::make_compare_report(compare, run_log)) {
      dir.write(f.name, f.content);
      ++figures;
    }
  dir.commit();
  print_summary(stdout, study);
  const std::string d = dir.target().string();
  fmt::print("wrote {}/compare.json and {}/run_log.json (run times: {:.2f} s on {} threads)\n", d, d, wall,
             study.threads);
  if (figures > 0) fmt::print("wrote {}/compare.pdf and {} figure files into {}/figures/\n", d, figures - 1, d);
  return 0;
}

}  // namespace poecal::app
