#include "poecal/pipeline/cross_validation.hpp"

#include "poecal/estimate/method.hpp"

namespace poecal::pipeline {

std::vector<CrossValidationVariant> cross_validation_variants(const IdentificationOptions& options) {
  const std::string method(method_name(options.method));
  if (!options.compliance) return {{method, options}};
  // the geometric model beside it: does the compliance help on held-out poses?
  IdentificationOptions geometric = options;
  geometric.compliance.reset();
  return {{method + " + compliance", options}, {method + " geometric", geometric}};
}

void check_cross_validation(const CrossValidationRequest& request, const MeasurementSet& calibration) {
  if (request.folds != 0) assign_folds(calibration.size(), request.folds, request.seed);
}

CrossValidation run_cross_validation(const CrossValidationRequest& request, const Model& nominal,
                                     const MeasurementSet& calibration, const IdentificationOptions& options,
                                     RegistrationMode registration, const Log& log) {
  CrossValidation cv = cross_validate(nominal, calibration, cross_validation_variants(options), registration,
                                      request.folds, request.seed, log.progress);
  for (const std::string& w : cv.warnings()) log.warn(w);
  return cv;
}

record::CrossValidationInfo cross_validation_record(const CrossValidation& cv) {
  record::CrossValidationInfo r{cv.folds, cv.seed, static_cast<int>(cv.poses), {}};
  for (const VariantValidation& v : cv.variants)
    r.variants.push_back({v.label, v.position_rms, v.orientation_rms, v.fold_position_rms, v.failed_folds()});
  return r;
}

}  // namespace poecal::pipeline
