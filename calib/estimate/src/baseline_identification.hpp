// Internal: identification with a baseline model of docs/method.md, with the same
// error y, stopping rule and damping as the POE methods; the result is
// carried over into eta.
#pragma once

#include "poecal/estimate/identification.hpp"

namespace poecal::detail {

/// Fills eta, iterations, convergence and own_jacobian; the caller checks the
/// equation count first and fills in identifiability and the sigmas.
IdentificationResult identify_baseline(const MinimalModel& model, const MeasurementSet& data,
                                       const IdentificationOptions& options);

}  // namespace poecal::detail
