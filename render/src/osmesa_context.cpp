#include "osmesa_context.hpp"

#include "gl.hpp"
#include "poecal/render/renderer.hpp"

#include <GL/osmesa.h>
#include <fmt/format.h>

namespace poecal::render {

namespace {

constexpr int kBufferSize = 4;  // pixels of the unused default framebuffer

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}

}  // namespace

OsMesaContext::OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_)
    throw RenderError(
        "cannot create an offscreen OpenGL 3.3 core profile context with OSMesa (libOSMesa, Mesa's "
        "llvmpipe); check that libosmesa6 is installed and GALLIUM_DRIVER, if set, names llvmpipe");
  make_current();
  description_ = fmt::format("{}, OpenGL {}", gl_string(GL_RENDERER), gl_string(GL_VERSION));
}

OsMesaContext::~OsMesaContext() {
  if (context_) OSMesaDestroyContext(context_);
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
    throw RenderError("cannot make the OSMesa OpenGL context current");
}

}  // namespace poecal::render
