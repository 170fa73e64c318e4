#include "sigma_option.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace poecal::app {

std::optional<NoiseSigma> parse_sigma(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  double v[2];
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    const auto [end, ec] = std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), v[i]);
    if (parts[i].empty() || ec != std::errc() || end != parts[i].data() + parts[i].size() || !std::isfinite(v[i]) ||
        v[i] <= 0)
      return std::nullopt;
  }
  return NoiseSigma{v[0], v[1]};
}

CLI::Validator sigma_validator() {
  return CLI::Validator(
      [](std::string& s) { return parse_sigma(s) ? std::string() : "expected SP,SR: two positive numbers (m, rad)"; },
      "SP,SR");
}

}  // namespace poecal::app
