// JSON model files: reading with a JSON path in every error, writing the DH
// table a model came from or its POE form.
#include "poecal/calib/model_file.hpp"
#include "poecal/calib/urdf_model.hpp"

#include "poecal/calib/error.hpp"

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

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

constexpr std::string_view kSchema = "poecal.model/1";
constexpr double kMinAxisNorm = 1e-12;
constexpr double kQuaternionNormTolerance = 1e-3;
// Tighter than any real geometry change (calibrations move axes by 1e-5 and
// more), looser than the rounding of copying a model around.
constexpr double kDhMatchTolerance = 1e-12;

// ---------------------------------------------------------------------------
// Syntax errors

struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

/// nlohmann reports the count of bytes read, the offending one included; its
/// own line/column point past a newline that ended a bad token. Columns count
/// UTF-8 characters, as an editor shows them.
TextPosition text_position(std::string_view text, std::size_t bytes_read) {
  const std::size_t offset = std::min(bytes_read > 0 ? bytes_read - 1 : 0, text.size());
  TextPosition pos;
  for (std::size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++pos.line;
      pos.column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++pos.column;
    }
  }
  return pos;
}

/// nlohmann's message without its "[json.exception...] parse error at line
/// L, column C: " prefix, whose position we replace by our own.
std::string parser_detail(std::string_view what) {
  if (const auto i = what.find("] "); i != std::string_view::npos) what.remove_prefix(i + 2);
  if (what.starts_with("parse error"))
    if (const auto i = what.find(": "); i != std::string_view::npos) what.remove_prefix(i + 2);
  return std::string(what);
}

/// A SAX handler that builds nothing and keeps the first error with its
/// position: `json::parse` throws number overflow (out_of_range.406) without
/// any position, and the SAX interface is the public way to get one.
class ErrorLocator : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const json::exception& ex) override {
    overflow_ = ex.id == 406;
    // An overflowing number is reported after it was read; point at its start.
    position_ = overflow_ && last_token.size() <= position ? position - last_token.size() + 1 : position;
    token_ = last_token;
    detail_ = parser_detail(ex.what());
    return false;
  }

  std::size_t position() const { return position_; }
  std::string message() const {
    return overflow_ ? fmt::format("the number {} is not finite (out of the range of a double)", token_)
                     : fmt::format("invalid JSON: {}", detail_);
  }

 private:
  std::size_t position_ = 0;
  std::string token_;
  std::string detail_;
  bool overflow_ = false;
};

[[noreturn]] void throw_syntax_error(std::string_view text, const std::string& source) {
  ErrorLocator locator;
  json::sax_parse(text.begin(), text.end(), &locator);
  const TextPosition pos = text_position(text, locator.position());
  throw_input_error(source, pos.line, "", "column {}: {}", pos.column, locator.message());
}

json parse_json(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception&) {
    throw_syntax_error(text, source);
  }
}

// ---------------------------------------------------------------------------
// Navigating the document

/// What a value is, for "expected X, found Y".
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::string: {
      const auto& s = v.get_ref<const std::string&>();
      return s.size() <= 40 ? fmt::format("the string \"{}\"", s)
                            : fmt::format("the string \"{}...\"", s.substr(0, 40));
    }
    case json::value_t::number_float: return fmt::format("the number {}", v.get<double>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return fmt::format("the number {}", v.dump());
    case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case json::value_t::null: return "null";
    case json::value_t::array:
      return v.empty() ? "an empty array" : fmt::format("an array of {} elements", v.size());
    case json::value_t::object: return "an object";
    default: return "a binary value";
  }
}

/// A JSON value with its file and path ("joints[2].axis"; empty at the top
/// level), so that every error can say where it is.
class Node {
 public:
  Node(const json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const json& value() const { return *value_; }

  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) const {
    const std::string where = path_.empty() ? "" : path_ + ": ";
    throw_input_error(*source_, 0, "", "{}{}", where, fmt::format(format, std::forward<Args>(args)...));
  }

  [[noreturn]] void fail_expected(std::string_view expected) const {
    fail("expected {}, found {}", expected, describe(*value_));
  }

  void expect_object() const {
    if (!value_->is_object()) fail_expected("an object");
  }

  /// A typo in an optional key ("ofset") would otherwise silently give the default.
  void expect_only_keys(std::initializer_list<std::string_view> allowed) const {
    for (const auto& item : value_->items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
        fail("unknown key '{}' (expected {})", item.key(), fmt::join(allowed, ", "));
    }
  }

  std::optional<Node> find(std::string_view key) const {
    const auto it = value_->find(std::string(key));
    if (it == value_->end()) return std::nullopt;
    return Node(*it, path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key), *source_);
  }

  Node at(std::string_view key) const {
    if (auto child = find(key)) return *child;
    fail("missing key '{}'", key);
  }

  Node element(std::size_t i) const { return Node((*value_)[i], fmt::format("{}[{}]", path_, i), *source_); }

 private:
  const json* value_;
  std::string path_;
  const std::string* source_;
};

