// One frame, in bands of rows: each layer (a robot; the triads and markers)
// is drawn opaque into a band-sized multisampled colour + depth target,
// resolved and read back; then the band's layers are sorted per pixel by depth
// and blended front to back (composite.hpp). Robots are thus see-through
// against each other in the right depth order, yet never show their own
// hidden faces, and the result does not depend on the drawing order. Bands
// bound the targets' memory for large frames; past a renderer's first frames
// a 1280x960 frame is one band, since every band draws again the meshes that
// reach it.
#include "poecal/render/renderer.hpp"

#include "band_targets.hpp"
#include "composite.hpp"
#include "draw_list.hpp"
#include "floor_pass.hpp"
#include "gl_objects.hpp"
#include "osmesa_context.hpp"
#include "outline.hpp"
#include "poecal/core/error.hpp"
#include "screen_rectangle.hpp"
#include "shaders.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <future>
#include <utility>

namespace poecal::render {

namespace {

constexpr int kWantedSamples = 4;
/// Pixels of a band by default: a 1280x960 frame is one band (42 MB of
/// targets at 4 samples), each mesh drawn once; in 256-row bands a frame
/// took 15% longer. But llvmpipe's targets are first touched a 4 KiB page
/// fault at a time, 0.1 s for those 42 MB, more than the demo's five frames
/// gain: a renderer's first 8 frames (all the figures of calibrate and demo)
/// are drawn in 256-row bands.
constexpr int kBandPixels = 1280 * 1024;
constexpr int kFirstFrames = 8;
constexpr int kFirstFramesBandRows = 8 * TileMask::kTile;

/// Rows per band: whole tiles, so that a band's tiles are the frame's.
int band_rows(int wanted, int width, int frames_drawn) {
  if (wanted <= 0)
    wanted = frames_drawn < kFirstFrames ? kFirstFramesBandRows : std::max(1, kBandPixels / std::max(1, width));
  return (wanted + TileMask::kTile - 1) / TileMask::kTile * TileMask::kTile;
}

constexpr double kScissoredClearFraction = 0.25;

/// `count` pixels of `from` from pixel `from_first` on into `to` from `to_first`.
void copy_pixels(const LayerPixels& from, std::size_t from_first, LayerPixels& to, std::size_t to_first,
                 std::size_t count) {
  std::copy_n(from.rgba.data() + 4 * from_first, 4 * count, to.rgba.data() + 4 * to_first);
  std::copy_n(from.depth.data() + from_first, count, to.depth.data() + to_first);
}

}  // namespace

struct Renderer::Impl {
  OsMesaContext context;
  GlProgram mesh_program = make_mesh_program();
  FloorPass floor_pass;
  MeshCache meshes;
  Targets targets;
  std::vector<LayerPixels> layer_pixels;  // kept: their memory is reused
  FrameOutlines outlines;
  std::vector<Image> blank_images;  // allocated by prepare(), taken by frames of their size
  int samples = 1;
  int max_size = 0;
  int frames_drawn = 0;  // panels, which choose the bands (band_rows)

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

