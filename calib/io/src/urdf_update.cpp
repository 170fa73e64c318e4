#include "poecal/io/urdf_update.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/urdf_model.hpp"
#include "urdf_frames.hpp"
#include "xml_scan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace poecal {

namespace {

using detail::XmlElement;

/// Tolerances of the read-back, for a robot within a metre of its base (they
/// grow with the farthest link, as rounding does): the chain to the model, kept
/// joints to themselves.
constexpr double kChainTolerance = 1e-9;
constexpr double kKeptTolerance = 1e-12;
/// A tool frame this close to the last link's frame needs no link of its own.
constexpr double kSameFrame = 1e-12;

struct Edit {
  std::size_t begin, end;  // the bytes replaced; begin == end inserts
  std::string text;
};

/// The URDF's text with its <robot> element and the <link> and <joint> children by name.
struct UrdfText {
  const std::string& text;
  std::vector<XmlElement> elements;
  std::size_t robot = 0;
  std::map<std::string, std::size_t> links, joints;

  UrdfText(const std::string& urdf, const std::string& source) : text(urdf), elements(detail::scan_xml(urdf, source)) {
    const auto top = std::find_if(elements.begin(), elements.end(),
                                  [](const XmlElement& e) { return e.parent == -1 && e.name == "robot"; });
    if (top == elements.end()) throw_input_error(source, 0, "", "no <robot> element");
    robot = static_cast<std::size_t>(top - elements.begin());
    for (std::size_t i = robot + 1; i < elements.size(); ++i) {
      const XmlElement& e = elements[i];
      if (e.parent != static_cast<int>(robot) || (e.name != "link" && e.name != "joint")) continue;
      const detail::XmlAttribute* name = e.attribute("name");
      if (!name) continue;
      const std::string value = detail::attribute_value(text, *name);
      if (!(e.name == "link" ? links : joints).emplace(value, i).second)
        throw_input_error(source, 0, "", "two <{} name=\"{}\"> elements", e.name, value);
    }
  }

  /// The indentation of the line element `i` starts on.
  std::string indent(std::size_t i) const {
    const std::size_t line = text.rfind('\n', elements[i].begin);
    const std::size_t start = line == std::string::npos ? 0 : line + 1;
    const std::string lead = text.substr(start, elements[i].begin - start);
    return lead.find_first_not_of(" \t") == std::string::npos ? lead : std::string();
  }
};

/// Edits that give the joint's child `element` these attribute values.
void set_attributes(const UrdfText& u, const std::string& joint, std::string_view element,
                    const std::vector<std::pair<std::string_view, std::string>>& values, std::vector<Edit>& edits) {
  const std::size_t j = u.joints.at(joint);
  const std::optional<std::size_t> child = detail::child_element(u.elements, j, element);
  if (!child) {
    std::string tag = fmt::format("<{}", element);
    for (const auto& [name, value] : values) tag += fmt::format(" {}=\"{}\"", name, value);
    edits.push_back({u.elements[j].tag_end, u.elements[j].tag_end, fmt::format("\n{}  {}/>", u.indent(j), tag)});
    return;
  }
  const XmlElement& e = u.elements[*child];
  for (const auto& [name, value] : values) {
    if (const detail::XmlAttribute* a = e.attribute(name)) {
      edits.push_back({a->value_begin, a->value_end, value});
    } else {
      const std::size_t at = e.attributes.empty() ? e.begin + 1 + e.name.size() : e.attributes.back().value_end + 1;
      edits.push_back({at, at, fmt::format(" {}=\"{}\"", name, value)});
    }
  }
}

void set_origin(const UrdfText& u, const std::string& joint, const SE3& origin, std::vector<Edit>& edits) {
  set_attributes(u, joint, "origin",
                 {{"xyz", detail::xyz_text(origin.p)}, {"rpy", detail::xyz_text(detail::rpy(origin.R))}}, edits);
}

std::string apply(const std::string& text, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.begin > b.begin; });
  std::string out = text;
  for (const Edit& e : edits) out.replace(e.begin, e.end - e.begin, e.text);
  return out;
}

