#include "draw_list.hpp"

#include "poecal/core/error.hpp"
#include "poecal/image/colormap.hpp"
#include "poecal/render/assets.hpp"
#include "primitives.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

namespace poecal::render {

namespace {

constexpr double kTriadFraction = 0.10;  // of the robots' bounding-box diagonal
constexpr double kMarkerFraction = 0.012;
// A cube marker's half-edge over the radius: a sphere and a cube at one point
// (a pose in both sets) both show, the sphere through the faces, the cube's
// corners through the sphere.
constexpr double kCubeHalfEdge = 0.75;
constexpr double kTriadOriginRadius = 0.07;  // of the triad length
constexpr double kToolRegion = 1.25;         // tool close-up: this many triad lengths around each tool
// Error arrows, over the marker radius: a thin shaft that hides little of
// the markers' colours, a head large enough to read the direction.
constexpr double kArrowShaftRadius = 0.15, kArrowHeadRadius = 0.42, kArrowHeadLength = 1.3;
constexpr Rgb kArrowColor{image::kErrorArrowGrey, image::kErrorArrowGrey, image::kErrorArrowGrey};
const Eigen::Vector4f kDefaultMeshColor(0.70f, 0.70f, 0.70f, 1.0f);
const Eigen::Vector4f kPedestalColor(0.58f, 0.59f, 0.61f, 1.0f);
constexpr double kPedestalGap = 0.02;    // of the scene's diagonal: lower than this, the base stands on the floor
constexpr double kPedestalRadius = 0.4;  // of the base's narrower side
constexpr double kBarePedestal = 0.03;   // of the diagonal: the radius under a base with no visuals

Eigen::Vector4f rgba(const Rgb& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1.0f};
}

Eigen::Matrix4d scaled(const SE3& pose, const Vec3& scale) {
  Eigen::Matrix4d m = pose.matrix();
  m.topLeftCorner<3, 3>() *= scale.asDiagonal();
  return m;
}

void add_points(Points& points, const GpuMesh& mesh, const Eigen::Matrix4d& model) {
  for (const Eigen::Vector3f& p : mesh.positions)
    points.push_back(model.topLeftCorner<3, 3>() * p.cast<double>() + model.topRightCorner<3, 1>());
}

/// Rotations taking the arrow's +z onto x, y and z.
const std::array<Mat3, 3>& axis_rotations() {
  static const std::array<Mat3, 3> r{Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix(),
                                     Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix(), Mat3::Identity()};
  return r;
}

void add_triad(DrawList& list, MeshCache& meshes, const SE3& pose, double length, const Eigen::Vector4f& origin_color) {
  static const std::array<Rgb, 3> colors{kAxisXColor, kAxisYColor, kAxisZColor};
  auto& layer = list.layers.back();
  for (int a = 0; a < 3; ++a) {
    const Eigen::Matrix4d model =
        scaled(pose * SE3{axis_rotations()[static_cast<std::size_t>(a)], Vec3::Zero()}, Vec3::Constant(length));
    layer.push_back({&meshes.arrow(), model, rgba(colors[static_cast<std::size_t>(a)]), 1.0f});
    add_points(list.points, meshes.arrow(), model);
  }
  layer.push_back({&meshes.sphere(), scaled(pose, Vec3::Constant(kTriadOriginRadius * length)), origin_color, 1.0f});
  for (int a = 0; a < 3; ++a)
    for (const double s : {-kToolRegion, kToolRegion}) list.tool_points.push_back(pose.p + s * length * Vec3::Unit(a));
}

const GpuMesh& marker_mesh(MeshCache& meshes, MarkerShape shape) {
  return shape == MarkerShape::cube ? meshes.primitive(VisualShape::box, Vec3::Constant(2 * kCubeHalfEdge))
                                    : meshes.sphere();
}

/// A marker's error arrow, sized by the marker radius so that arrows of any
/// length look alike. It starts on the marker's surface (the cube's inscribed
/// sphere), so what shows of it is the magnified error, whole.
void add_error_arrow(DrawList& list, MeshCache& meshes, const Marker& m, double radius) {
  const double length = m.arrow->norm();
  if (length <= 0) return;
  const Vec3 d = *m.arrow / length;
  const Vec3 start = arrow_tip(m, radius) - *m.arrow;
  // any rotation taking +z onto d
  const Mat3 r = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d).toRotationMatrix();
  const double head = std::min(kArrowHeadLength * radius, length);  // shorter: the head alone, shortened
  const double head_radius = kArrowHeadRadius / kArrowHeadLength * head;
  auto& layer = list.layers.back();
  const Eigen::Vector4f color = rgba(kArrowColor);
  if (length > head) {
    const double shaft = kArrowShaftRadius * radius;
    layer.push_back({&meshes.shaft(), scaled(SE3{r, start}, Vec3(shaft, shaft, length - head)), color, 1.0f,
                     m.true_color});
  }
  layer.push_back({&meshes.cone(), scaled(SE3{r, start + (length - head) * d}, Vec3(head_radius, head_radius, head)),
                   color, 1.0f, m.true_color});
  list.points.push_back(start + *m.arrow);
}

