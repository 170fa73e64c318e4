// GL object names owned like memory: deleted when their owner goes.
#pragma once

#include "gl.hpp"

#include <utility>

namespace poecal::render {

// `Delete` points at the loaded entry point (gl.hpp), which is set only at run time.
template <void (**Delete)(GLsizei, const GLuint*)>
class GlName {
 public:
  GlName() = default;
  explicit GlName(GLuint id) : id_(id) {}
  ~GlName() { reset(); }
  GlName(GlName&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlName& operator=(GlName&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GLuint get() const { return id_; }
  void reset() {
    if (id_) (*Delete)(1, &id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

using GlBuffer = GlName<&glDeleteBuffers>;
using GlVertexArray = GlName<&glDeleteVertexArrays>;
using GlTexture = GlName<&glDeleteTextures>;
using GlFramebuffer = GlName<&glDeleteFramebuffers>;
using GlRenderbuffer = GlName<&glDeleteRenderbuffers>;

inline GlBuffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return GlBuffer(id);
}
inline GlVertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return GlVertexArray(id);
}
inline GlTexture make_texture() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return GlTexture(id);
}
inline GlFramebuffer make_framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return GlFramebuffer(id);
}
inline GlRenderbuffer make_renderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return GlRenderbuffer(id);
}

class GlProgram {
 public:
  GlProgram() = default;
  explicit GlProgram(GLuint id) : id_(id) {}
  ~GlProgram() {
    if (id_) glDeleteProgram(id_);
  }
  GlProgram(GlProgram&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlProgram& operator=(GlProgram&& o) noexcept {
    if (this != &o) {
      if (id_) glDeleteProgram(id_);
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GLuint get() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace poecal::render
