#include "poecal/pipeline/compare.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/compare_record.hpp"
#include "poecal/record/compare_json.hpp"
#include "poecal/reports/compare_report.hpp"

#include <fmt/format.h>

#include <chrono>

namespace poecal::pipeline {

namespace {

void check_poses(const StudySettings& s, const Model& nominal) {
  const int fewest = minimum_calibration_poses(nominal, s.kind);
  if (s.calibration_poses < fewest)
    throw UsageError(fmt::format(
        "--poses: {} poses of {} data cannot determine the {} parameters of {}; expected {} to {}", s.calibration_poses,
        kind_name(s.kind), MinimalModel(nominal).parameter_count(), nominal.name, fewest, StudySettings::kMaxPoses));
}

}  // namespace

CompareRun run_compare(const CompareOptions& o, const Log& log) {
  const Model nominal = load_robot(o.robot, log);
  check_poses(o.settings, nominal);
  select_methods(o.settings.methods, nominal, o.settings.kind, o.settings.points);  // a usage error before any work
  OutputDir dir(o.out, o.force);
  CompareRun run;
  const auto start = std::chrono::steady_clock::now();
  run.study = run_method_study(nominal, o.settings, log.progress);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const record::CompareRecord compare = compare_record(run.study);
  const record::RunLog times = run_log(run.study, run.wall_seconds);
  dir.write("compare.json", record::to_json(compare));
  dir.write("run_log.json", record::to_json(times));
  if (o.report)
    for (const reports::ReportFile& f : reports::make_compare_report(compare, times)) {
      dir.write(f.name, f.content);
      ++run.report_files;
    }
  dir.commit();
  run.folder = dir.target();
  return run;
}

}  // namespace poecal::pipeline
