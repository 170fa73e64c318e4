// One frame: each layer (a robot; the triads and markers) is drawn opaque
// into its own multisampled colour + depth layer and resolved; then one
// full-screen pass sorts the layers per pixel by depth and blends them front
// to back. Robots are thus see-through against each other in the right depth
// order, yet never show their own hidden faces, and the result does not
// depend on the drawing order.
#include "poecal/render/renderer.hpp"

#include "draw_list.hpp"
#include "gl_objects.hpp"
#include "osmesa_context.hpp"
#include "poecal/calib/error.hpp"
#include "shaders.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

namespace poecal::render {

namespace {

constexpr int kWantedSamples = 4;

Eigen::Matrix4d look_at(const Camera& c) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 r = f.cross(c.up).normalized();
  const Vec3 u = r.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4d perspective(const Camera& c, double aspect) {
  const double f = 1 / std::tan(0.5 * c.fov_y);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (c.far + c.near) / (c.near - c.far);
  m(2, 3) = 2 * c.far * c.near / (c.near - c.far);
  m(3, 2) = -1;
  return m;
}

GlTexture make_layer_array(GLenum format, int w, int h, int n) {
  GlTexture t = make_texture();
  glBindTexture(GL_TEXTURE_2D_ARRAY, t.get());
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, static_cast<GLint>(format), w, h, n, 0,
               format == GL_RGBA8 ? GL_RGBA : GL_DEPTH_COMPONENT, format == GL_RGBA8 ? GL_UNSIGNED_BYTE : GL_FLOAT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

/// A pixel rectangle [x0, x1) x [y0, y1), y up as in GL.
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// The pixels a layer can touch: its meshes' bounding boxes projected, one
/// pixel wider for the edge samples; the whole frame when a box reaches
/// behind the camera (close-ups). Clearing, drawing, resolving and
/// compositing only these pixels is most of a frame's time saved.
Rect layer_rect(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view_projection, int width, int height) {
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  for (const DrawItem& item : items) {
    const Eigen::Matrix4d m = view_projection * item.model;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector4d corner((c & 1 ? item.mesh->hi : item.mesh->lo).x(), (c & 2 ? item.mesh->hi : item.mesh->lo).y(),
                                   (c & 4 ? item.mesh->hi : item.mesh->lo).z(), 1.0);
      const Eigen::Vector4d clip = m * corner;
      if (clip.w() <= 1e-9) return {0, 0, width, height};
      const double x = (clip.x() / clip.w() + 1) * 0.5 * width, y = (clip.y() / clip.w() + 1) * 0.5 * height;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  Rect r{static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1, static_cast<int>(std::ceil(x1)) + 1,
         static_cast<int>(std::ceil(y1)) + 1};
  r.x0 = std::clamp(r.x0, 0, width);
  r.x1 = std::clamp(r.x1, 0, width);
  r.y0 = std::clamp(r.y0, 0, height);
  r.y1 = std::clamp(r.y1, 0, height);
  return r;
}

/// One multisampled colour + depth target that every layer is drawn into,
/// the resolved layers, and the output; kept while the size stays.
struct Targets {
  int width = 0, height = 0, layers = 0, samples = 0;
  GlRenderbuffer ms_color, ms_depth;
  GlTexture color, depth;  // resolved layers: 2D arrays
  GlFramebuffer ms_fbo, layer_fbo, output_fbo;
  GlRenderbuffer output;

  void ensure(int w, int h, int n, int s) {
    if (w == width && h == height && n <= layers && s == samples) return;
    width = w;
    height = h;
    layers = n;
    samples = s;
    ms_color = make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, ms_color.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    ms_depth = make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, ms_depth.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT32F, w, h);
    ms_fbo = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth.get());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("cannot make a {}x{} multisampled framebuffer", w, h));
    color = make_layer_array(GL_RGBA8, w, h, n);
    depth = make_layer_array(GL_DEPTH_COMPONENT32F, w, h, n);
    layer_fbo = make_framebuffer();
    output = make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, output.get());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    output_fbo = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, output_fbo.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, output.get());
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("cannot make a {}x{} output framebuffer", w, h));
  }

  /// Averages the samples of colour (premultiplied, so edges keep their
  /// coverage) and keeps one sample of depth, which only orders the layers.
  void resolve_into_layer(int l, const Rect& r) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, layer_fbo.get());
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, color.get(), 0, l);
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depth.get(), 0, l);
    if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("cannot make a {}x{} layer framebuffer", width, height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo.get());
    glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                      GL_NEAREST);
  }
};

}  // namespace

