// A scene turned into what GL draws: per layer, meshes with their model
// matrices and colours; and the points the camera must show.
#pragma once

#include "floor.hpp"
#include "gpu_mesh.hpp"
#include "poecal/image/large_allocation.hpp"
#include "poecal/render/camera.hpp"
#include "poecal/render/scene.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace poecal::render {

/// Meshes loaded once per renderer, by resolved path.
class MeshCache {
 public:
  const GpuMesh& file(const std::string& path);
  /// Uploads a mesh read elsewhere, unless `path` is loaded already.
  void add(const std::string& path, const TriangleMesh& mesh);
  const GpuMesh& arrow();
  const GpuMesh& sphere();
  const GpuMesh& shaft();       // of an error arrow (primitives.hpp)
  const GpuMesh& cone();        // its head
  const GpuMesh& floor_quad();  // [-1, 1]^2 at z = 0, facing up
  /// A URDF primitive (box, cylinder, sphere), tessellated once per shape and size.
  const GpuMesh& primitive(VisualShape shape, const Vec3& size);

 private:
  std::map<std::string, std::unique_ptr<GpuMesh>> files_;
  std::unique_ptr<GpuMesh> arrow_, sphere_, floor_, shaft_, cone_;
  std::map<std::tuple<VisualShape, double, double, double>, std::unique_ptr<GpuMesh>> primitives_;
};

struct DrawItem {
  const GpuMesh* mesh = nullptr;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  Eigen::Vector4f tint{-1, -1, -1, -1};  // alpha < 0: the mesh's own colours
  float opacity = 1;
  bool true_color = false;  // Marker::true_color
  bool floor = false;       // the floor quad, drawn by the floor program
};

/// Every vertex of a scene, for the camera: frame-sized (large_allocation.hpp).
using Points = std::vector<Vec3, image::LargeAllocator<Vec3>>;

struct DrawList {
  std::vector<std::vector<DrawItem>> layers;   // one per robot, then one for triads and markers
  std::vector<std::optional<Rgb>> outlines;    // per robot layer: RobotInstance::outline
  Points points;                               // everything drawn
  Points tool_points;                          // the region of the tool close-up
  double triad_length = 0, marker_radius = 0;  // as drawn
  std::optional<FloorPlacement> floor;         // then layers[0] is the floor
};

DrawList build_draw_list(const Scene& scene, MeshCache& meshes);

/// The resolved paths of the mesh files the scene's robots show, each once
/// (primitives have none).
std::vector<std::string> mesh_files(const Scene& scene);

/// The scene with each mesh visual a small box at its place: the same layers,
/// floor, triads and markers, without reading a file (Renderer::prepare).
Scene with_boxes_for_meshes(Scene scene);

/// For each robot layer of lists[0], whether every list draws it alike,
/// seen by one camera (Renderer::render_each).
std::vector<bool> shared_robot_layers(const std::vector<DrawList>& lists, const std::vector<Camera>& cameras);

/// The framed camera with its far plane moved out to the floor's corners.
Camera reaching_the_floor(Camera c, const DrawList& list);

}  // namespace poecal::render
