// GL object names owned like memory: deleted when their owner goes.
#pragma once

#include "gl.hpp"

#include <utility>

namespace poecal::render {

// `Generate` and `Delete` point at the loaded entry points (gl.hpp), which are
// set only at run time.
template <void (**Generate)(GLsizei, GLuint*), void (**Delete)(GLsizei, const GLuint*)>
class GlName {
 public:
  /// A new name from the GL.
  static GlName make() {
    GLuint id = 0;
    (*Generate)(1, &id);
    return GlName(id);
  }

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

using GlBuffer = GlName<&glGenBuffers, &glDeleteBuffers>;
using GlVertexArray = GlName<&glGenVertexArrays, &glDeleteVertexArrays>;
using GlTexture = GlName<&glGenTextures, &glDeleteTextures>;
using GlFramebuffer = GlName<&glGenFramebuffers, &glDeleteFramebuffers>;
using GlRenderbuffer = GlName<&glGenRenderbuffers, &glDeleteRenderbuffers>;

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
