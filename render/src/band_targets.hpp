// The render targets of one band of a frame: multisampled colour + depth that
// every layer is drawn into, resolved (by a shader of our own, see
// shaders.hpp) into single-sampled storage that is read back.
#pragma once

#include "composite.hpp"
#include "gl_objects.hpp"
#include "poecal/render/render_error.hpp"
#include "shaders.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace poecal::render {

/// A multisampled colour + depth target of one band that every layer is drawn
/// into, and its resolved single-sample copy that is read back; kept, and
/// grown when a frame needs more.
struct Targets {
  int width = 0, height = 0, samples = 0;
  GlTexture ms_color, ms_depth;
  GlRenderbuffer color, depth;
  GlFramebuffer ms_fbo, resolved_fbo;
  GlProgram resolve = make_resolve_program();
  GlVertexArray no_attributes = GlVertexArray::make();  // the core profile draws with a vertex array bound

  /// Grows only: a smaller frame (the error field's panels after the
  /// overlays) draws into a corner of the larger target instead of making a
  /// new one, which llvmpipe would zero.
  void ensure(int w, int h, int s) {
    if (w <= width && h <= height && s == samples) return;
    w = std::max(w, width);
    h = std::max(h, height);
    width = w;
    height = h;
    samples = s;
    ms_color = make_samples(GL_RGBA8);
    ms_depth = make_samples(GL_DEPTH_COMPONENT32F);
    ms_fbo = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, ms_color.get(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, ms_depth.get(), 0);
    check_complete("multisampled");
    color = make_storage(GL_RGBA8);
    depth = make_storage(GL_DEPTH_COMPONENT32F);
    resolved_fbo = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
    check_complete("resolved");
    glUseProgram(resolve.get());
    glUniform1i(resolve.uniform("color_samples"), 0);
    glUniform1i(resolve.uniform("depth_samples"), 1);
    glUniform1i(resolve.uniform("samples"), samples);
  }

  /// Reads colour and depth of the single-sampled target back in `rectangles`
  /// (band rows), waiting for llvmpipe to draw them.
  void read_into(LayerPixels& layer, const std::vector<Rect>& rectangles, int frame_width) {
    const auto pixels = static_cast<std::size_t>(frame_width) * static_cast<std::size_t>(height);
    layer.rgba.reserve(4 * pixels);
    layer.depth.reserve(pixels);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, frame_width);
    for (const Rect& r : rectangles) {
      const std::size_t first = static_cast<std::size_t>(r.y0) * static_cast<std::size_t>(frame_width) +
                                static_cast<std::size_t>(r.x0);
      glReadPixels(r.x0, r.y0, r.width(), r.height(), GL_RGBA, GL_UNSIGNED_BYTE, layer.rgba.data() + 4 * first);
      glReadPixels(r.x0, r.y0, r.width(), r.height(), GL_DEPTH_COMPONENT, GL_FLOAT, layer.depth.data() + first);
    }
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }

  /// Resolves the multisampled target into the single-sampled one in
  /// `rectangles` (band rows): queued, like every draw, until a read.
  void draw_resolved(const std::vector<Rect>& rectangles) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo.get());
    glViewport(0, 0, width, height);
    glUseProgram(resolve.get());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms_color.get());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms_depth.get());
    glBindVertexArray(no_attributes.get());
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_ALWAYS);  // the depth test stays on: with it off, GL writes no depth
    glEnable(GL_SCISSOR_TEST);
    for (const Rect& r : rectangles) {
      glScissor(r.x0, r.y0, r.width(), r.height());
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_SCISSOR_TEST);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  }

 private:
  GlTexture make_samples(GLenum format) const {
    GlTexture t = GlTexture::make();
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.get());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, width, height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    return t;
  }

  GlRenderbuffer make_storage(GLenum format) const {
    GlRenderbuffer b = GlRenderbuffer::make();
    glBindRenderbuffer(GL_RENDERBUFFER, b.get());
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return b;
  }

  void check_complete(const char* what) const {
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("cannot make a {}x{} {} framebuffer", width, height, what));
  }
};

}  // namespace poecal::render
