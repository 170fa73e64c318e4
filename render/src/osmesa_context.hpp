// The OSMesa context: created, made current and destroyed by one object.
#pragma once

#include <string>
#include <vector>

struct osmesa_context;  // OSMesa's own handle type, kept out of the headers

namespace poecal::render {

class OsMesaContext {
 public:
  /// An OpenGL 3.3 (or newer) core profile context; a RenderError when OSMesa
  /// cannot make one.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current();
  /// No context is current on the calling thread afterwards.
  static void release();
  /// The process is exiting and libOSMesa's own static objects (libLLVM's)
  /// may be gone: a context still alive now (in a static object made before
  /// libOSMesa was opened) must be left to the exit, not destroyed.
  static bool exiting();
  std::string description() const { return description_; }

 private:
  osmesa_context* context_ = nullptr;
  // Rendering goes to framebuffer objects; OSMesa only needs some buffer to
  // make the context current.
  std::vector<unsigned char> buffer_;
  std::string description_;
};

}  // namespace poecal::render
