#include "poecal/pipeline/option_values.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/numbers.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <optional>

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

NoiseSigma parse_sigma(std::string_view text) {
  const std::size_t comma = text.find(',');
  double v[2];
  const std::string_view parts[2] = {text.substr(0, comma), comma == text.npos ? "" : text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    const ParsedNumber n = parse_number(parts[i]);
    if (comma == text.npos || !n || n.value <= 0) throw InputError("expected SP,SR: two positive numbers (m, rad)");
    v[i] = n.value;
  }
  return {v[0], v[1]};
}

namespace {

/// Comma-separated finite numbers, or nullopt.
std::optional<std::vector<double>> parse_numbers(std::string_view text) {
  std::vector<double> values;
  while (true) {
    const std::size_t comma = text.find(',');
    const ParsedNumber n = parse_number(text.substr(0, comma));
    if (!n || !std::isfinite(n.value)) return std::nullopt;
    values.push_back(n.value);
    if (comma == text.npos) return values;
    text.remove_prefix(comma + 1);
  }
}

}  // namespace

Vec3 parse_vector3(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || v->size() != 3) throw InputError(fmt::format("'{}' is not X,Y,Z: three numbers", text));
  return {(*v)[0], (*v)[1], (*v)[2]};
}

Payload parse_payload(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || (v->size() != 1 && v->size() != 4) || (*v)[0] < 0)
    throw InputError(fmt::format("'{}' is not MASS[,X,Y,Z]: a mass in kg >= 0 and its centre in the tool frame (m)",
                                 text));
  return {(*v)[0], v->size() == 4 ? Vec3((*v)[1], (*v)[2], (*v)[3]) : Vec3::Zero()};
}

std::pair<int, int> parse_size(std::string_view text) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  const auto a = std::from_chars(text.data(), text.data() + (x == text.npos ? text.size() : x), w);
  if (x != text.npos) {
    const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    if (a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() && b.ptr == text.data() + text.size() &&
        w > 0 && h > 0)
      return {w, h};
  }
  throw InputError(fmt::format("'{}' is not a size WIDTHxHEIGHT in pixels, e.g. 1280x960", text));
}

double parse_magnify(std::string_view text) {
  if (text == "auto") return 0;
  std::string_view trimmed = text;
  while (!trimmed.empty() && trimmed.front() == ' ') trimmed.remove_prefix(1);
  while (!trimmed.empty() && trimmed.back() == ' ') trimmed.remove_suffix(1);
  const ParsedNumber k = parse_number(trimmed);
  if (!k || k.value <= 0) throw InputError(fmt::format("'{}' is not a positive factor or 'auto'", text));
  return k.value;
}

std::string method_names() {
  std::string names;
  for (Method m : all_methods()) names += fmt::format("{}{}", names.empty() ? "" : ", ", method_name(m));
  return names;
}

std::vector<Method> parse_method_list(std::string_view list) {
  std::vector<Method> methods;
  if (list.empty() || list == "all") return methods;
  while (true) {
    const std::size_t comma = list.find(',');
    const std::string_view name = list.substr(0, comma);
    const std::optional<Method> m = parse_method(name);
    if (!m)
      throw UsageError(fmt::format("--methods: unknown method '{}'; expected a comma-separated list of {} (or all)",
                                   name, method_names()));
    methods.push_back(*m);
    if (comma == std::string_view::npos) return methods;
    list.remove_prefix(comma + 1);
  }
}

}  // namespace poecal::pipeline