// ---------------------------------------------------------------------------
// Values

// json::parse rejects numbers that overflow to infinity (see ErrorLocator), so
// every number read here is finite.
double read_number(const Node& node) {
  if (!node.value().is_number()) node.fail_expected("a number");
  return node.value().get<double>();
}

template <std::size_t N>
std::array<double, N> read_numbers(const Node& node) {
  if (!node.value().is_array() || node.value().size() != N)
    node.fail_expected(fmt::format("an array of {} numbers", N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = read_number(node.element(i));
  return out;
}

Vec3 read_vec3(const Node& node) {
  const auto a = read_numbers<3>(node);
  return {a[0], a[1], a[2]};
}

Vec3 read_axis(const Node& node) {
  const Vec3 axis = read_vec3(node);
  if (axis.norm() < kMinAxisNorm)
    node.fail("the axis [{}, {}, {}] has zero length; expected a direction", axis.x(), axis.y(),
              axis.z());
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

std::string read_string(const Node& node) {
  if (!node.value().is_string()) node.fail_expected("a string");
  return node.value().get<std::string>();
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
/// ones are kept as written.
std::string resolve_mesh_path(const std::string& mesh, const std::string& source) {
  if (mesh.starts_with(kAssetsScheme) || std::filesystem::path(mesh).is_absolute()) return mesh;
  return (std::filesystem::path(source).parent_path() / mesh).lexically_normal().string();
}

int read_link_index(const Node& node, int dof) {
  const double link = read_number(node);
  if (link != std::floor(link) || link < 0 || link > dof)
    node.fail("expected a link index from 0 (the base) to {} (the last joint), found {}", dof, link);
  return static_cast<int>(link);
}

LinkVisual read_visual(const Node& node, int dof, const std::string& source) {
  node.expect_object();
  node.expect_only_keys({"link", "mesh", "origin", "scale", "color", "uri"});
  LinkVisual v;
  v.link = read_link_index(node.at("link"), dof);
  const Node mesh = node.at("mesh");
  v.mesh = read_string(mesh);
  if (v.mesh.empty()) mesh.fail("expected a mesh file path, found an empty string");
  v.mesh = resolve_mesh_path(v.mesh, source);
  v.origin = read_optional_pose(node, "origin");
  if (const auto scale = node.find("scale")) {
    v.scale = read_vec3(*scale);
    if ((v.scale.array() <= 0).any())
      scale->fail("expected three positive scale factors, found [{}, {}, {}]", v.scale.x(), v.scale.y(),
                  v.scale.z());
  }
  if (const auto color = node.find("color")) {
    const auto c = read_numbers<4>(*color);
    const Vec4 rgba(c[0], c[1], c[2], c[3]);
    if ((rgba.array() < 0).any() || (rgba.array() > 1).any())
      color->fail("expected RGBA values in [0, 1], found [{}, {}, {}, {}]", c[0], c[1], c[2], c[3]);
    v.color = rgba;
  }
  if (const auto uri = node.find("uri")) v.uri = read_string(*uri);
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
  return revolute_joint(read_axis(node.at("axis")), read_vec3(node.at("point")),
                        read_limits(node, type));
}

Model read_dh_model(const Node& root, DhConvention convention, std::string name) {
  root.expect_only_keys({"schema", "name", "convention", "joints", "base", "tool", "visuals", "urdf"});
  DhTable table;
  table.convention = convention;
  for (const Node& joint : read_joint_nodes(root)) table.joints.push_back(read_dh_joint(joint));
  table.base = read_optional_pose(root, "base");
  table.tool = read_optional_pose(root, "tool");
  return model_from_dh(std::move(name), table);
}

Model read_poe_model(const Node& root, std::string name) {
  root.expect_only_keys({"schema", "name", "convention", "joints", "home", "visuals", "urdf"});
  Model model;
  model.name = std::move(name);
  for (const Node& joint : read_joint_nodes(root)) model.joints.push_back(read_poe_joint(joint));
  model.home = read_pose(root.at("home"));
  return model;
}

void check_schema(const Node& root) {
  const auto node = root.find("schema");
  if (node && node->value() != kSchema) node->fail_expected(fmt::format("\"{}\"", kSchema));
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
  return model;
}

// ---------------------------------------------------------------------------
// Writing

ordered_json vec_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  ordered_json out = ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

ordered_json pose_json(const SE3& g) {
  return {{"position", vec_json(g.p)}, {"quaternion", vec_json(quaternion_from_rotation(g.R))}};
}

ordered_json limits_json(const JointLimits& limits) { return {limits.lower, limits.upper}; }

std::string_view joint_type_name(JointType type) {
  return type == JointType::revolute ? "revolute" : "prismatic";
}

ordered_json dh_joint_json(const DhJoint& j) {
  return {{"type", joint_type_name(j.type)}, {"a", j.a}, {"alpha", j.alpha}, {"d", j.d},
          {"offset", j.offset}, {"sign", j.sign}, {"limits", limits_json(j.limits)}};
}

ordered_json poe_joint_json(const Joint& j) {
  ordered_json out = {{"type", joint_type_name(j.type)}};
  if (j.type == JointType::revolute) {
    out["axis"] = vec_json(j.twist.head<3>());
    out["point"] = vec_json(joint_axis_point(j));
  } else {
    out["axis"] = vec_json(j.twist.tail<3>());
  }
  out["limits"] = limits_json(j.limits);
  return out;
}

ordered_json model_header_json(const Model& model, std::string_view convention) {
  return {{"schema", kSchema}, {"name", model.name}, {"convention", convention}};
}

ordered_json dh_model_json(const Model& model, const DhTable& table) {
  ordered_json out =
      model_header_json(model, table.convention == DhConvention::standard ? "dh" : "mdh");
  out["joints"] = ordered_json::array();
  for (const DhJoint& j : table.joints) out["joints"].push_back(dh_joint_json(j));
  out["base"] = pose_json(table.base);
  out["tool"] = pose_json(table.tool);
  return out;
}

ordered_json poe_model_json(const Model& model) {
  ordered_json out = model_header_json(model, "poe");
  out["joints"] = ordered_json::array();
  for (const Joint& j : model.joints) out["joints"].push_back(poe_joint_json(j));
  out["home"] = pose_json(model.home);
  return out;
}

ordered_json visuals_json(const std::vector<LinkVisual>& visuals) {
  ordered_json out = ordered_json::array();
  for (const LinkVisual& v : visuals) {
    ordered_json item = {{"link", v.link}, {"mesh", v.mesh}, {"origin", pose_json(v.origin)},
                         {"scale", vec_json(v.scale)}};
    if (v.color) item["color"] = vec_json(*v.color);
    if (!v.uri.empty()) item["uri"] = v.uri;
    out.push_back(std::move(item));
  }
  return out;
}

bool nearly_equal(const SE3& a, const SE3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() <= kDhMatchTolerance;
}

/// A model whose twists were changed after it was made from a table (an
/// identified model) still carries that table; writing it would silently turn
/// the file back into the nominal robot.
bool dh_table_describes(const Model& model, const DhTable& table) {
  const Model rebuilt = model_from_dh(model.name, table);
  if (rebuilt.dof() != model.dof() || !nearly_equal(rebuilt.home, model.home)) return false;
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& a = rebuilt.joints[i];
    const Joint& b = model.joints[i];
    if (a.type != b.type || a.limits.lower != b.limits.lower || a.limits.upper != b.limits.upper ||
        (a.twist - b.twist).cwiseAbs().maxCoeff() > kDhMatchTolerance)
      return false;
  }
  return true;
}

/// JSON has no inf or NaN (nlohmann writes null), so such a model would make
/// a file that cannot be read back.
bool is_finite(const Model& model) {
  bool finite = model.home.matrix().allFinite();
  for (const Joint& j : model.joints)
    finite = finite && j.twist.allFinite() && std::isfinite(j.limits.lower) && std::isfinite(j.limits.upper);
  return finite;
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
  const json document = parse_json(text, source);
  const Node root(document, "", source);
  if (!root.value().is_object())
    root.fail("expected a JSON object at the top level, found {}", describe(root.value()));
  return read_model(root, source);
}

Model load_model_file(const std::string& path) { return parse_model_json(read_text_file(path), path); }

std::string model_to_json(const Model& model) {
  if (!is_finite(model))
    throw std::invalid_argument(
        fmt::format("model_to_json: model '{}' has a non-finite twist, home pose or limit", model.name));
  const bool write_dh = model.dh && dh_table_describes(model, *model.dh);
  ordered_json out = write_dh ? dh_model_json(model, *model.dh) : poe_model_json(model);
  if (!model.visuals.empty()) out["visuals"] = visuals_json(model.visuals);
  if (model.urdf) {
    ordered_json joints = ordered_json::array();
    for (const UrdfJointName& j : model.urdf->joints)
      joints.push_back({{"name", j.joint}, {"link", j.link}, {"frame", pose_json(j.frame)}});
    out["urdf"] = {{"base_link", model.urdf->base_link}, {"tip_link", model.urdf->tip_link}, {"joints", joints}};
  }
  return out.dump(2) + "\n";
}

Model load_robot(const std::string& name_or_path) {
  if (auto model = builtin_robot(name_or_path)) return *std::move(model);
  if (is_urdf_path(name_or_path)) return load_urdf(name_or_path, {}).model;
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec))
    throw InputError(fmt::format("unknown robot '{}': not a built-in robot ({}) and no such file",
                                 name_or_path, fmt::join(builtin_robot_names(), ", ")));
  return load_model_file(name_or_path);
}

}  // namespace poecal
