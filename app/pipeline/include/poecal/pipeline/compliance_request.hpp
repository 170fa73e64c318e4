// What `--compliance`, `--compliance-joints`, `--gravity`, `--payload` and `--estimate-payload`
// ask of a calibration, resolved against the robot and the data.
#pragma once

#include "poecal/core/compliance.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/compliance.hpp"
#include "poecal/estimate/identification.hpp"

#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

struct ComplianceRequest {
  bool enabled = false;                // --compliance, or implied by joints
  std::vector<std::string> joints;     // --compliance-joints: names or 1-based numbers; empty: chosen from the data
  Loading loading;                     // --gravity, --payload
  bool estimate_payload_mass = false;  // --estimate-payload
};

/// The joint (0-based) a name or a 1-based number means; InputError naming
/// `option` and the joints when there is none.
int joint_index(const Model& model, const std::string& name, std::string_view option);

/// Sets options.compliance when asked for, and returns the choice.
std::optional<ComplianceChoice> resolve_compliance(const ComplianceRequest& request, const Model& nominal,
                                                   const MeasurementSet& calibration, IdentificationOptions& options);

}  // namespace poecal::pipeline
