// The text forms of option values that name more than one number: the
// noise of simulations ("gauss:SP,SR"). Numbers are read as numbers.hpp
// reads them, the same under every locale.
#pragma once

#include "poecal/estimate/simulation.hpp"

#include <string_view>

namespace poecal {

/// `none`, `uniform:A,B`, `gauss:SP,SR` or `smr:S` (NoiseModel); InputError
/// naming `option` (if not empty) on a bad spec.
NoiseModel parse_noise(std::string_view spec, std::string_view option = "--noise");

}  // namespace poecal
