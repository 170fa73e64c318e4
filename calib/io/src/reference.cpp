#include "poecal/io/reference.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/numbers.hpp"

#include "reference_json.hpp"

#include <fmt/format.h>

namespace poecal {

namespace detail {

nlohmann::ordered_json references_json(const std::vector<Reference>& references) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Reference& r : references) a.push_back({{"label", r.label}, {"position_rms_m", r.position_rms}});
  return a;
}

}  // namespace detail

Reference parse_reference(std::string_view spec, std::string_view option) {
  const std::size_t eq = spec.rfind('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(fmt::format("{} '{}': expected LABEL=RMS_MM, e.g. \"FIGAROH joint offsets=4.23\"", option, spec));
  const std::string_view value = spec.substr(eq + 1);
  const ParsedNumber n = parse_number(value);
  if (!n) throw InputError(fmt::format("{} '{}': RMS_MM: {}", option, spec, number_error_text(n.error, value)));
  if (n.value < 0) throw InputError(fmt::format("{} '{}': RMS_MM must be >= 0 (mm), got {}", option, spec, n.value));
  return {std::string(spec.substr(0, eq)), n.value * 1e-3};
}

std::string with_references(std::string_view result_json, const std::vector<Reference>& references,
                            std::string_view source) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(result_json);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object", source));
  j.erase("references");
  if (!references.empty()) j["references"] = detail::references_json(references);
  return j.dump(2) + "\n";
}

}  // namespace poecal