struct Renderer::Impl {
  OsMesaContext context;
  GlProgram mesh_program = make_mesh_program();
  std::map<int, GlProgram> composite_programs;  // by layer count
  GlVertexArray empty_vao = make_vertex_array();
  MeshCache meshes;
  Targets targets;
  int samples = 1;
  int max_size = 0;

  // GL names are per context: the members' deletions must reach this one,
  // not whichever context another Renderer made current last.
  ~Impl() {
    try {
      context.make_current();
    } catch (const RenderError&) {
    }
  }

  Impl() {
    GLint color_samples = 1, depth_samples = 1, size = 0;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color_samples);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth_samples);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    samples = std::max(1, std::min({kWantedSamples, color_samples, depth_samples}));
    max_size = size;
  }

  Image render_panel(const DrawList& list, const Camera& camera, int width, int height, Background background);
  void draw_layer(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection);
};

void Renderer::Impl::draw_layer(const std::vector<DrawItem>& items, const Eigen::Matrix4d& view,
                                const Eigen::Matrix4d& projection) {
  const GLuint program = mesh_program.get();
  glUseProgram(program);
  const Eigen::Matrix4f p = projection.cast<float>();
  glUniformMatrix4fv(mesh_program.uniform("projection"), 1, GL_FALSE, p.data());
  const GLint model_view_location = mesh_program.uniform("model_view");
  const GLint normal_location = mesh_program.uniform("normal_matrix");
  const GLint tint_location = mesh_program.uniform("tint");
  const GLint opacity_location = mesh_program.uniform("opacity");
  // Front to back, so that the depth test rejects hidden fragments before
  // they are shaded; the order does not change the image.
  std::vector<std::pair<double, const DrawItem*>> order;
  for (const DrawItem& item : items) order.emplace_back(-(view * item.model * item.mesh->center).z(), &item);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [depth, entry] : order) {
    const DrawItem& item = *entry;
    if (item.mesh->closed_outward) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    const Eigen::Matrix4d model_view = view * item.model;
    const Eigen::Matrix3f normal = model_view.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
    const Eigen::Matrix4f mv = model_view.cast<float>();
    glUniformMatrix4fv(model_view_location, 1, GL_FALSE, mv.data());
    glUniformMatrix3fv(normal_location, 1, GL_FALSE, normal.data());
    glUniform4fv(tint_location, 1, item.tint.data());
    glUniform1f(opacity_location, item.opacity);
    item.mesh->draw();
  }
}