double diagonal(const Points& points) {
  if (points.empty()) return 1;
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return std::max((hi - lo).norm(), 1e-3);
}

}  // namespace

Vec3 arrow_tip(const Marker& m, double radius) {
  if (!m.arrow || m.arrow->norm() <= 0) return m.position;
  const double surface = (m.shape == MarkerShape::cube ? kCubeHalfEdge : 1.0) * radius;
  return m.position + surface * m.arrow->normalized() + *m.arrow;
}

const GpuMesh& MeshCache::file(const std::string& path) {
  auto& slot = files_[path];
  if (!slot) slot = std::make_unique<GpuMesh>(load_mesh(path));
  return *slot;
}

void MeshCache::add(const std::string& path, const TriangleMesh& mesh) {
  auto& slot = files_[path];
  if (!slot) slot = std::make_unique<GpuMesh>(mesh);
}

namespace {

const GpuMesh& made_once(std::unique_ptr<GpuMesh>& slot, TriangleMesh (*make)()) {
  if (!slot) slot = std::make_unique<GpuMesh>(make());
  return *slot;
}

}  // namespace

const GpuMesh& MeshCache::arrow() { return made_once(arrow_, arrow_mesh); }
const GpuMesh& MeshCache::sphere() { return made_once(sphere_, sphere_mesh); }
const GpuMesh& MeshCache::shaft() { return made_once(shaft_, shaft_mesh); }
const GpuMesh& MeshCache::cone() { return made_once(cone_, cone_mesh); }

const GpuMesh& MeshCache::floor_quad() {
  if (floor_) return *floor_;
  TriangleMesh quad;
  quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.normals.assign(4, Eigen::Vector3f::UnitZ());
  quad.colors.assign(4, Eigen::Vector4f::Ones());
  quad.indices = {0, 1, 2, 0, 2, 3};
  floor_ = std::make_unique<GpuMesh>(quad);
  return *floor_;
}

const GpuMesh& MeshCache::primitive(VisualShape shape, const Vec3& size) {
  auto& slot = primitives_[{shape, size.x(), size.y(), size.z()}];
  if (slot) return *slot;
  const Eigen::Vector3f s = size.cast<float>();
  switch (shape) {
    case VisualShape::box: slot = std::make_unique<GpuMesh>(box_mesh(s)); break;
    case VisualShape::cylinder: slot = std::make_unique<GpuMesh>(cylinder_mesh(s.x(), s.y())); break;
    case VisualShape::sphere: slot = std::make_unique<GpuMesh>(sphere_mesh(s.x())); break;
    case VisualShape::mesh: throw std::logic_error("MeshCache::primitive: a mesh file is no primitive");
  }
  return *slot;
}

