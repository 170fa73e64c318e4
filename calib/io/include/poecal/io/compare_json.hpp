// compare.json and run_log.json of a method study.
#pragma once

#include "poecal/estimate/method_study.hpp"

#include <string>

namespace poecal {

/// compare.json (schema poecal.compare/1): settings, per-method summaries and
/// every trial, without run times (they differ between runs).
std::string study_to_json(const MethodStudy& study);

/// run_log.json (schema poecal.compare-run/1): what compare.json leaves out,
/// the threads, the study's wall time and each method's run times over the trials.
std::string study_run_log_json(const MethodStudy& study, double wall_seconds);

}  // namespace poecal
