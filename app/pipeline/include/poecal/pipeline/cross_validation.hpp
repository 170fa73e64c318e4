// calibrate --cross-validate K as a step of the calibration run: which
// variants it scores, running them with progress and warnings, and their
// record in result.json (docs/cross-validation.md).
#pragma once

#include "poecal/estimate/cross_validation.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/record/result_record.hpp"

#include <cstdint>
#include <vector>

namespace poecal::pipeline {

/// --cross-validate K [--cv-seed S]; folds 0: none.
struct CrossValidationRequest {
  int folds = 0;
  std::uint64_t seed = kDefaultCrossValidationSeed;
};

/// The variants a run scores: its own options, labelled by the method. A
/// model option (compliance) adds the geometric model beside it as one more entry.
std::vector<CrossValidationVariant> cross_validation_variants(const IdentificationOptions& options);

/// UsageError naming --cross-validate unless the request fits the set: before
/// the calibration, so that a wrong K costs no time.
void check_cross_validation(const CrossValidationRequest& request, const MeasurementSet& calibration);

/// The variants of `options` cross-validated as `request` asks, with progress
/// (folds) and a warning per failed fold on `log`.
CrossValidation run_cross_validation(const CrossValidationRequest& request, const Model& nominal,
                                     const MeasurementSet& calibration, const IdentificationOptions& options,
                                     RegistrationMode registration, const Log& log);

record::CrossValidationInfo cross_validation_record(const CrossValidation& cv);

}  // namespace poecal::pipeline
