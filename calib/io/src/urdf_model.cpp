#include "poecal/io/urdf_model.hpp"

#include "poecal/core/error.hpp"
#include "urdf_joint_graph.hpp"
#include "urdf_meshes.hpp"
#include "urdf_parse.hpp"
#include "urdf_visuals.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace poecal {

namespace {

using LinkPtr = urdf::LinkConstSharedPtr;
using JointPtr = urdf::JointConstSharedPtr;

SE3 to_se3(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return {Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(),
          Vec3(pose.position.x, pose.position.y, pose.position.z)};
}

bool is_movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

std::string_view joint_type_name(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

/// Links from `link` up to the root, `link` first.
std::vector<LinkPtr> ancestors(const LinkPtr& link) {
  std::vector<LinkPtr> up{link};
  while (up.back()->getParent()) up.push_back(up.back()->getParent());
  return up;
}

/// The most link names an error message lists.
constexpr std::size_t kListedLinks = 20;

LinkPtr find_link(const urdf::ModelInterface& urdf, const std::string& name, std::string_view option,
                  const std::string& source) {
  if (LinkPtr link = urdf.getLink(name)) return link;
  std::vector<std::string> names;
  for (const auto& [n, l] : urdf.links_) {
    if (names.size() == kListedLinks) {
      names.push_back(fmt::format("... ({} links)", urdf.links_.size()));
      break;
    }
    names.push_back(n);
  }
  throw_input_error(source, 0, "", "{} '{}': no such link; the links are {}", option, name, fmt::join(names, ", "));
}

/// urdfdom's links own their children: releasing the model frees a chain link
/// by link through nested destructors, as deep as the chain is long. Cutting
/// the child lists first lets the link map free each link on its own.
class ReleasedLinks {
 public:
  explicit ReleasedLinks(urdf::ModelInterface& urdf) : urdf_(urdf) {}
  ~ReleasedLinks() {
    for (auto& [name, link] : urdf_.links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
  ReleasedLinks(const ReleasedLinks&) = delete;
  ReleasedLinks& operator=(const ReleasedLinks&) = delete;

 private:
  urdf::ModelInterface& urdf_;
};

/// Each child under the joint that names it: urdfdom accepts a link that is
/// the child of two joints (loops are refused before, check_joint_graph).
void check_tree(const urdf::ModelInterface& urdf, const std::string& source) {
  std::set<const urdf::Link*> seen{urdf.getRoot().get()};
  std::vector<LinkPtr> todo{urdf.getRoot()};
  while (!todo.empty()) {
    const LinkPtr link = todo.back();
    todo.pop_back();
    for (const auto& child : link->child_links) {
      if (child->getParent() != link || !seen.insert(child.get()).second)
        throw_input_error(source, 0, "", "link '{}' is the child of more than one joint", child->name);
      todo.push_back(child);
    }
  }
}

/// The end of the longest chain below `base` (ties: the first name in order):
/// one walk down the tree, so that a long chain costs its length, not its square.
LinkPtr default_tip(const urdf::ModelInterface& urdf, const LinkPtr& base) {
  std::map<std::string, std::pair<int, int>> depth{{base->name, {0, 0}}};  // of the links below base
  std::vector<LinkPtr> todo{base};
  while (!todo.empty()) {
    const LinkPtr link = todo.back();
    todo.pop_back();
    for (const auto& child : link->child_links) {
      const auto [movable, all] = depth.at(link->name);
      depth[child->name] = {movable + (is_movable(*child->parent_joint) ? 1 : 0), all + 1};
      todo.push_back(child);
    }
  }
  LinkPtr best = base;
  std::pair<int, int> best_depth{-1, -1};
  for (const auto& [name, d] : depth) {
    const LinkPtr link = urdf.getLink(name);
    if (link->child_links.empty() && d > best_depth) best = link, best_depth = d;
  }
  return best;
}

struct Chain {
  LinkPtr base, tip, top;      // top: the lowest common ancestor
  std::vector<JointPtr> up;    // base -> top, all fixed
  std::vector<JointPtr> down;  // top -> tip
};

Chain find_chain(const urdf::ModelInterface& urdf, const UrdfOptions& options, const std::string& source) {
  Chain c;
  c.base = options.base_link.empty() ? urdf.getRoot() : find_link(urdf, options.base_link, "--base-link", source);
  c.tip = options.tip_link.empty() ? default_tip(urdf, c.base)
                                   : find_link(urdf, options.tip_link, "--tip-link", source);
  const std::vector<LinkPtr> base_up = ancestors(c.base), tip_up = ancestors(c.tip);
  const std::set<LinkPtr> base_set(base_up.begin(), base_up.end());
  c.top = *std::find_if(tip_up.begin(), tip_up.end(), [&](const LinkPtr& l) { return base_set.count(l) > 0; });
  for (LinkPtr l = c.base; l != c.top; l = l->getParent()) {
    if (l->parent_joint->type != urdf::Joint::FIXED)
      throw_input_error(source, 0, "",
                        "links '{}' and '{}' are on different branches: the way between them goes up through the {} "
                        "joint '{}'; give a --base-link above --tip-link",
                        c.base->name, c.tip->name, joint_type_name(*l->parent_joint), l->parent_joint->name);
    c.up.push_back(l->parent_joint);
  }
  for (LinkPtr l = c.tip; l != c.top; l = l->getParent()) c.down.push_back(l->parent_joint);
  std::reverse(c.down.begin(), c.down.end());
  return c;
}

void check_chain_joint(const urdf::Joint& j, const std::string& source) {
  if (j.type == urdf::Joint::FIXED || is_movable(j)) {
    if (j.mimic)
      throw_input_error(source, 0, "", "joint '{}' mimics joint '{}': mimic joints in the chain are not supported",
                        j.name, j.mimic->joint_name);
    return;
  }
  throw_input_error(source, 0, "",
                    "joint '{}' is {}: the chain may hold revolute, continuous, prismatic and fixed joints only",
                    j.name, joint_type_name(j));
}

Joint poe_joint(const urdf::Joint& j, const SE3& frame, const std::string& source) {
  const Vec3 given(j.axis.x, j.axis.y, j.axis.z);
  // stable: the norm of (1e200, 1e200, 0) overflows, and dividing by it gave a zero axis
  if (!(given.stableNorm() > 0.5))
    throw_input_error(source, 0, "", "joint '{}': axis ({}, {}, {}) is not a unit vector", j.name, given.x(), given.y(),
                      given.z());
  const Vec3 axis = given.stableNormalized();
  const JointType type = j.type == urdf::Joint::PRISMATIC ? JointType::prismatic : JointType::revolute;
  JointLimits limits = default_limits(type);
  if (j.type != urdf::Joint::CONTINUOUS && j.limits && j.limits->upper > j.limits->lower)
    limits = {j.limits->lower, j.limits->upper};
  const Vec3 w = frame.R * axis;
  Joint joint = type == JointType::revolute ? revolute_joint(w, frame.p, limits) : prismatic_joint(w, limits);
  if (!joint.twist.allFinite())
    throw_input_error(source, 0, "", "joint '{}': origin too large: its screw axis is not finite", j.name);
  return joint;
}

struct LinkPlacement {
  SE3 pose;             // in the root frame with every joint at zero
  SE3 shown;            // in the root frame, the joints off the chain at their values
  int moving_with = 0;  // 1 + the last chain joint above the link (0: the base)
  std::string parent_link, parent_joint;
};

/// The value of each movable joint off the chain: given, its mimic leader's
/// (multiplier * leader + offset, a leader in the chain counting as zero), or 0.
class OffChainValues {
 public:
  OffChainValues(const urdf::ModelInterface& urdf, const std::set<std::string>& chain,
                 const std::map<std::string, double>& given, const std::string& source)
      : urdf_(urdf), chain_(chain), given_(given) {
    for (const auto& [name, value] : given) {
      const JointPtr j = urdf.getJoint(name);
      if (!j) throw_input_error(source, 0, "", "--joint {}: no such joint", name);
      if (!is_movable(*j))
        throw_input_error(source, 0, "", "--joint {}: a {} joint cannot move", name, joint_type_name(*j));
      if (chain.count(name))
        throw_input_error(source, 0, "", "--joint {}: a joint of the chain; its values come from --joints or the data",
                          name);
      if (j->mimic)
        throw_input_error(source, 0, "", "--joint {}: mimics joint '{}'; give that joint's value", name,
                          j->mimic->joint_name);
      if (!std::isfinite(value))
        throw_input_error(source, 0, "", "--joint {}: the value {} is not finite", name, value);
    }
  }

  double value(const urdf::Joint& j) const {
    const urdf::Joint* at = &j;
    double multiplier = 1, offset = 0;
    // a mimic of a mimic follows the first; a loop of them (which urdfdom accepts) stops at zero
    for (std::size_t step = 0; at->mimic && step <= urdf_.joints_.size(); ++step) {
      offset += multiplier * at->mimic->offset;
      multiplier *= at->mimic->multiplier;
      const JointPtr leader = urdf_.getJoint(at->mimic->joint_name);
      if (!leader || chain_.count(leader->name)) return offset;
      at = leader.get();
    }
    if (at->mimic) return offset;
    const auto it = given_.find(at->name);
    return offset + multiplier * (it == given_.end() ? 0.0 : it->second);
  }

 private:
  const urdf::ModelInterface& urdf_;
  const std::set<std::string>& chain_;
  const std::map<std::string, double>& given_;
};

/// The motion of a movable joint at `q` in its own frame (URDF: about or along its axis).
SE3 joint_motion(const urdf::Joint& j, double q) {
  if (q == 0) return SE3::identity();
  const Vec3 axis = Vec3(j.axis.x, j.axis.y, j.axis.z).stableNormalized();
  if (!axis.allFinite()) return SE3::identity();
  if (j.type == urdf::Joint::PRISMATIC) return {Mat3::Identity(), q * axis};
  return {Eigen::AngleAxisd(q, axis).toRotationMatrix(), Vec3::Zero()};
}

/// Every link's placement, in one walk down from the root.
std::map<std::string, LinkPlacement> link_placements(const urdf::ModelInterface& urdf, const Chain& chain,
                                                     const UrdfOptions& options, const std::string& source) {
  std::map<std::string, int> chain_joint_index;
  std::set<std::string> chain_joints;
  for (const JointPtr& j : chain.down) {
    chain_joints.insert(j->name);
    if (is_movable(*j)) chain_joint_index.emplace(j->name, static_cast<int>(chain_joint_index.size()));
  }
  const OffChainValues values(urdf, chain_joints, options.joint_values, source);
  std::map<std::string, LinkPlacement> placed{{urdf.getRoot()->name, {}}};
  std::vector<LinkPtr> todo{urdf.getRoot()};
  while (!todo.empty()) {
    const LinkPtr link = todo.back();
    todo.pop_back();
    const LinkPlacement above = placed.at(link->name);
    for (const auto& child : link->child_links) {
      const urdf::Joint& j = *child->parent_joint;
      const auto it = chain_joint_index.find(j.name);
      const SE3 origin = to_se3(j.parent_to_joint_origin_transform);
      const bool off_chain = is_movable(j) && !chain_joints.count(j.name);
      const SE3 motion = off_chain ? joint_motion(j, values.value(j)) : SE3::identity();
      placed[child->name] = {above.pose * origin, above.shown * origin * motion,
                             it == chain_joint_index.end() ? above.moving_with : it->second + 1, link->name, j.name};
      todo.push_back(child);
    }
  }
  return placed;
}

bool is_finite(const SE3& g) { return g.R.allFinite() && g.p.allFinite(); }

/// Every link's <inertial> mass and centre of mass, carried by the chain link
/// it hangs from (as its visuals are); a mass that is no finite number >= 0 is
/// a warning, and left out.
void add_link_masses(const urdf::ModelInterface& urdf, const std::map<std::string, LinkPlacement>& placed,
                     const SE3& S_from_shown, const std::string& source, UrdfModel& out) {
  for (const auto& [name, p] : placed) {
    const urdf::LinkConstSharedPtr link = urdf.getLink(name);
    if (!link || !link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const urdf::Vector3& c = in.origin.position;
    const Vec3 centre = S_from_shown * (p.shown * Vec3(c.x, c.y, c.z));
    if (!(std::isfinite(in.mass) && in.mass >= 0) || !centre.allFinite()) {
      out.warnings.push_back(fmt::format("{}: link '{}': inertial mass {} is not a finite number >= 0; it is left out",
                                         source, name, in.mass));
      continue;
    }
    if (in.mass > 0) out.model.masses.push_back({p.moving_with, in.mass, centre});
  }
}

/// The URDF's link frames in {S} (every joint at zero), and what is drawn of each link.
void add_links_and_visuals(const urdf::ModelInterface& urdf, const Chain& chain, const UrdfOptions& options,
                           const std::vector<std::string>& skipped, const std::string& source, UrdfModel& out) {
  const std::map<std::string, LinkPlacement> placed = link_placements(urdf, chain, options, source);
  const SE3 S_from_root = placed.at(chain.base->name).pose.inverse();
  std::map<std::string, detail::PlacedLink> shown;
  for (const auto& [name, p] : placed) {
    out.links[name] = {S_from_root * p.pose, p.parent_link, p.parent_joint};
    shown[name] = {p.shown, p.moving_with};
  }
  // what urdfdom left out while reading (a size that is no number): that element is not drawn
  if (!skipped.empty())
    out.warnings.push_back(fmt::format("{}: {}; the element is not drawn", source, fmt::join(skipped, "; ")));
  // a joint moved above the base moves the rest of the robot relative to it, not {S}
  detail::add_link_visuals(urdf, shown, placed.at(chain.base->name).shown.inverse(), options.geometry,
                           MeshSearch(source, options.package_path, options.allow_any_path), out);
  add_link_masses(urdf, placed, placed.at(chain.base->name).shown.inverse(), source, out);
}

}  // namespace

bool is_urdf_path(std::string_view path) {
  if (path.size() < 5) return false;
  std::string ext(path.substr(path.size() - 5));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext == ".urdf";
}

UrdfModel parse_urdf(const std::string& xml, const std::string& source, const UrdfOptions& options) {
  check_joint_graph(xml, source);
  auto [urdf, skipped] = detail::parse_with_messages(xml);
  if (!urdf) throw_input_error(source, 0, "", "cannot read the URDF: {}", detail::messages_text(skipped));
  const ReleasedLinks released(*urdf);
  check_tree(*urdf, source);
  const Chain chain = find_chain(*urdf, options, source);
  UrdfModel out;
  out.model.name = urdf->getName();
  SE3 g;  // frame of the current link in {S} at q = 0
  UrdfNames names{chain.base->name, chain.tip->name, {}};
  const auto check_finite = [&](const urdf::Joint& j) {
    if (!is_finite(g))
      throw_input_error(source, 0, "", "joint '{}': origin too large: the chain's frame is not finite", j.name);
  };
  for (const JointPtr& j : chain.up) {
    g = g * to_se3(j->parent_to_joint_origin_transform).inverse();
    check_finite(*j);
  }
  for (const JointPtr& j : chain.down) {
    check_chain_joint(*j, source);
    g = g * to_se3(j->parent_to_joint_origin_transform);
    check_finite(*j);
    if (!is_movable(*j)) continue;
    if (out.model.dof() == kMaxUrdfChainJoints)
      throw_input_error(source, 0, "", "more than {} movable joints between links '{}' and '{}'", kMaxUrdfChainJoints,
                        chain.base->name, chain.tip->name);
    out.model.joints.push_back(poe_joint(*j, g, source));
    names.joints.push_back({j->name, j->child_link_name, g});
  }
  if (out.model.joints.empty())
    throw_input_error(source, 0, "", "no revolute, continuous or prismatic joint between links '{}' and '{}'",
                      chain.base->name, chain.tip->name);
  out.model.home = g;
  out.model.urdf = std::move(names);
  for (const JointPtr& j : chain.down)
    out.chain.push_back({j->name, j->parent_link_name, j->child_link_name, is_movable(*j),
                         to_se3(j->parent_to_joint_origin_transform)});
  add_links_and_visuals(*urdf, chain, options, skipped, source, out);
  return out;
}

std::string read_urdf_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "", "cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

UrdfModel load_urdf(const std::string& path, const UrdfOptions& options) {
  return parse_urdf(read_urdf_text(path), path, options);
}

std::vector<std::string> split_package_path(std::string_view text) {
  std::vector<std::string> dirs;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t colon = std::min(text.find(':', start), text.size());
    if (colon > start) {
      std::string dir(text.substr(start, colon - start));
      std::error_code ec;
      if (!std::filesystem::is_directory(dir, ec))
        throw InputError(fmt::format("--package-path: '{}' is not a folder", dir));
      dirs.push_back(std::move(dir));
    }
    start = colon + 1;
  }
  return dirs;
}

}  // namespace poecal
