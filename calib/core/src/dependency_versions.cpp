#include "poecal/core/dependency_versions.hpp"

#include <Eigen/Core>
#include <fmt/format.h>

namespace poecal {

DependencyVersions core_dependency_versions() {
  return {{"Eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)}};
}

}  // namespace poecal
