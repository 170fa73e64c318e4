// Internal: result.json's "references" array, for result_json.cpp and reference.cpp.
#pragma once

#include "poecal/io/reference.hpp"

#include <nlohmann/json.hpp>

namespace poecal::detail {

/// [{"label", "position_rms_m"}, ...]
nlohmann::ordered_json references_json(const std::vector<Reference>& references);

}  // namespace poecal::detail