  /// A frame of the background, in one of the blank images when one has the size.
  Image background(int width, int height, Background background);
  /// `shared[l]`: layer l is the same in the frames of one render_each; the
  /// first of them keeps its pixels in `kept`, the others take them from there.
  Image render_panel(const DrawList& list, const Camera& camera, int width, int height, const RenderOptions& options,
                     const std::vector<bool>& shared = {}, bool keep = false);
  std::vector<LayerPixels> kept;  // of shared layers, whole frames
  /// The meshes of `items` whose rectangle reaches frame rows [y0, y1).
  void draw_layer(const std::vector<DrawItem>& items, const std::vector<Rect>& rectangles, int y0, int y1,
                  const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection);
  /// The floor's rows [y0, y1) of `rectangles` (its tiles') into layer_pixels[0].
  void draw_floor_band(const DrawList& list, const Eigen::Matrix4d& view_projection,
                       const std::vector<Rect>& rectangles, int y0, int y1, int width, int height);
  /// Each layer's tiles and rectangles; layer_pixels[0] is the floor's.
  void mark_layers(const DrawList& list, const Eigen::Matrix4d& view_projection, int width, int height,
                   std::vector<std::vector<Rect>>& rectangles, std::vector<std::vector<Rect>>& item_rectangles);
  void draw_layer_band(const std::vector<DrawItem>& items, const std::vector<Rect>& rectangles, int y0, int y1,
                       const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection, const Rect& r, int band_pixels);
};

void Renderer::Impl::draw_layer(const std::vector<DrawItem>& items, const std::vector<Rect>& rectangles, int y0, int y1,
                                const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection) {
  const GLuint program = mesh_program.get();
  glUseProgram(program);
  const Eigen::Matrix4f p = projection.cast<float>();
  glUniformMatrix4fv(mesh_program.uniform("projection"), 1, GL_FALSE, p.data());
  const GLint model_view_location = mesh_program.uniform("model_view");
  const GLint normal_location = mesh_program.uniform("normal_matrix");
  const GLint tint_location = mesh_program.uniform("tint");
  const GLint opacity_location = mesh_program.uniform("opacity");
  const GLint true_color_location = mesh_program.uniform("true_color");
  // Front to back, so that the depth test rejects hidden fragments before
  // they are shaded; the order does not change the image.
  std::vector<std::pair<double, const DrawItem*>> order;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Rect& r = rectangles[i];
    if (r.empty() || r.y1 <= y0 || r.y0 >= y1) continue;
    order.emplace_back(-(view * items[i].model * items[i].mesh->center).z(), &items[i]);
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [depth, entry] : order) {
    const DrawItem& item = *entry;
    if (item.floor) continue;  // drawn by draw_floor
    if (item.mesh->closed_outward) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    const Eigen::Matrix4d model_view = view * item.model;
    const Eigen::Matrix3f normal = model_view.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
    const Eigen::Matrix4f mv = model_view.cast<float>();
    glUniformMatrix4fv(model_view_location, 1, GL_FALSE, mv.data());
    glUniformMatrix3fv(normal_location, 1, GL_FALSE, normal.data());
    glUniform4fv(tint_location, 1, item.tint.data());
    glUniform1f(opacity_location, item.opacity);
    glUniform1i(true_color_location, item.true_color ? 1 : 0);
    item.mesh->draw();
  }
}

namespace {

/// The rectangles that fall in rows [y0, y1), moved down by y0.
std::vector<Rect> band_rectangles(const std::vector<Rect>& frame, int y0, int y1) {
  std::vector<Rect> band;
  for (const Rect& r : frame)
    if (r.y1 > y0 && r.y0 < y1) band.push_back({r.x0, std::max(r.y0, y0) - y0, r.x1, std::min(r.y1, y1) - y0});
  return band;
}

}  // namespace

// layer_pixels[0] is the floor's, behind every layer and first among them (a
// surface on the floor coincides with it and must win); list layer l is
// layer_pixels[l + 1].
void Renderer::Impl::mark_layers(const DrawList& list, const Eigen::Matrix4d& view_projection, int width, int height,
                                 std::vector<std::vector<Rect>>& rectangles,
                                 std::vector<std::vector<Rect>>& item_rectangles) {
  const std::size_t layers = list.layers.size();
  layer_pixels.resize(layers + 1);
  rectangles.resize(layers);
  item_rectangles.resize(layers);
  for (std::size_t l = 0; l < layers; ++l) {
    mark_tiles(list.layers[l], view_projection, width, height, layer_pixels[l + 1].tiles, item_rectangles[l]);
    rectangles[l] = layer_pixels[l + 1].tiles.rectangles();
  }
  TileMask& floor_tiles = layer_pixels[0].tiles;
  floor_tiles.reset(width, height);
  if (!list.floor) return;
  const DrawItem& floor = list.layers[0].front();
  mark_box_tiles(floor.mesh->lo, floor.mesh->hi, view_projection * floor.model, floor_tiles, width, height);
}

