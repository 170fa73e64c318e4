// The offscreen renderer: an OSMesa OpenGL 3.3 core context (llvmpipe, no
// window system) with its shaders and loaded meshes, owned by one object.
#pragma once

#include "poecal/image/image.hpp"
#include "poecal/render/camera.hpp"
#include "poecal/render/render_error.hpp"
#include "poecal/render/scene.hpp"

#include <memory>
#include <string>

namespace poecal::render {

using image::Image;

enum class Background { white, transparent };

/// overlay: every robot in one view (see-through where opacity < 1, with
/// correct depth between robots); side_by_side: one panel per robot, all with
/// the same camera.
enum class Layout { overlay, side_by_side };

struct RenderOptions {
  int width = 1280, height = 960;
  View view = View::iso;
  Background background = Background::white;
  Layout layout = Layout::overlay;
  /// Frame rows drawn per pass, rounded up to whole 32-pixel tiles; 0: as
  /// many as make 1280 x 1024 pixels, but 256 in a renderer's first 8
  /// frames (first touching larger targets costs more than they save). Fewer rows, less memory (32 bytes a pixel), more
  /// passes; the image is the same but for a few edge pixels.
  int band_rows = 0;
};

/// Renders scenes. The GL context is made when first needed (a RenderError
/// when OSMesa cannot give an OpenGL 3.3 core profile); meshes are loaded
/// once per Renderer. Use it from one thread at a time.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The same scene and options give the same pixels. Meshes that are missing
  /// or unreadable are an InputError naming the file.
  Image render(const Scene& scene, const RenderOptions& options);

  /// render() of each scene, for scenes alike but for some layers (the error
  /// field's panels: one robot, the markers in other colours): a robot drawn
  /// alike in every scene, by one camera, is drawn once. Overlays without a
  /// floor share layers; other scenes are drawn one by one.
  std::vector<Image> render_each(const std::vector<Scene>& scenes, const RenderOptions& options);

  /// The camera render() frames an overlay of `scene` with (all of it, or
  /// the tool region in the tool view), to place points in its image (project_to_image()).
  Camera camera(const Scene& scene, const RenderOptions& options);

  /// Gets ready for `frames` frames of `options` showing the meshes of
  /// `scene`, so that the first of them costs what the others do: reads the
  /// mesh files and allocates the frames' images on another thread while it
  /// makes the context and draws `scene` once with a small box for each mesh,
  /// at the width of `options` and one band of its rows (compiling the
  /// shaders, allocating the targets), keeping nothing of that picture. Then
  /// leaves the context current on no thread: this is meant for a thread of
  /// its own while there is other work, and render() may follow on any thread.
  void prepare(const Scene& scene, const RenderOptions& options, int frames = 1);

  /// "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;

 private:
  struct Impl;
  Impl& impl() const;
  mutable std::unique_ptr<Impl> impl_;
};

}  // namespace poecal::render
