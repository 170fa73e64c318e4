// The drawing libraries, for `poecal --version`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace poecal::reports {

/// cairo and pango, the loaded libraries' versions: {"cairo", "1.16.0"}, ...
/// (poecal::DependencyVersions; the reports do not depend on core).
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace poecal::reports