std::string joint_list(const std::vector<UrdfJointName>& joints) {
  std::vector<std::string> names;
  for (const UrdfJointName& j : joints) names.push_back(j.joint);
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string_view type_name(JointType type) { return type == JointType::revolute ? "revolute" : "prismatic"; }

/// The URDF's chain must be the model's: the same movable joints, links and types.
void check_same_chain(const Model& model, const UrdfModel& robot, const std::string& source) {
  const std::vector<UrdfJointName>& want = model.urdf->joints;
  const std::vector<UrdfJointName>& have = robot.model.urdf->joints;
  const auto differs = [&] {
    throw_input_error(source, 0, "",
                      "the chain from '{}' to '{}' has the movable joints {}; the calibrated model has {}: is this the "
                      "URDF the model was calibrated from?",
                      model.urdf->base_link, model.urdf->tip_link, joint_list(have), joint_list(want));
  };
  if (want.size() != have.size()) differs();
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (want[i].joint != have[i].joint || want[i].link != have[i].link) differs();
    if (model.joints[i].type != robot.model.joints[i].type)
      throw_input_error(source, 0, "", "joint '{}' is {} here and {} in the calibrated model", want[i].joint,
                        type_name(robot.model.joints[i].type), type_name(model.joints[i].type));
  }
}

std::string unused_name(const std::map<std::string, std::size_t>& taken, const std::string& wanted) {
  std::string name = wanted;
  for (int k = 2; taken.count(name); ++k) name = fmt::format("{}{}", wanted, k);
  return name;
}

/// A fixed link for {T} under the tip, before </robot>.
Edit tool_link_edit(const UrdfText& u, const std::string& tip, const std::string& link, const SE3& origin) {
  const std::string in = u.joints.empty() ? std::string("  ") : u.indent(u.joints.begin()->second);
  const std::string joint = unused_name(u.joints, link + "_joint");
  const std::size_t at = u.text.rfind("</", u.elements[u.robot].end);
  return {
      at, at,
      fmt::format("{0}<!-- added by poecal: the calibrated tool frame -->\n{0}<link name=\"{1}\"/>\n"
                  "{0}<joint name=\"{2}\" type=\"fixed\">\n{0}  <parent link=\"{3}\"/>\n{0}  <child link=\"{1}\"/>\n"
                  "{0}  <origin xyz=\"{4}\" rpy=\"{5}\"/>\n{0}</joint>\n",
                  in, link, joint, tip, detail::xyz_text(origin.p), detail::xyz_text(detail::rpy(origin.R)))};
}

bool is_identity(const SE3& g) { return g.p.norm() < kSameFrame && (g.R - Mat3::Identity()).norm() < kSameFrame; }

/// The difference of two transforms: the larger of the translation (m) and the rotation angle (rad).
double difference(const SE3& a, const SE3& b) {
  const SE3 d = a.inverse() * b;
  return std::max(d.p.norm(), Eigen::AngleAxisd(d.R).angle());
}

}  // namespace

