// The file readers' libraries, for `poecal --version`.
#pragma once

#include "poecal/core/dependency_versions.hpp"

namespace poecal {

/// urdfdom (as built against) and nlohmann_json.
DependencyVersions io_dependency_versions();

}  // namespace poecal
