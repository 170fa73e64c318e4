#include "poecal/render/dependency_versions.hpp"

#include "poecal/render/renderer.hpp"

#include <assimp/version.h>
#include <fmt/format.h>

#include <exception>

namespace poecal::render {

namespace {

std::string osmesa_renderer() {
  try {
    return Renderer().description();
  } catch (const std::exception& e) {
    return fmt::format("unavailable: {}", e.what());
  }
}

}  // namespace

DependencyVersions dependency_versions(bool with_gl) {
  DependencyVersions versions{
      {"assimp", fmt::format("{}.{}.{}", aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())}};
  if (with_gl) versions.emplace_back("OSMesa", osmesa_renderer());
  return versions;
}

}  // namespace poecal::render
