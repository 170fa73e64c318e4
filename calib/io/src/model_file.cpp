// Reading JSON model files, with the JSON path of the field in every error.
#include "poecal/io/model_file.hpp"
#include "poecal/io/numbers.hpp"
#include "poecal/io/urdf_model.hpp"

#include "json_document.hpp"
#include "model_file_keys.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace poecal {

namespace {

using detail::describe;
using detail::json;
using detail::Node;
using detail::read_number;
using detail::read_numbers;
using detail::read_string;
using detail::read_vec3;
namespace visual_key = detail::visual_key;

constexpr double kMinAxisNorm = 1e-12;

Vec3 read_axis(const Node& node) {
  const Vec3 axis = read_vec3(node);
  if (axis.norm() < kMinAxisNorm)
    node.fail("the axis [{}, {}, {}] has zero length; expected a direction", axis.x(), axis.y(), axis.z());
  return axis.normalized();
}

/// Accepts rounding in hand-written or exported quaternions, but not a
/// quaternion that is something else (a scaled one or an axis-angle).
Mat3 read_quaternion(const Node& node) {
  const auto q = read_numbers<4>(node);
  const double norm = Vec4(q[0], q[1], q[2], q[3]).norm();
  if (std::abs(norm - 1) > kQuaternionNormTolerance)
    node.fail("not a unit quaternion [w, x, y, z]: its norm is {}, expected 1 (within {})", norm,
              kQuaternionNormTolerance);
  return rotation_from_quaternion(q[0], q[1], q[2], q[3]);
}

SE3 read_pose(const Node& node) {
  node.expect_object();
  node.expect_only_keys({"position", "quaternion"});
  return {read_quaternion(node.at("quaternion")), read_vec3(node.at("position"))};
}

SE3 read_optional_pose(const Node& parent, std::string_view key) {
  const auto node = parent.find(key);
  return node ? read_pose(*node) : SE3::identity();
}

JointType read_joint_type(const Node& joint) {
  const Node node = joint.at("type");
  if (node.value() == "revolute") return JointType::revolute;
  if (node.value() == "prismatic") return JointType::prismatic;
  node.fail_expected("\"revolute\" or \"prismatic\"");
}

JointLimits read_limits(const Node& joint, JointType type) {
  const auto node = joint.find("limits");
  if (!node) return default_limits(type);
  const auto [lower, upper] = read_numbers<2>(*node);
  if (lower > upper) node->fail("the lower limit {} is above the upper limit {}", lower, upper);
  return {lower, upper};
}

double read_sign(const Node& joint) {
  const auto node = joint.find("sign");
  if (!node) return 1;
  const double sign = read_number(*node);
  if (sign != 1 && sign != -1) node->fail("expected +1 or -1, found {}", sign);
  return sign;
}

double read_optional_number(const Node& parent, std::string_view key) {
  const auto node = parent.find(key);
  return node ? read_number(*node) : 0.0;
}

// ---------------------------------------------------------------------------
// Link visuals

/// Meshes beside a model file move with it; "assets://" paths and absolute
/// ones are kept as written (and are written as they are: with_meshes_relative_to).
bool mesh_path_is_fixed(const std::string& mesh) {
  return mesh.starts_with(kAssetsScheme) || std::filesystem::path(mesh).is_absolute();
}

std::string resolve_mesh_path(const std::string& mesh, const std::string& source) {
  if (mesh_path_is_fixed(mesh)) return mesh;
  return (std::filesystem::path(source).parent_path() / mesh).lexically_normal().string();
}

int read_link_index(const Node& node, int dof) {
  const double link = read_number(node);
  if (link != std::floor(link) || link < 0 || link > dof)
    node.fail("expected a link index from 0 (the base) to {} (the last joint), found {}", dof, link);
  return static_cast<int>(link);
}

double read_length(const Node& node) {
  const double x = read_number(node);
  if (!(x > 0)) node.fail("expected a positive length in metres, found {}", x);
  return x;
}

/// The one shape key a visual has: mesh, box, cylinder or sphere.
VisualShape read_shape_key(const Node& node) {
  namespace key = visual_key;
  std::vector<std::string_view> given;
  for (std::string_view k : key::shapes)
    if (node.find(k)) given.push_back(k);
  if (given.size() != 1)
    node.fail("expected exactly one of the keys {}, found {}", fmt::join(key::shapes, ", "),
              given.empty() ? std::string("none") : fmt::format("{}", fmt::join(given, " and ")));
  if (given[0] == key::box) return VisualShape::box;
  if (given[0] == key::cylinder) return VisualShape::cylinder;
  if (given[0] == key::sphere) return VisualShape::sphere;
  return VisualShape::mesh;
}

void read_mesh(const Node& node, const std::string& source, LinkVisual& v) {
  namespace key = visual_key;
  const Node mesh = node.at(key::mesh);
  v.mesh = read_string(mesh);
  if (v.mesh.empty()) mesh.fail("expected a mesh file path, found an empty string");
  v.mesh = resolve_mesh_path(v.mesh, source);
  if (const auto scale = node.find(key::scale)) {
    v.scale = read_vec3(*scale);
    if ((v.scale.array() <= 0).any())
      scale->fail("expected three positive scale factors, found [{}, {}, {}]", v.scale.x(), v.scale.y(), v.scale.z());
  }
  if (const auto uri = node.find(key::uri)) v.uri = read_string(*uri);
}

void read_primitive(const Node& node, LinkVisual& v) {
  namespace key = visual_key;
  for (std::string_view mesh_only : {key::scale, key::uri})
    if (const auto k = node.find(mesh_only)) k->fail("belongs to a mesh; a box, cylinder or sphere has its size");
  if (v.shape == VisualShape::box) {
    const Node box = node.at(key::box);
    v.size = read_vec3(box);
    if (!(v.size.array() > 0).all())
      box.fail("expected three positive lengths [x, y, z] in metres, found [{}, {}, {}]", v.size.x(), v.size.y(),
               v.size.z());
    return;
  }
  const Node shape = node.at(v.shape == VisualShape::cylinder ? key::cylinder : key::sphere);
  shape.expect_object();
  if (v.shape == VisualShape::sphere) {
    shape.expect_only_keys({key::radius});
    v.size = Vec3(read_length(shape.at(key::radius)), 0, 0);
    return;
  }
  shape.expect_only_keys({key::radius, key::length});
  v.size = Vec3(read_length(shape.at(key::radius)), read_length(shape.at(key::length)), 0);
}

LinkVisual read_visual(const Node& node, int dof, const std::string& source) {
  namespace key = visual_key;
  node.expect_object();
  node.expect_only_keys({key::link, key::mesh, key::box, key::cylinder, key::sphere, key::origin, key::scale,
                         key::color, key::uri});
  LinkVisual v;
  v.link = read_link_index(node.at(key::link), dof);
  v.shape = read_shape_key(node);
  if (v.shape == VisualShape::mesh) read_mesh(node, source, v);
  else read_primitive(node, v);
  v.origin = read_optional_pose(node, key::origin);
  if (const auto color = node.find(key::color)) {
    const auto c = read_numbers<4>(*color);
    const Vec4 rgba(c[0], c[1], c[2], c[3]);
    if ((rgba.array() < 0).any() || (rgba.array() > 1).any())
      color->fail("expected RGBA values in [0, 1], found [{}, {}, {}, {}]", c[0], c[1], c[2], c[3]);
    v.color = rgba;
  }
  return v;
}

std::vector<LinkVisual> read_visuals(const Node& root, int dof, const std::string& source) {
  const auto node = root.find("visuals");
  if (!node) return {};
  if (!node->value().is_array()) node->fail_expected("an array of link visuals");
  std::vector<LinkVisual> visuals;
  for (std::size_t i = 0; i < node->value().size(); ++i) visuals.push_back(read_visual(node->element(i), dof, source));
  return visuals;
}

// ---------------------------------------------------------------------------
// Masses and compliance

double read_mass(const Node& node) {
  const double m = read_number(node);
  if (!(m >= 0)) node.fail("expected a mass in kg >= 0, found {}", m);
  return m;
}

std::vector<PointMass> read_masses(const Node& root, int dof) {
  namespace key = detail::load_key;
  const auto node = root.find(key::masses);
  if (!node) return {};
  if (!node->value().is_array()) node->fail_expected("an array of link masses");
  std::vector<PointMass> masses;
  for (std::size_t i = 0; i < node->value().size(); ++i) {
    const Node m = node->element(i);
    m.expect_only_keys({key::link, key::mass, key::centre});
    masses.push_back({read_link_index(m.at(key::link), dof), read_mass(m.at(key::mass)), read_vec3(m.at(key::centre))});
  }
  return masses;
}

std::optional<Compliance> read_compliance(const Node& root, int dof) {
  namespace key = detail::load_key;
  const auto node = root.find(key::compliance);
  if (!node) return std::nullopt;
  node->expect_only_keys({key::k, key::gravity, key::payload});
  if (dof > kMaxCompliantDof) node->fail("an elastic robot has at most {} joints, this one {}", kMaxCompliantDof, dof);
  const Node k = node->at(key::k);
  if (!k.value().is_array() || k.value().size() != static_cast<std::size_t>(dof))
    k.fail_expected(fmt::format("an array of {} compliances, one per joint (rad/Nm, prismatic m/N)", dof));
  Compliance c;
  for (std::size_t i = 0; i < k.value().size(); ++i) c.k.push_back(read_number(k.element(i)));
  if (const auto g = node->find(key::gravity)) c.loading.gravity = read_vec3(*g);
  if (const auto p = node->find(key::payload)) {
    p->expect_only_keys({key::mass, key::centre});
    c.loading.payload = Payload{read_mass(p->at(key::mass)), read_vec3(p->at(key::centre))};
  }
  return c;
}

/// "urdf": {"base_link", "tip_link", "joints": [{"name", "link", "frame"}]}, one
/// entry per joint: the names URDF export keeps (model.hpp, UrdfNames).
std::optional<UrdfNames> read_urdf_names(const Node& root, int dof) {
  const auto node = root.find("urdf");
  if (!node) return std::nullopt;
  node->expect_object();
  node->expect_only_keys({"base_link", "tip_link", "joints"});
  UrdfNames names{read_string(node->at("base_link")), read_string(node->at("tip_link")), {}};
  const Node joints = node->at("joints");
  if (!joints.value().is_array() || joints.value().size() != static_cast<std::size_t>(dof))
    joints.fail_expected(fmt::format("an array of {} joint names, one per joint", dof));
  for (std::size_t i = 0; i < joints.value().size(); ++i) {
    const Node j = joints.element(i);
    j.expect_object();
    j.expect_only_keys({"name", "link", "frame"});
    names.joints.push_back({read_string(j.at("name")), read_string(j.at("link")), read_pose(j.at("frame"))});
  }
  return names;
}

// ---------------------------------------------------------------------------
// Model parts

std::vector<Node> read_joint_nodes(const Node& root) {
  const Node joints = root.at("joints");
  if (!joints.value().is_array()) joints.fail_expected("an array of joints");
  if (joints.value().empty()) joints.fail("expected at least one joint, found an empty array");
  std::vector<Node> nodes;
  for (std::size_t i = 0; i < joints.value().size(); ++i) {
    nodes.push_back(joints.element(i));
    nodes.back().expect_object();
  }
  return nodes;
}

DhJoint read_dh_joint(const Node& node) {
  const JointType type = read_joint_type(node);
  node.expect_only_keys({"type", "a", "alpha", "d", "offset", "sign", "limits"});
  DhJoint j;
  j.type = type;
  j.a = read_number(node.at("a"));
  j.alpha = read_number(node.at("alpha"));
  j.d = read_number(node.at("d"));
  j.offset = read_optional_number(node, "offset");
  j.sign = read_sign(node);
  j.limits = read_limits(node, type);
  return j;
}

Joint read_poe_joint(const Node& node) {
  const JointType type = read_joint_type(node);
  if (type == JointType::prismatic) {
    // A point on a prismatic joint means nothing; a file that gives one may
    // have the joint's type wrong.
    node.expect_only_keys({"type", "axis", "limits"});
    return prismatic_joint(read_axis(node.at("axis")), read_limits(node, type));
  }
  node.expect_only_keys({"type", "axis", "point", "limits"});
  return revolute_joint(read_axis(node.at("axis")), read_vec3(node.at("point")), read_limits(node, type));
}

Model read_dh_model(const Node& root, DhConvention convention, std::string name) {
  root.expect_only_keys({"schema", "name", "convention", "joints", "base", "tool", "visuals", "urdf",
                         detail::load_key::masses, detail::load_key::compliance});
  DhTable table;
  table.convention = convention;
  for (const Node& joint : read_joint_nodes(root)) table.joints.push_back(read_dh_joint(joint));
  table.base = read_optional_pose(root, "base");
  table.tool = read_optional_pose(root, "tool");
  return model_from_dh(std::move(name), table);
}

Model read_poe_model(const Node& root, std::string name) {
  root.expect_only_keys({"schema", "name", "convention", "joints", "home", "visuals", "urdf", detail::load_key::masses,
                         detail::load_key::compliance});
  Model model;
  model.name = std::move(name);
  for (const Node& joint : read_joint_nodes(root)) model.joints.push_back(read_poe_joint(joint));
  model.home = read_pose(root.at("home"));
  return model;
}

void check_schema(const Node& root) {
  const auto node = root.find("schema");
  if (node && node->value() != kModelSchema) node->fail_expected(fmt::format("\"{}\"", kModelSchema));
}

/// An empty name is no name: the file's stem names the robot then.
std::string read_name(const Node& root, const std::string& source) {
  const auto node = root.find("name");
  std::string name = node ? read_string(*node) : std::string();
  return name.empty() ? std::filesystem::path(source).stem().string() : name;
}

Model read_model(const Node& root, const std::string& source) {
  check_schema(root);
  std::string name = read_name(root, source);
  const Node convention = root.at("convention");
  Model model;
  if (convention.value() == "dh") model = read_dh_model(root, DhConvention::standard, std::move(name));
  else if (convention.value() == "mdh") model = read_dh_model(root, DhConvention::modified, std::move(name));
  else if (convention.value() == "poe") model = read_poe_model(root, std::move(name));
  else convention.fail_expected("\"dh\", \"mdh\" or \"poe\"");
  model.visuals = read_visuals(root, model.dof(), source);
  model.urdf = read_urdf_names(root, model.dof());
  model.masses = read_masses(root, model.dof());
  model.compliance = read_compliance(root, model.dof());
  return model;
}

/// A model file of a few dozen joints with meshes listed is a few kilobytes;
/// this bounds the memory a wrong or hostile file can take.
constexpr std::uintmax_t kMaxModelFileBytes = 16 * 1024 * 1024;

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw_input_error(path, 0, "", "no such model file");
  if (std::filesystem::is_directory(path, ec))
    throw_input_error(path, 0, "", "is a directory, expected a JSON model file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxModelFileBytes)
    throw_input_error(path, 0, "", "{} bytes: larger than the {} bytes a model file may have", size,
                      kMaxModelFileBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "", "cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw_input_error(path, 0, "", "cannot read the model file");
  return text.str();
}

}  // namespace

Model parse_model_json(std::string_view text, const std::string& source) {
  const json document = detail::parse_json(text, source);
  const Node root(document, "", source);
  if (!root.value().is_object()) root.fail("expected a JSON object at the top level, found {}", describe(root.value()));
  return read_model(root, source);
}

Model load_model_file(const std::string& path) { return parse_model_json(read_text_file(path), path); }

Model with_meshes_relative_to(Model model, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::path folder =
      fs::absolute(file.parent_path().empty() ? fs::path(".") : file.parent_path()).lexically_normal();
  for (LinkVisual& v : model.visuals) {
    if (v.shape != VisualShape::mesh || mesh_path_is_fixed(v.mesh)) continue;
    const fs::path mesh = fs::absolute(v.mesh).lexically_normal();
    const fs::path relative = mesh.lexically_relative(folder);
    v.mesh = (relative.empty() ? mesh : relative).string();
  }
  return model;
}

Model load_robot(const std::string& name_or_path) {
  if (auto model = builtin_robot(name_or_path)) return *std::move(model);
  if (is_urdf_path(name_or_path)) return load_urdf(name_or_path, {}).model;
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec))
    throw InputError(fmt::format("unknown robot '{}': not a built-in robot ({}) and no such file", name_or_path,
                                 fmt::join(builtin_robot_names(), ", ")));
  return load_model_file(name_or_path);
}

}  // namespace poecal