void Renderer::Impl::draw_floor_band(const DrawList& list, const Eigen::Matrix4d& view_projection,
                                     const std::vector<Rect>& rectangles, int y0, int y1, int width, int height) {
  LayerPixels& pixels = layer_pixels[0];
  pixels.row0 = y0;
  const std::vector<Rect> in_band = band_rectangles(rectangles, y0, y1);
  if (in_band.empty()) return;
  glViewport(0, -y0, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, targets.resolved_fbo.get());
  floor_pass.draw_band(list, view_projection, bounding(in_band));
  targets.read_into(pixels, in_band, width);
}

Image Renderer::Impl::render_panel(const DrawList& list, const Camera& camera, int width, int height,
                                   const RenderOptions& options, const std::vector<bool>& shared, bool keep) {
  const std::size_t layers = list.layers.size();
  if (layers > static_cast<std::size_t>(kMaxLayers))
    throw InputError(fmt::format("a render shows at most {} robots, not {}", kMaxLayers - 1, layers - 1));
  const int band = std::min(height, band_rows(options.band_rows, width, frames_drawn++));
  const Background background = options.background;
  targets.ensure(width, band, samples);
  const Eigen::Matrix4d view = view_matrix(camera);
  const Eigen::Matrix4d projection = projection_matrix(camera, static_cast<double>(width) / height);
  const DepthRange range{camera.near, camera.far};

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glCullFace(GL_BACK);
  glEnable(GL_MULTISAMPLE);
  std::vector<float> shadow;  // of the floor, which is drawn after the robots
  std::vector<std::vector<Rect>> rectangles, item_rectangles;
  mark_layers(list, projection * view, width, height, rectangles, item_rectangles);
  const std::vector<Rect> floor_rectangles = layer_pixels[0].tiles.rectangles();
  outlines.reset(list.outlines, width, height);
  Image image = this->background(width, height, background);
  for (int y0 = 0; y0 < height; y0 += band) {
    const int y1 = std::min(height, y0 + band);
    for (std::size_t l = 0; l < layers; ++l) {
      LayerPixels& pixels = layer_pixels[l + 1];
      pixels.row0 = y0;
      const std::vector<Rect> in_band = band_rectangles(rectangles[l], y0, y1);
      if (in_band.empty()) continue;
      const bool is_shared = l < shared.size() && shared[l];
      const std::size_t first = static_cast<std::size_t>(y0) * static_cast<std::size_t>(width);
      const std::size_t count = static_cast<std::size_t>(y1 - y0) * static_cast<std::size_t>(width);
      if (is_shared && !keep) {  // drawn by the first frame: its rows, as they were read back
        copy_pixels(kept[l], first, pixels, 0, count);
        continue;
      }
      glViewport(0, -y0, width, height);  // the band's target holds frame rows y0 .. y1
      draw_layer_band(list.layers[l], item_rectangles[l], y0, y1, view, projection, bounding(in_band), width * band);
      targets.draw_resolved(in_band);
      // while llvmpipe draws the first robot: GL queues the draws until a read
      if (list.floor && shadow.empty()) shadow = FloorPass::shadow_of(list);
      targets.read_into(pixels, in_band, width);
      if (is_shared) copy_pixels(pixels, 0, kept[l], first, count);
    }
    if (list.floor) {
      if (shadow.empty()) shadow = FloorPass::shadow_of(list);
      if (y0 == 0) floor_pass.upload_shadow(shadow);
      draw_floor_band(list, projection * view, floor_rectangles, y0, y1, width, height);
    }
    composite_rows_in_two(layer_pixels, y0, y1, range, background, image);
    outlines.record_rows(layer_pixels, y0, y1, range);
  }
  outlines.draw(layer_pixels, image);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw RenderError(fmt::format("OpenGL error 0x{:04x} while rendering a {}x{} frame", error, width, height));
  return image;
}

Image Renderer::Impl::background(int width, int height, Background background) {
  const auto fits = [&](const Image& i) { return i.width == width && i.height == height; };
  const auto blank = std::find_if(blank_images.begin(), blank_images.end(), fits);
  if (blank == blank_images.end()) return background_image(width, height, background);
  Image image = std::move(*blank);
  blank_images.erase(blank);
  fill_background(image, background);
  return image;
}

