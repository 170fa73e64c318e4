// `poecal --version`: what was built, from which commit, with what.
#pragma once

#include <string>

namespace poecal::pipeline {

/// "poecal 0.1.0 (commit 1a2b3c4d5e6f)", then one line per library it uses
/// (Eigen, fmt, nlohmann_json, urdfdom, assimp, OSMesa's renderer, cairo,
/// pango) and the folder the built-in meshes are read from.
std::string version_text();

}  // namespace poecal::pipeline
