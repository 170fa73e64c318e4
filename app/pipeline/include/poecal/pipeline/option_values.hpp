// The text forms of option values that hold more than one number: the noise
// of simulations ("gauss:SP,SR"), a published figure ("LABEL=RMS_MM").
// Numbers are read as poecal/io/numbers.hpp reads them, the same under every
// locale; a bad value is an InputError naming the option.
#pragma once

#include "poecal/estimate/simulation.hpp"
#include "poecal/record/result_record.hpp"

#include <string_view>

namespace poecal::pipeline {

/// `none`, `uniform:A,B`, `gauss:SP,SR` or `smr:S` (NoiseModel); InputError
/// naming `option` (if not empty) on a bad spec.
NoiseModel parse_noise(std::string_view spec, std::string_view option = "--noise");

/// "LABEL=RMS_MM" -> {LABEL, RMS_MM / 1000}; the last '=' splits, so a label may
/// hold one. InputError naming `option` unless the label is not empty and the
/// RMS a finite number >= 0.
record::Reference parse_reference(std::string_view spec, std::string_view option = "--reference");

}  // namespace poecal::pipeline
