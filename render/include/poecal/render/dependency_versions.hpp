// The renderer's libraries, for `poecal --version`.
#pragma once

#include "poecal/core/dependency_versions.hpp"

namespace poecal::render {

/// assimp (the loaded library's) and, when `with_gl`, the OpenGL renderer
/// OSMesa gives, which costs making a context (about 0.1 s): "llvmpipe (LLVM
/// 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6", or why there is none.
DependencyVersions dependency_versions(bool with_gl);

}  // namespace poecal::render
