#include "poecal/io/dependency_versions.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace poecal {

DependencyVersions io_dependency_versions() {
  return {{"urdfdom", POECAL_URDFDOM_VERSION},
          {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                        NLOHMANN_JSON_VERSION_PATCH)}};
}

}  // namespace poecal
