// The versions of the libraries a poecal library was built with, for
// `poecal --version`: one header per library, each naming its own.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace poecal {

using DependencyVersions = std::vector<std::pair<std::string, std::string>>;  // {"Eigen", "3.4.0"}

/// Eigen and fmt, as compiled in.
DependencyVersions core_dependency_versions();

}  // namespace poecal