std::vector<std::string> mesh_files(const Scene& scene) {
  std::vector<std::string> files;
  for (const RobotInstance& robot : scene.robots)
    for (const LinkVisual& v : robot.visuals) {
      if (v.shape != VisualShape::mesh) continue;
      std::string path = resolve_asset_path(scene.real_looks ? real_look(v.mesh) : v.mesh).string();
      if (std::find(files.begin(), files.end(), path) == files.end()) files.push_back(std::move(path));
    }
  return files;
}

namespace {

/// The box of the first robot's base (link 0) as drawn, or its origin.
std::pair<Vec3, Vec3> base_box(const Scene& scene, const std::vector<DrawItem>& layer) {
  const RobotInstance& robot = scene.robots.front();
  Vec3 lo = robot.links.front().p, hi = lo;
  bool first = true;
  for (std::size_t i = 0; i < robot.visuals.size(); ++i) {
    if (robot.visuals[i].link != 0) continue;
    const Eigen::Matrix4d& model = layer[i].model;
    for (const Eigen::Vector3f& v : layer[i].mesh->positions) {
      const Vec3 p = model.topLeftCorner<3, 3>() * v.cast<double>() + model.topRightCorner<3, 1>();
      lo = first ? p : lo.cwiseMin(p);
      hi = first ? p : hi.cwiseMax(p);
      first = false;
    }
  }
  return {lo, hi};
}

/// A robot posed below its base stands on a pedestal down to the floor, as a
/// real one would; without it the base floats above the floor.
void add_pedestal(DrawList& list, const Scene& scene, MeshCache& meshes, const FloorPlacement& floor) {
  if (scene.robots.front().links.empty()) return;  // the caller has robots, so layers
  const double size = diagonal(list.points);
  const auto [lo, hi] = base_box(scene, list.layers.front());
  const double height = lo.z() - floor.center.z();
  if (height < kPedestalGap * size) return;
  const double radius = hi == lo ? kBarePedestal * size : kPedestalRadius * std::min(hi.x() - lo.x(), hi.y() - lo.y());
  if (radius <= 0) return;
  const Vec3 centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), floor.center.z() + 0.5 * height);
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model.topRightCorner<3, 1>() = centre;
  const GpuMesh& mesh = meshes.primitive(VisualShape::cylinder, Vec3(radius, height, 0));
  list.layers.front().push_back({&mesh, model, kPedestalColor, 1.0f});  // solid under a see-through robot
  add_points(list.points, mesh, model);
}

}  // namespace

