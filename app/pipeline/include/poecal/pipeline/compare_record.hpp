// A method study as the records compare.json and run_log.json hold: the
// settings, every method's spreads over the trials, every trial; the run
// times apart, in the run log, so that two runs write the same compare.json.
#pragma once

#include "poecal/estimate/method_study.hpp"
#include "poecal/record/compare_record.hpp"

namespace poecal::pipeline {

record::CompareRecord compare_record(const MethodStudy& study);

/// The threads, the study's wall time and each method's run times over the trials.
record::RunLog run_log(const MethodStudy& study, double wall_seconds);

}  // namespace poecal::pipeline
