#include "osmesa_context.hpp"

#include "gl.hpp"
#include "poecal/render/renderer.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <atomic>
#include <cstdlib>

namespace poecal::render {

namespace {

std::atomic<bool> g_exiting{false};

/// libOSMesa, opened on first use and kept for the life of the process (GL
/// state lives in it), with the entry points poecal calls.
struct OsMesaLibrary {
  void* handle = nullptr;
  decltype(&::OSMesaCreateContextAttribs) create = nullptr;
  decltype(&::OSMesaDestroyContext) destroy = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;

  template <typename F>
  void resolve(F& f, const char* name) {
    f = reinterpret_cast<F>(dlsym(handle, name));
    if (!f) throw RenderError(fmt::format("libOSMesa has no {}", name));
  }

  OsMesaLibrary() {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((handle = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!handle)
      throw RenderError(fmt::format("cannot load libOSMesa ({}); renders need Debian's libosmesa6", dlerror()));
    // Exit handlers run last registered first: this one runs before the
    // destructors that opening libOSMesa registered.
    std::atexit([] { g_exiting = true; });
    resolve(create, "OSMesaCreateContextAttribs");
    resolve(destroy, "OSMesaDestroyContext");
    resolve(make_current, "OSMesaMakeCurrent");
    // libOSMesa exports every GL entry point itself.
    static void* gl_handle = handle;
    load_gl_functions([](const char* name) { return dlsym(gl_handle, name); });
  }
};

const OsMesaLibrary& osmesa() {
  static const OsMesaLibrary library;  // throws again on the next call if it failed
  return library;
}

constexpr int kBufferSize = 4;  // pixels of the unused default framebuffer

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}

}  // namespace

OsMesaContext::OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = osmesa().create(attributes, nullptr);
  if (!context_)
    throw RenderError("cannot create an offscreen OpenGL 3.3 core profile context with OSMesa (libOSMesa, Mesa's "
                      "llvmpipe); check that libosmesa6 is installed and GALLIUM_DRIVER, if set, names llvmpipe");
  make_current();
  description_ = fmt::format("{}, OpenGL {}", gl_string(GL_RENDERER), gl_string(GL_VERSION));
}

OsMesaContext::~OsMesaContext() {
  if (context_) osmesa().destroy(context_);
}

bool OsMesaContext::exiting() { return g_exiting; }

void OsMesaContext::release() { osmesa().make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

void OsMesaContext::make_current() {
  if (!osmesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
    throw RenderError("cannot make the OSMesa OpenGL context current");
}

}  // namespace poecal::render
