// Published figures a calibration is compared with (calibrate --reference):
// another tool's verification position RMS on the same data.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace poecal {

struct Reference {
  std::string label;          // "FIGAROH joint offsets"
  double position_rms = 0;    // m
};

/// "LABEL=RMS_MM" -> {LABEL, RMS_MM / 1000}; the last '=' splits, so a label may
/// hold one. InputError naming `option` unless the label is not empty and the
/// RMS a finite number >= 0.
Reference parse_reference(std::string_view spec, std::string_view option = "--reference");

/// result.json's text with its "references" replaced by `references` (none:
/// removed), keys otherwise in their order. InputError if it is not JSON.
std::string with_references(std::string_view result_json, const std::vector<Reference>& references,
                            std::string_view source = "result.json");

}  // namespace poecal