/// Clears the band's target (llvmpipe clears a whole target as a cheap tile
/// operation, but a scissored clear pixel by pixel: scissored only when the
/// rectangle is small) and draws the layer into `r`.
void Renderer::Impl::draw_layer_band(const std::vector<DrawItem>& items, const std::vector<Rect>& rectangles, int y0,
                                     int y1, const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                                     const Rect& r, int band_pixels) {
  const GLfloat clear_color[] = {0, 0, 0, 0};
  const GLfloat clear_depth = 1;
  glBindFramebuffer(GL_FRAMEBUFFER, targets.ms_fbo.get());
  glScissor(r.x0, r.y0, r.width(), r.height());
  if (static_cast<double>(r.width()) * r.height() < kScissoredClearFraction * band_pixels) glEnable(GL_SCISSOR_TEST);
  glClearBufferfv(GL_COLOR, 0, clear_color);
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);
  glEnable(GL_SCISSOR_TEST);
  draw_layer(items, rectangles, y0, y1, view, projection);
  glDisable(GL_SCISSOR_TEST);
}

Renderer::Renderer() = default;
Renderer::~Renderer() {
  if (!impl_ || !OsMesaContext::exiting()) return;
  // kept reachable, so that leak checkers see no leak
  static auto* const left_to_the_exit = new std::vector<std::unique_ptr<Impl>>;
  left_to_the_exit->push_back(std::move(impl_));
}

Renderer::Impl& Renderer::impl() const {
  if (!impl_) impl_ = std::make_unique<Impl>();
  return *impl_;
}

namespace {

/// What prepare() makes without GL.
struct Loaded {
  std::vector<std::pair<std::string, TriangleMesh>> meshes;
  std::vector<Image> images;
};

}  // namespace

void Renderer::prepare(const Scene& scene, const RenderOptions& options, int frames) {
  // Reading the meshes and the first touch of the frames' memory (a page
  // fault per 4 KiB on these machines) take 60 ms, making the context 100 ms:
  // they run beside it.
  std::future<Loaded> loaded = std::async(std::launch::async, [&scene, &options, frames] {
    Loaded l;
    for (std::string& path : mesh_files(scene)) {
      TriangleMesh mesh = load_mesh(path);
      l.meshes.emplace_back(std::move(path), std::move(mesh));
    }
    // a size render() will refuse gets no images (llvmpipe's limit is 16384)
    constexpr int kLargestSide = 16384;
    if (options.width >= 1 && options.height >= 1 && options.width <= kLargestSide && options.height <= kLargestSide)
      for (int i = 0; i < frames; ++i) l.images.emplace_back(options.width, options.height);
    return l;
  });
  Impl& impl = this->impl();  // the future's destructor waits if this throws
  // While the meshes load, the scene with a box for each mesh compiles the
  // same shaders (llvmpipe's code for them is most of a first frame) and
  // allocates the band's targets.
  RenderOptions band = options;
  band.height = std::min(options.height, band_rows(options.band_rows, options.width, impl.frames_drawn));
  render(with_boxes_for_meshes(scene), band);
  Loaded l = loaded.get();
  for (const auto& [path, mesh] : l.meshes) impl.meshes.add(path, mesh);
  impl.blank_images = std::move(l.images);
  OsMesaContext::release();
}

namespace {

/// The tool close-up shows no floor: it would fill the view.
const Scene& without_floor_in_tool_view(const Scene& scene, const RenderOptions& options, Scene& copy) {
  if (!scene.floor || options.view != View::tool) return scene;
  copy = scene;
  copy.floor = false;
  return copy;
}

/// The camera that frames what `all` draws (the tools alone in the tool
/// view), for an image of this aspect.
Camera framing(const DrawList& all, View view, double aspect) {
  const Points& framed = view == View::tool && !all.tool_points.empty() ? all.tool_points : all.points;
  return reaching_the_floor(frame_points(framed, view, aspect), all);
}

}  // namespace

std::string Renderer::description() const { return impl().context.description(); }

