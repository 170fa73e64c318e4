// Fuzz target: URDF chain extraction and mesh resolution (parse_urdf, not
// urdfdom itself). The input is three option bytes, an optional newline, then
// the XML: byte 0 picks --base-link and byte 1 --tip-link (modulo 8: 0 none,
// 1-6 the input's n-th <link name>, 7 a link that does not exist), byte 2
// (modulo 4) adds --allow-any-path (bit 0) and a package path (bit 1). Bad
// input must be an InputError; an accepted model must be finite, within the
// joint bound, and, without --allow-any-path, name only meshes inside the
// folders the reader may read. Every mesh it can find lies in a temporary
// folder made once per process (a package path, packages above the URDF, and
// a folder outside both that "../", absolute paths and a symbolic link lead to).
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/urdf_model.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using poecal::fuzz::require;

constexpr std::size_t kOptionBytes = 3;
constexpr std::size_t kChoices = 8;
constexpr std::size_t kMaxNames = 6;
/// A normalized axis is a unit vector to a few ulps.
constexpr double kUnit = 1e-12;

/// tmp/pkgs (the package path: alpha, and beta by its package.xml),
/// tmp/ws/robot_description/urdf (the URDF's folder, in a ROS package),
/// tmp/ws/bare (a folder above the URDF that is no ROS package),
/// tmp/outside (reachable only by escaping), urdf/escape -> tmp/outside.
struct Tree {
  fs::path root, pkgs, package, urdf_dir, source;

  Tree() {
    root = fs::temp_directory_path() / ("poecal-fuzz-urdf-" + std::to_string(::getpid()));
    pkgs = root / "pkgs";
    package = root / "ws/robot_description";
    urdf_dir = package / "urdf";
    source = urdf_dir / "fuzz.urdf";
    fs::remove_all(root);
    for (const char* mesh : {"pkgs/alpha/meshes/a.stl", "pkgs/beta_src/b.dae", "ws/robot_description/meshes/r.stl",
                             "ws/robot_description/urdf/u.stl", "ws/bare/x.stl", "outside/secret.stl"})
      touch(root / mesh, "solid x\nendsolid x\n");
    touch(pkgs / "beta_src/package.xml", "<package><name>beta</name></package>");
    touch(package / "package.xml", "<package><name>robot_description</name></package>");
    fs::create_directory_symlink(root / "outside", urdf_dir / "escape");
    std::atexit([] { fs::remove_all(tree().root); });
  }

  static void touch(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }

  static const Tree& tree();
};

const Tree& Tree::tree() {
  static const Tree t;
  return t;
}

/// The values of name="..." in <link ...> tags, in order (at most kMaxNames).
std::vector<std::string> link_names(const std::string& xml) {
  std::vector<std::string> names;
  for (std::size_t at = xml.find("<link"); at != std::string::npos && names.size() < kMaxNames;
       at = xml.find("<link", at + 1)) {
    const std::size_t end = xml.find('>', at), name = xml.find("name=", at);
    if (name == std::string::npos || name > end || name + 6 > xml.size()) continue;
    const char quote = xml[name + 5];
    const std::size_t close = xml.find(quote, name + 6);
    if (close != std::string::npos) names.push_back(xml.substr(name + 6, close - name - 6));
  }
  return names;
}

std::string link_option(std::uint8_t byte, const std::vector<std::string>& names) {
  const std::size_t choice = byte % kChoices;
  if (choice == 0) return {};
  if (choice == kChoices - 1 || names.empty()) return "no_such_link";
  return names[(choice - 1) % names.size()];
}

bool is_within(const fs::path& file, const fs::path& dir) {
  const fs::path real = fs::weakly_canonical(file), top = fs::weakly_canonical(dir);
  const auto [d, f] = std::mismatch(top.begin(), top.end(), real.begin(), real.end());
  return d == top.end();
}

void check_model(const poecal::UrdfModel& m, const poecal::UrdfOptions& options, const Tree& t) {
  const poecal::Model& model = m.model;
  require(model.dof() >= 1 && model.dof() <= poecal::kMaxUrdfChainJoints, "joint count out of bounds");
  require(model.home.R.allFinite() && model.home.p.allFinite(), "non-finite home pose");
  for (const poecal::Joint& j : model.joints) {
    require(j.twist.allFinite(), "non-finite joint twist");
    const bool prismatic = j.type == poecal::JointType::prismatic;
    require(std::abs((prismatic ? j.twist.tail<3>() : j.twist.head<3>()).norm() - 1) < kUnit,
            "joint axis not a unit vector");
    require(j.limits.lower <= j.limits.upper, "joint limits reversed");
  }
  for (const poecal::LinkVisual& v : model.visuals) {
    require(v.link >= 0 && v.link <= model.dof(), "visual on a link out of range");
    require(v.origin.R.allFinite() && v.origin.p.allFinite() && v.scale.allFinite(), "non-finite visual");
    if (v.shape != poecal::VisualShape::mesh) {  // a box, cylinder or sphere: a positive size, no file
      require(v.mesh.empty() && v.size.allFinite() && v.size.x() > 0, "primitive without a positive size");
      continue;
    }
    require(fs::is_regular_file(v.mesh), "visual names a file that does not exist");
    if (options.allow_any_path) continue;
    const bool in_package_path = !options.package_path.empty() && is_within(v.mesh, t.pkgs);
    require(in_package_path || is_within(v.mesh, t.urdf_dir) || is_within(v.mesh, t.package),
            "mesh outside the package path, the URDF's folder and its package");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Tree& t = Tree::tree();
  if (size < kOptionBytes) return 0;
  std::string xml(poecal::fuzz::as_text(data + kOptionBytes, size - kOptionBytes));
  if (!xml.empty() && xml.front() == '\n') xml.erase(0, 1);
  const std::vector<std::string> names = link_names(xml);
  poecal::UrdfOptions options{link_option(data[0], names), link_option(data[1], names), {}};
  options.allow_any_path = (data[2] & 1) != 0;
  if ((data[2] & 2) != 0) options.package_path = {t.pkgs.string(), (t.pkgs / "beta_src").string()};
  poecal::UrdfModel m;
  try {
    m = poecal::parse_urdf(xml, t.source.string(), options);
  } catch (const poecal::InputError&) {
    return 0;
  }
  check_model(m, options, t);
  return 0;
}
