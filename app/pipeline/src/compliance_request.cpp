#include "poecal/pipeline/compliance_request.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>

namespace poecal::pipeline {

namespace {

std::string joint_names(const Model& model) {
  std::vector<std::string> names;
  for (int i = 0; i < model.dof(); ++i)
    names.push_back(model.urdf ? model.urdf->joints[static_cast<std::size_t>(i)].joint : fmt::format("{}", i + 1));
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

int joint_index(const Model& model, const std::string& name, std::string_view option) {
  if (model.urdf)
    for (int i = 0; i < model.dof(); ++i)
      if (model.urdf->joints[static_cast<std::size_t>(i)].joint == name) return i;
  int number = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), number);
  if (ec == std::errc() && end == name.data() + name.size() && number >= 1 && number <= model.dof()) return number - 1;
  throw InputError(fmt::format("{}: robot '{}' has no joint '{}'; its joints are {}", option, model.name, name,
                               joint_names(model)));
}

std::optional<ComplianceChoice> resolve_compliance(const ComplianceRequest& request, const Model& nominal,
                                                   const MeasurementSet& calibration, IdentificationOptions& options) {
  if (!request.enabled && request.joints.empty()) {
    if (request.estimate_payload_mass)
      throw UsageError("--estimate-payload: the payload's mass shows only in the joints' deflections; add "
                       "--compliance or --compliance-joints");
    return std::nullopt;
  }
  std::vector<int> asked;
  for (const std::string& name : request.joints) asked.push_back(joint_index(nominal, name, "--compliance-joints"));
  ComplianceChoice choice = choose_compliant_joints(nominal, calibration, request.loading, asked);
  if (choice.joints.empty())
    throw InputError(fmt::format("--compliance: no joint of robot '{}' carries a load that varies over {}: there is "
                                 "no compliance to identify",
                                 nominal.name, calibration.source));
  options.compliance = ComplianceSpec{choice.joints, request.loading, request.estimate_payload_mass};
  return choice;
}

}  // namespace poecal::pipeline