UrdfUpdate update_urdf(const Model& m, const std::string& urdf, const std::string& source) {
  if (!m.urdf)
    throw_input_error(source, 0, "",
                      "the model was not read from a URDF (it has no link and joint names): calibrate with --robot "
                      "ROBOT.urdf to write the calibration into it");
  const UrdfText u(urdf, source);
  for (const std::string& link : {m.urdf->base_link, m.urdf->tip_link})
    if (!u.links.count(link))
      throw_input_error(source, 0, "", "no link '{}', which the calibrated model's chain {} starts or ends at", link,
                        m.urdf->base_link + " -> " + m.urdf->tip_link);
  const UrdfModel robot = parse_urdf(urdf, source, {m.urdf->base_link, m.urdf->tip_link, {}, true});
  check_same_chain(m, robot, source);
  for (const UrdfChainJoint& c : robot.chain)
    if (!u.joints.count(c.name))
      throw_input_error(source, 0, "",
                        "joint '{}' is not spelled as a <joint name=\"{}\"> of <robot>: write its name "
                        "plainly",
                        c.name, c.name);

  UrdfUpdate out;
  out.base_link = m.urdf->base_link;
  out.tip_link = m.urdf->tip_link;
  std::vector<Edit> edits;
  SE3 calibrated, nominal;  // the last movable joint's link frame, and the URDF's; {S} before the first
  std::size_t i = 0;
  for (const UrdfChainJoint& c : robot.chain) {
    if (!c.movable) continue;
    const detail::JointFrame g = detail::calibrated_link_frame(m.joints[i++], robot.links.at(c.child_link).frame);
    const SE3 between = nominal.inverse() * robot.links.at(c.parent_link).frame;  // the fixed joints, kept
    const SE3 origin = (calibrated * between).inverse() * g.frame;
    set_origin(u, c.name, origin, edits);
    if (const double change = difference(c.origin, origin); change > out.largest_change)
      out.largest_change = change, out.largest_change_joint = c.name;
    set_attributes(u, c.name, "axis", {{"xyz", detail::xyz_text(g.axis)}}, edits);
    out.changed_joints.push_back(c.name);
    calibrated = g.frame;
    nominal = robot.links.at(c.child_link).frame;
  }
  const UrdfChainJoint& last = robot.chain.back();
  if (!last.movable) {
    const SE3 between = nominal.inverse() * robot.links.at(last.parent_link).frame;
    set_origin(u, last.name, (calibrated * between).inverse() * m.home, edits);
    out.changed_joints.push_back(last.name);
  } else if (const SE3 tool = calibrated.inverse() * m.home; !is_identity(tool)) {
    out.tool_link = unused_name(u.links, m.urdf->tip_link + "_tool");
    out.tip_link = out.tool_link;
    edits.push_back(tool_link_edit(u, m.urdf->tip_link, out.tool_link, tool));
  }
  out.text = apply(urdf, std::move(edits));
  return out;
}

UrdfUpdateCheck check_urdf_update(const Model& m, const std::string& original, const UrdfUpdate& update,
                                  const std::string& out, int configurations) {
  const UrdfOptions any_meshes{m.urdf->base_link, m.urdf->tip_link, {}, true};
  const UrdfModel before = parse_urdf(original, out, any_meshes);
  const UrdfModel after = parse_urdf(update.text, out, {update.base_link, update.tip_link, {}, true});
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(fmt::format("{}: the URDF written {} (a bug: please report it)", out, what));
  };
  std::set<std::string> want, have;
  for (const auto& [name, link] : before.links) want.insert(name + " <- " + link.parent_joint);
  for (const auto& [name, link] : after.links) have.insert(name + " <- " + link.parent_joint);
  if (!update.tool_link.empty() && !after.links.count(update.tool_link)) fail("has no tool link");
  if (!update.tool_link.empty()) want.insert(update.tool_link + " <- " + after.links.at(update.tool_link).parent_joint);
  if (want != have) fail("does not have the original's links and joints");

  double size = std::max(1.0, m.home.p.norm());
  for (const UrdfModel* u : {&before, &after})
    for (const auto& [name, link] : u->links) size = std::max(size, link.frame.p.norm());
  UrdfUpdateCheck check;
  const std::set<std::string> changed(update.changed_joints.begin(), update.changed_joints.end());
  for (const auto& [name, link] : before.links) {
    if (link.parent_joint.empty() || changed.count(link.parent_joint)) continue;
    const UrdfLink& later = after.links.at(name);
    check.off_chain =
        std::max(check.off_chain, difference(before.links.at(link.parent_link).frame.inverse() * link.frame,
                                             after.links.at(later.parent_link).frame.inverse() * later.frame));
    ++check.kept_joints;
  }
  if (check.off_chain > kKeptTolerance * size) fail(fmt::format("moved a joint it kept by {:.3g}", check.off_chain));
  check.chain = compare_models(m, after.model, configurations, 1);
  if (check.chain.position > kChainTolerance * size || check.chain.orientation > kChainTolerance)
    fail(fmt::format("differs from the calibrated model by {:.3g} m, {:.3g} rad", check.chain.position,
                     check.chain.orientation));
  return check;
}

}  // namespace poecal
