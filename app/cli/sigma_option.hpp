// The --sigma SP,SR option of calibrate and plan: noise standard deviations.
#pragma once

#include "poecal/estimate/identification.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string_view>

namespace poecal::app {

/// "SP,SR" with both positive and finite, or nullopt.
std::optional<NoiseSigma> parse_sigma(std::string_view text);

/// Checks an option value with parse_sigma.
CLI::Validator sigma_validator();

}  // namespace poecal::app
