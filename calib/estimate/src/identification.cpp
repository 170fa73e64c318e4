#include "poecal/estimate/identification.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/rigid_body.hpp"

#include <fmt/format.h>

#include "baseline_identification.hpp"
#include "identifier.hpp"

namespace poecal {

std::array<Vec3, 3> smr_layout(const MeasurementSet& data) {
  const std::vector<Vec3> layout = body_layout(data);
  if (layout.size() < 3) return {};
  return {layout[0], layout[1], layout[2]};
}

IdentificationResult identify(const MinimalModel& model, const MeasurementSet& data,
                              const IdentificationOptions& options) {
  options.validate();
  if (model.compliance() && is_baseline(options.method))
    throw UsageError(fmt::format("method {} identifies geometry only; compliance needs ml, robust, mim or tim",
                                 method_name(options.method)));
  detail::Identifier identifier(model, data, options);
  if (!is_baseline(options.method)) return identifier.run();
  identifier.check();
  return identifier.describe(detail::identify_baseline(model, data, options));
}

}  // namespace poecal
