#include "poecal/io/ur_kinematics.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/io/numbers.hpp"
#include "poecal/io/urdf_model.hpp"
#include "urdf_frames.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <sstream>

namespace poecal {

namespace {

/// The keys of each entry, in the order UR's files list them.
constexpr std::array<std::string_view, 6> kOriginKeys{"x", "y", "z", "roll", "pitch", "yaw"};
constexpr std::string_view kTop = "kinematics", kHash = "hash";
/// UR's base frame: the link the shoulder hangs from in UR's description, or
/// ROS-Industrial's `base` (the same frame), which older URDFs have alone.
constexpr std::array<std::string_view, 2> kUrBaseLinks{"base_link_inertia", "base"};
/// A URDF axis this close to z is z.
constexpr double kAxisTolerance = 1e-9;

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

void check_ur_joints(const Model& m, const std::string& source) {
  std::vector<std::string> names;
  if (m.urdf)
    for (const UrdfJointName& j : m.urdf->joints) names.push_back(j.joint);
  const bool ur = names.size() == kUrJoints.size() && std::equal(names.begin(), names.end(), kUrJoints.begin()) &&
                  m.revolute_count() == m.dof();
  if (!ur)
    throw_input_error(source, 0, "",
                      "ur-kinematics is for a UR arm read from its URDF, six revolute joints {}; the model has {}",
                      fmt::join(kUrJoints, ", "),
                      names.empty() ? "no URDF joint names" : fmt::format("{}", fmt::join(names, ", ")));
}

SE3 ur_base(const UrdfModel& robot, const std::string& source) {
  for (std::string_view name : kUrBaseLinks)
    if (const auto it = robot.links.find(std::string(name)); it != robot.links.end()) return it->second.frame;
  throw_input_error(source, 0, "", "no link '{}': the URDF is not a UR description (its base frame is not known)",
                    fmt::join(kUrBaseLinks, "' or '"));
}

/// UR's description turns every joint about z of its link's frame; other
/// URDFs' link frames are turned about the axes against its frames.
bool has_ur_frames(const UrdfModel& robot) {
  if (!robot.links.count(std::string(kUrBaseLinks[0]))) return false;
  for (std::size_t i = 0; i < robot.model.joints.size(); ++i) {
    const Vec3 w = robot.model.joints[i].twist.head<3>();
    if ((robot.model.urdf->joints[i].frame.R.transpose() * w - Vec3::UnitZ()).norm() > kAxisTolerance) return false;
  }
  return true;
}

/// The frame turned the least that puts z on `axis` (given in the frame).
SE3 z_on_axis(const SE3& frame, const Vec3& axis) {
  return {frame.R * Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix(), frame.p};
}

struct YamlLine {
  std::size_t number, indent;
  std::string key, value;
};

/// "  key: value" lines, comments and blank lines left out.
std::vector<YamlLine> yaml_lines(const std::string& text, const std::string& source) {
  std::vector<YamlLine> lines;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t hash = line.find(" #");
    if (hash != std::string::npos) line.erase(hash);
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || line[indent] == '#') continue;
    const std::size_t colon = line.find(':', indent);
    if (colon == std::string::npos) throw_input_error(source, number, "", "expected 'key: value', got '{}'", line);
    const auto trim = [](std::string s) {
      s.erase(s.find_last_not_of(" \t") + 1);
      s.erase(0, std::min(s.size(), s.find_first_not_of(" \t")));
      return s;
    };
    lines.push_back({number, indent, trim(line.substr(indent, colon - indent)), trim(line.substr(colon + 1))});
  }
  return lines;
}

}  // namespace

UrKinematics ur_kinematics(const Model& m, const std::string& urdf, const std::string& source) {
  check_ur_joints(m, source);
  const UrdfModel robot = parse_urdf(urdf, source, {m.urdf->base_link, m.urdf->tip_link, {}, true});
  UrKinematics k;
  k.base = ur_base(robot, source);
  if (!has_ur_frames(robot))
    k.warnings.push_back(fmt::format(
        "{}: not a URDF of UR's current description (the link {}, joint axes along z): the file's kinematics are "
        "right, but its link frames are this URDF's, turned onto the axes, not the description's, whose meshes "
        "would then be drawn turned; calibrate from a URDF made by ur_description's xacro",
        source, kUrBaseLinks[0]));
  SE3 previous = k.base;
  for (std::size_t i = 0; i < kUrJoints.size(); ++i) {
    const detail::JointFrame g = detail::calibrated_link_frame(m.joints[i], m.urdf->joints[i].frame);
    const SE3 frame = z_on_axis(g.frame, g.axis);
    k.origins[i] = previous.inverse() * frame;
    previous = frame;
  }
  k.tcp = previous.inverse() * m.home;
  return k;
}

