#include "gl.hpp"

#include "poecal/render/renderer.hpp"

#include <fmt/format.h>

namespace poecal::render {

#define POECAL_GL_DEFINE(type, name) type name = nullptr;
POECAL_GL_FUNCTIONS(POECAL_GL_DEFINE)
#undef POECAL_GL_DEFINE

void load_gl_functions(GlProcLookup lookup) {
#define POECAL_GL_LOAD(type, name) \
  name = reinterpret_cast<type>(lookup(#name)); \
  if (!name) throw RenderError(fmt::format("OSMesa has no OpenGL entry point {}", #name));
  POECAL_GL_FUNCTIONS(POECAL_GL_LOAD)
#undef POECAL_GL_LOAD
}

}  // namespace poecal::render
