// The text forms of option values that hold more than one number or name: the
// noise of simulations ("gauss:SP,SR"), noise sigmas ("SP,SR"), a published
// figure ("LABEL=RMS_MM"), an image size ("1280x960"), a magnification
// ("auto" or a factor), a list of methods ("tim,mim,ml"), a vector ("X,Y,Z"),
// a payload ("MASS,X,Y,Z").
// Numbers are read as poecal/io/numbers.hpp reads them, the same under every
// locale; a bad value is an InputError naming the option.
#pragma once

#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/record/result_record.hpp"

#include <string_view>
#include <utility>
#include <vector>

namespace poecal::pipeline {

/// `none`, `uniform:A,B`, `gauss:SP,SR` or `smr:S` (NoiseModel); InputError
/// naming `option` (if not empty) on a bad spec.
NoiseModel parse_noise(std::string_view spec, std::string_view option = "--noise");

/// "LABEL=RMS_MM" -> {LABEL, RMS_MM / 1000}; the last '=' splits, so a label may
/// hold one. InputError naming `option` unless the label is not empty and the
/// RMS a finite number >= 0.
record::Reference parse_reference(std::string_view spec, std::string_view option = "--reference");

/// "SP,SR": position and orientation sigmas (m, rad), both positive and finite.
NoiseSigma parse_sigma(std::string_view text);

/// "X,Y,Z": three finite numbers (--gravity, m/s^2 in the base frame).
Vec3 parse_vector3(std::string_view text);

/// "MASS[,X,Y,Z]": kg >= 0, and the centre in the tool frame (m; default 0).
Payload parse_payload(std::string_view text);

/// "WxH" in pixels, both positive.
std::pair<int, int> parse_size(std::string_view text);

/// "auto" (0: the figure picks) or a positive factor.
double parse_magnify(std::string_view text);

/// "tim,mim,ml": each name known, in the order given; empty or "all": every
/// method (an empty list). UsageError naming --methods otherwise.
std::vector<Method> parse_method_list(std::string_view list);

/// "ml, mim, tim, ...": every method's name, for help texts and messages.
std::string method_names();

}  // namespace poecal::pipeline