std::string ur_kinematics_yaml(const UrKinematics& k, std::string_view robot) {
  std::string entries;
  for (std::size_t i = 0; i < k.origins.size(); ++i) {
    const Vec3 a = detail::rpy(k.origins[i].R);
    const std::array<double, 6> values{k.origins[i].p.x(), k.origins[i].p.y(), k.origins[i].p.z(), a.x(), a.y(), a.z()};
    entries += fmt::format("  {}:\n", kUrKinematicsEntries[i]);
    for (std::size_t j = 0; j < values.size(); ++j) entries += fmt::format("    {}: {}\n", kOriginKeys[j], values[j]);
  }
  const Vec3 r = log_so3(k.tcp.R);
  return fmt::format("# UR kinematics of {} calibrated by poecal: the joint origins of UR's description.\n"
                     "# The calibrated tool frame in tool0, the TCP to set in the controller\n"
                     "# (x, y, z in m; rotation vector rx, ry, rz in rad):\n"
                     "# tcp: [{}, {}, {}, {}, {}, {}]\n{}:\n{}  {}: poecal_{:016x}\n",
                     robot, k.tcp.p.x(), k.tcp.p.y(), k.tcp.p.z(), r.x(), r.y(), r.z(), kTop, entries, kHash,
                     fnv1a(entries));
}

std::array<SE3, 6> parse_ur_kinematics(const std::string& text, const std::string& source) {
  const std::vector<YamlLine> lines = yaml_lines(text, source);
  if (lines.empty() || lines.front().indent != 0 || lines.front().key != kTop || !lines.front().value.empty())
    throw_input_error(source, lines.empty() ? 0 : lines.front().number, "", "expected '{}:' first", kTop);
  std::map<std::string, std::map<std::string, double>> values;
  std::string entry;
  std::size_t entry_indent = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const YamlLine& l = lines[i];
    if (l.indent == 0) throw_input_error(source, l.number, "", "'{}': a second top-level key", l.key);
    if (entry.empty() || l.indent <= entry_indent) {
      entry_indent = l.indent;
      entry.clear();
      if (l.key == kHash) continue;
      if (std::find(kUrKinematicsEntries.begin(), kUrKinematicsEntries.end(), l.key) == kUrKinematicsEntries.end())
        throw_input_error(source, l.number, "", "'{}': not one of {} or {}", l.key,
                          fmt::join(kUrKinematicsEntries, ", "), kHash);
      if (!l.value.empty() || values.count(l.key))
        throw_input_error(source, l.number, "", "'{}': expected one group of keys", l.key);
      entry = l.key;
      values[entry];
      continue;
    }
    if (std::find(kOriginKeys.begin(), kOriginKeys.end(), l.key) == kOriginKeys.end() || values[entry].count(l.key))
      throw_input_error(source, l.number, "", "'{}.{}': expected each of {} once", entry, l.key,
                        fmt::join(kOriginKeys, ", "));
    const ParsedNumber n = parse_number(l.value);
    if (!n) throw_input_error(source, l.number, "", "'{}.{}': {}", entry, l.key, number_error_text(n.error, l.value));
    values[entry][l.key] = n.value;
  }
  std::array<SE3, 6> origins;
  for (std::size_t i = 0; i < kUrKinematicsEntries.size(); ++i) {
    const std::string name(kUrKinematicsEntries[i]);
    const auto& v = values[name];
    for (std::string_view key : kOriginKeys)
      if (!v.count(std::string(key))) throw_input_error(source, 0, "", "'{}.{}' is missing", name, key);
    origins[i] = {detail::rotation_from_rpy({v.at("roll"), v.at("pitch"), v.at("yaw")}),
                  Vec3(v.at("x"), v.at("y"), v.at("z"))};
  }
  return origins;
}

std::string ur_description_urdf(const std::array<SE3, 6>& origins) {
  constexpr std::array<std::string_view, 7> kLinks{"base_link_inertia", "shoulder_link", "upper_arm_link",
                                                   "forearm_link",      "wrist_1_link",  "wrist_2_link",
                                                   "wrist_3_link"};
  std::string out = "<?xml version=\"1.0\"?>\n<robot name=\"ur\">\n  <link name=\"base_link_inertia\"/>\n";
  const auto joint = [&](std::string_view name, std::string_view type, std::string_view parent, std::string_view child,
                         const SE3& origin, std::string_view axis) {
    out += fmt::format("  <link name=\"{}\"/>\n  <joint name=\"{}\" type=\"{}\">\n    <parent link=\"{}\"/>\n"
                       "    <child link=\"{}\"/>\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n{}  </joint>\n",
                       child, name, type, parent, child, detail::xyz_text(origin.p),
                       detail::xyz_text(detail::rpy(origin.R)), axis);
  };
  for (std::size_t i = 0; i < origins.size(); ++i)
    joint(kUrJoints[i], "revolute", kLinks[i], kLinks[i + 1], origins[i],
          "    <axis xyz=\"0 0 1\"/>\n    <limit lower=\"-6.2832\" upper=\"6.2832\" effort=\"0\" velocity=\"0\"/>\n");
  // UR's flange and tool0: turned twice, so that tool0 is wrist_3_link's frame again
  joint("wrist_3-flange", "fixed", "wrist_3_link", "flange",
        {detail::rotation_from_rpy({0, -M_PI / 2, -M_PI / 2}), Vec3::Zero()}, "");
  joint("flange-tool0", "fixed", "flange", "tool0", {detail::rotation_from_rpy({M_PI / 2, 0, M_PI / 2}), Vec3::Zero()},
        "");
  return out + "</robot>\n";
}

Model ur_kinematics_model(const std::array<SE3, 6>& origins, const SE3& base, const SE3& tcp) {
  Model m = parse_urdf(ur_description_urdf(origins), "ur_description", {"base_link_inertia", "tool0", {}, true}).model;
  for (Joint& j : m.joints) j.twist = Ad(base) * j.twist;
  m.home = base * m.home * tcp;
  return m;
}

}  // namespace poecal