DrawList build_draw_list(const Scene& scene, MeshCache& meshes) {
  DrawList list;
  for (const RobotInstance& robot : scene.robots) {
    auto& layer = list.layers.emplace_back();
    list.outlines.push_back(robot.outline);
    const int last_link = static_cast<int>(robot.links.size()) - 1;
    for (const LinkVisual& v : robot.visuals) {
      if (v.link < 0 || v.link > last_link)
        throw InputError(fmt::format("robot '{}': a visual of link {} (expected 0 to {})", robot.name, v.link,
                                     last_link));
      const bool file = v.shape == VisualShape::mesh;
      const GpuMesh& mesh =
          file ? meshes.file(resolve_asset_path(scene.real_looks ? real_look(v.mesh) : v.mesh).string())
               : meshes.primitive(v.shape, v.size);
      const SE3 pose = robot.links[static_cast<std::size_t>(v.link)] * v.origin;
      DrawItem item{&mesh, file ? scaled(pose, v.scale) : pose.matrix(), kDefaultMeshColor,
                    static_cast<float>(robot.opacity)};
      if (robot.color) item.tint = rgba(*robot.color);
      else if (v.color) item.tint = v.color->cast<float>();
      else if (mesh.has_colors) item.tint = Eigen::Vector4f::Constant(-1);
      layer.push_back(item);
      add_points(list.points, mesh, item.model);
    }
  }
  if (scene.floor && !list.points.empty()) {
    // below the robots alone: markers (measured points) may hang lower
    const FloorPlacement f = place_floor(list.points);
    add_pedestal(list, scene, meshes, f);
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    model.topLeftCorner<3, 3>() = Vec3(f.half_size, f.half_size, 1).asDiagonal();
    model.topRightCorner<3, 1>() = f.center;
    DrawItem item{&meshes.floor_quad(), model, Eigen::Vector4f::Ones(), 1.0f};
    item.floor = true;
    list.layers.insert(list.layers.begin(), {item});
    list.outlines.insert(list.outlines.begin(), std::nullopt);
    list.floor = f;
  }
  const double size = diagonal(list.points);
  const double triad = scene.triad_length > 0 ? scene.triad_length : kTriadFraction * size;
  const double marker = scene.marker_radius > 0 ? scene.marker_radius : kMarkerFraction * size;
  list.triad_length = triad;
  list.marker_radius = marker;
  list.layers.emplace_back();
  for (const RobotInstance& robot : scene.robots)
    if (robot.tool) add_triad(list, meshes, *robot.tool, triad, robot.color ? rgba(*robot.color) : kDefaultMeshColor);
  for (const Marker& m : scene.markers) {
    const Eigen::Matrix4d model = scaled(SE3{Mat3::Identity(), m.position}, Vec3::Constant(marker));
    const GpuMesh& mesh = marker_mesh(meshes, m.shape);
    list.layers.back().push_back({&mesh, model, rgba(m.color), 1.0f, m.true_color});
    add_points(list.points, mesh, model);
    if (m.arrow) add_error_arrow(list, meshes, m, marker);
    if (m.orientation) add_triad(list, meshes, SE3{*m.orientation, m.position}, 0.8 * triad, rgba(m.color));
    for (int a = 0; a < 3; ++a)
      for (const double s : {-kToolRegion, kToolRegion})
        list.tool_points.push_back(m.position + s * triad * Vec3::Unit(a));
  }
  if (list.layers.back().empty()) list.layers.pop_back();
  list.points.insert(list.points.end(), scene.framed_points.begin(), scene.framed_points.end());
  return list;
}

Scene with_boxes_for_meshes(Scene scene) {
  constexpr double kBoxEdge = 0.05;  // metres
  for (RobotInstance& robot : scene.robots)
    for (LinkVisual& v : robot.visuals)
      if (v.shape == VisualShape::mesh)
        v = primitive_visual(v.link, VisualShape::box, Vec3::Constant(kBoxEdge), v.origin);
  return scene;
}

namespace {

bool same_items(const std::vector<DrawItem>& a, const std::vector<DrawItem>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const DrawItem& x, const DrawItem& y) {
    return x.mesh == y.mesh && x.model == y.model && x.tint == y.tint && x.opacity == y.opacity &&
           x.true_color == y.true_color && x.floor == y.floor;
  });
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y == b.fov_y && a.near == b.near &&
         a.far == b.far;
}

}  // namespace

std::vector<bool> shared_robot_layers(const std::vector<DrawList>& lists, const std::vector<Camera>& cameras) {
  const std::size_t robots = lists.empty() ? 0 : lists.front().outlines.size();  // the last layer: triads, markers
  std::vector<bool> shared(robots, true);
  for (std::size_t k = 1; k < lists.size(); ++k)
    for (std::size_t l = 0; l < robots; ++l)
      shared[l] = shared[l] && lists[k].outlines.size() == robots && same_camera(cameras[k], cameras[0]) &&
                  same_items(lists[k].layers[l], lists[0].layers[l]);
  return shared;
}

Camera reaching_the_floor(Camera c, const DrawList& list) {
  if (!list.floor) return c;
  const Vec3 back = (c.eye - c.target).normalized();
  const FloorPlacement& f = *list.floor;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      const Vec3 corner = f.center + f.half_size * Vec3(sx, sy, 0);
      c.far = std::max(c.far, 1.05 * (c.eye - corner).dot(back));
    }
  return c;
}

}  // namespace poecal::render
