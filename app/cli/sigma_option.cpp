#include "sigma_option.hpp"

#include "poecal/io/numbers.hpp"

#include <string>

namespace poecal::app {

std::optional<NoiseSigma> parse_sigma(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  double v[2];
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    const ParsedNumber n = parse_number(parts[i]);
    if (!n || n.value <= 0) return std::nullopt;
    v[i] = n.value;
  }
  return NoiseSigma{v[0], v[1]};
}

CLI::Validator sigma_validator() {
  return CLI::Validator(
      [](std::string& s) { return parse_sigma(s) ? std::string() : "expected SP,SR: two positive numbers (m, rad)"; },
      "SP,SR");
}

}  // namespace poecal::app