std::vector<Image> Renderer::render_each(const std::vector<Scene>& scenes, const RenderOptions& options) {
  std::vector<Image> images;
  const auto one_by_one = [&] {
    for (const Scene& s : scenes) images.push_back(render(s, options));
    return std::move(images);
  };
  if (scenes.size() < 2 || options.layout != Layout::overlay || options.view == View::tool) return one_by_one();
  Impl& impl = this->impl();
  impl.context.make_current();
  const int width = options.width, height = options.height;
  if (width < 1 || height < 1 || width > impl.max_size || height > impl.max_size) return one_by_one();  // its error
  std::vector<DrawList> lists;
  std::vector<Camera> cameras;
  for (const Scene& s : scenes) {
    if (s.floor) return one_by_one();  // the floor's shadow is of every robot
    lists.push_back(build_draw_list(s, impl.meshes));
    if (lists.back().points.empty()) return one_by_one();
    cameras.push_back(framing(lists.back(), options.view, static_cast<double>(width) / height));
  }
  const std::vector<bool> shared = shared_robot_layers(lists, cameras);
  const std::size_t robots = shared.size();
  if (std::none_of(shared.begin(), shared.end(), [](bool s) { return s; })) return one_by_one();
  impl.kept.resize(robots);
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (std::size_t l = 0; l < robots; ++l)
    if (shared[l]) {
      impl.kept[l].rgba.reserve(4 * pixels);
      impl.kept[l].depth.reserve(pixels);
    }
  for (std::size_t k = 0; k < lists.size(); ++k)
    images.push_back(impl.render_panel(lists[k], cameras[k], width, height, options, shared, k == 0));
  return images;
}

Camera Renderer::camera(const Scene& given, const RenderOptions& options) {
  Impl& impl = this->impl();
  impl.context.make_current();
  Scene copy;
  const Scene& scene = without_floor_in_tool_view(given, options, copy);
  return framing(build_draw_list(scene, impl.meshes), options.view,
                 static_cast<double>(options.width) / options.height);
}

Image Renderer::render(const Scene& given, const RenderOptions& options) {
  Scene copy;
  const Scene& scene = without_floor_in_tool_view(given, options, copy);
  Impl& impl = this->impl();
  impl.context.make_current();
  const int width = options.width, height = options.height;
  if (width < 1 || height < 1 || width > impl.max_size || height > impl.max_size)
    throw InputError(fmt::format("cannot render {}x{} pixels: each side must be from 1 to {}", width, height,
                                 impl.max_size));
  const DrawList all = build_draw_list(scene, impl.meshes);
  if (all.points.empty()) throw InputError("nothing to render: the scene has no meshes, triads or markers");

  if (options.layout == Layout::overlay || scene.robots.size() < 2)
    return impl.render_panel(all, framing(all, options.view, static_cast<double>(width) / height), width, height,
                             options);

  // Side by side: one opaque robot per panel, every panel with the same camera.
  const int panels = static_cast<int>(scene.robots.size());
  const int panel_width = width / panels;
  if (panel_width < 1) throw InputError(fmt::format("{} pixels are too narrow for {} panels", width, panels));
  const Camera camera = framing(all, options.view, static_cast<double>(panel_width) / height);
  Image image(width, height);
  for (int i = 0; i < panels; ++i) {
    Scene one;
    one.robots = {scene.robots[static_cast<std::size_t>(i)]};
    one.robots.front().opacity = 1;
    one.robots.front().outline.reset();  // alone in its panel, nothing covers it
    one.markers = scene.markers;
    one.floor = scene.floor;
    one.real_looks = scene.real_looks;
    // the sizes of triads and markers follow the whole scene, not one panel
    one.triad_length = all.triad_length;
    one.marker_radius = all.marker_radius;
    const DrawList list = build_draw_list(one, impl.meshes);
    const int x0 = i * panel_width;
    const int w = i + 1 == panels ? width - x0 : panel_width;
    const Image panel = impl.render_panel(list, camera, w, height, options);
    for (int y = 0; y < height; ++y)
      std::copy_n(panel.pixels.begin() + static_cast<std::ptrdiff_t>(y) * w, w,
                  image.pixels.begin() + static_cast<std::ptrdiff_t>(y) * width + x0);
  }
  return image;
}

}  // namespace poecal::render
