// The --noise SPEC option of simulate and compare (simulation.hpp, NoiseModel).
#pragma once

#include <CLI/CLI.hpp>

namespace poecal::app {

/// Checks an option value with parse_noise: a bad spec is a usage error that
/// lists the forms it accepts.
CLI::Validator noise_validator();

/// The option's help text.
inline constexpr const char* kNoiseHelp =
    "none, uniform:A,B (+-A m, +-B rad per axis), gauss:SP,SR (sigmas) or smr:S (per SMR coordinate)";

}  // namespace poecal::app
