#include "poecal/pipeline/option_values.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/numbers.hpp"

#include <fmt/format.h>

#include <vector>

namespace poecal::pipeline {

namespace {

/// No noise model takes more than two values; a longer list is malformed.
constexpr std::size_t kMaxNoiseValues = 2;

[[noreturn]] void bad_noise(std::string_view spec, std::string_view option) {
  throw InputError(fmt::format("{}invalid noise '{}': expected none, uniform:A,B, gauss:SP,SR or smr:S "
                               "(metres and radians, non-negative)",
                               option.empty() ? "" : fmt::format("{}: ", option), spec));
}

std::vector<double> parse_values(std::string_view list, std::string_view spec, std::string_view option) {
  std::vector<double> values;
  while (true) {
    const std::size_t comma = list.find(',');
    const std::string_view field = list.substr(0, comma);
    const ParsedNumber v = parse_number(field);
    if (!v || v.value < 0 || values.size() == kMaxNoiseValues) bad_noise(spec, option);
    values.push_back(v.value);
    if (comma == std::string_view::npos) return values;
    list.remove_prefix(comma + 1);
  }
}

}  // namespace

NoiseModel parse_noise(std::string_view spec, std::string_view option) {
  if (spec == "none") return {};
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) bad_noise(spec, option);
  const std::string_view type = spec.substr(0, colon);
  const std::vector<double> v = parse_values(spec.substr(colon + 1), spec, option);
  if (type == "uniform" && v.size() == 2) return {NoiseModel::Type::uniform, v[0], v[1]};
  if (type == "gauss" && v.size() == 2) return {NoiseModel::Type::gauss, v[0], v[1]};
  if (type == "smr" && v.size() == 1) return {NoiseModel::Type::smr, v[0], 0.0};
  bad_noise(spec, option);
}

record::Reference parse_reference(std::string_view spec, std::string_view option) {
  const std::size_t eq = spec.rfind('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(fmt::format("{} '{}': expected LABEL=RMS_MM, e.g. \"FIGAROH joint offsets=4.23\"", option, spec));
  const std::string_view value = spec.substr(eq + 1);
  const ParsedNumber n = parse_number(value);
  if (!n) throw InputError(fmt::format("{} '{}': RMS_MM: {}", option, spec, number_error_text(n.error, value)));
  if (n.value < 0) throw InputError(fmt::format("{} '{}': RMS_MM must be >= 0 (mm), got {}", option, spec, n.value));
  return {std::string(spec.substr(0, eq)), n.value * 1e-3};
}

}  // namespace poecal::pipeline