Image Renderer::Impl::render_panel(const DrawList& list, const Camera& camera, int width, int height,
                                   Background background) {
  const int layers = std::max<int>(1, static_cast<int>(list.layers.size()));
  if (layers > kMaxLayers)
    throw InputError(fmt::format("a render shows at most {} robots, not {}", kMaxLayers - 1, layers - 1));
  targets.ensure(width, height, layers, samples);
  const Eigen::Matrix4d view = look_at(camera);
  const Eigen::Matrix4d projection = perspective(camera, static_cast<double>(width) / height);

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glCullFace(GL_BACK);
  glEnable(GL_MULTISAMPLE);
  const GLfloat clear_color[] = {0, 0, 0, 0};
  const GLfloat clear_depth = 1;
  std::vector<Rect> rects;
  Rect all{width, height, 0, 0};
  glEnable(GL_SCISSOR_TEST);
  for (int l = 0; l < layers; ++l) {
    const bool drawn = static_cast<std::size_t>(l) < list.layers.size();
    const Rect r = drawn ? layer_rect(list.layers[static_cast<std::size_t>(l)], projection * view, width, height) : Rect{};
    rects.push_back(r);
    if (r.empty()) continue;
    all = {std::min(all.x0, r.x0), std::min(all.y0, r.y0), std::max(all.x1, r.x1), std::max(all.y1, r.y1)};
    glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.ms_fbo.get());
    glClearBufferfv(GL_COLOR, 0, clear_color);
    glClearBufferfv(GL_DEPTH, 0, &clear_depth);
    draw_layer(list.layers[static_cast<std::size_t>(l)], view, projection);
    targets.resolve_into_layer(l, r);
  }

  glBindFramebuffer(GL_FRAMEBUFFER, targets.output_fbo.get());
  glDisable(GL_SCISSOR_TEST);
  const float white = background == Background::white ? 1.0f : 0.0f;
  const GLfloat clear_background[] = {white, white, white, white};
  glClearBufferfv(GL_COLOR, 0, clear_background);
  glEnable(GL_SCISSOR_TEST);
  glScissor(all.x0, all.y0, std::max(0, all.x1 - all.x0), std::max(0, all.y1 - all.y0));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  auto& program = composite_programs[layers];
  if (!program.get()) program = make_composite_program(layers);
  glUseProgram(program.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, targets.color.get());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, targets.depth.get());
  glUniform1i(program.uniform("colors"), 0);
  glUniform1i(program.uniform("depths"), 1);
  glUniform4f(program.uniform("background"), white, white, white, white);
  for (int l = 0; l < layers; ++l) {
    const Rect& r = rects[static_cast<std::size_t>(l)];
    glUniform4i(program.uniform(fmt::format("rect{}", l).c_str()), r.x0, r.y0, r.x1, r.y1);
  }
  glBindVertexArray(empty_vao.get());
  if (!all.empty()) glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);

  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw RenderError(fmt::format("OpenGL error 0x{:04x} while rendering a {}x{} frame", error, width, height));
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = rgba.data() + static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) * 4;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = row + static_cast<std::size_t>(x) * 4;
      image.at(x, y) = (std::uint32_t{p[3]} << 24) | (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    }
  }
  return image;
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

std::string Renderer::description() const { return impl_->context.description(); }

Image Renderer::render(const Scene& scene, const RenderOptions& options) {
  impl_->context.make_current();
  const int width = options.width, height = options.height;
  if (width < 1 || height < 1 || width > impl_->max_size || height > impl_->max_size)
    throw InputError(fmt::format("cannot render {}x{} pixels: each side must be from 1 to {}", width, height,
                                 impl_->max_size));
  const DrawList all = build_draw_list(scene, impl_->meshes);
  if (all.points.empty()) throw InputError("nothing to render: the scene has no meshes, triads or markers");
  const std::vector<Vec3>& framed =
      options.view == View::tool && !all.tool_points.empty() ? all.tool_points : all.points;

  if (options.layout == Layout::overlay || scene.robots.size() < 2) {
    const Camera camera = frame_points(framed, options.view, static_cast<double>(width) / height);
    return impl_->render_panel(all, camera, width, height, options.background);
  }

  // Side by side: one opaque robot per panel, every panel with the same camera.
  const int panels = static_cast<int>(scene.robots.size());
  const int panel_width = width / panels;
  if (panel_width < 1) throw InputError(fmt::format("{} pixels are too narrow for {} panels", width, panels));
  const Camera camera = frame_points(framed, options.view, static_cast<double>(panel_width) / height);
  Image image(width, height);
  for (int i = 0; i < panels; ++i) {
    Scene one;
    one.robots = {scene.robots[static_cast<std::size_t>(i)]};
    one.robots.front().opacity = 1;
    one.markers = scene.markers;
    // the sizes of triads and markers follow the whole scene, not one panel
    one.triad_length = all.triad_length;
    one.marker_radius = all.marker_radius;
    const DrawList list = build_draw_list(one, impl_->meshes);
    const int x0 = i * panel_width;
    const int w = i + 1 == panels ? width - x0 : panel_width;
    const Image panel = impl_->render_panel(list, camera, w, height, options.background);
    for (int y = 0; y < height; ++y)
      std::copy_n(panel.pixels.begin() + static_cast<std::ptrdiff_t>(y) * w, w,
                  image.pixels.begin() + static_cast<std::ptrdiff_t>(y) * width + x0);
  }
  return image;
}

}  // namespace poecal::render
