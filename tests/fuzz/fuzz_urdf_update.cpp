// Fuzz target: writing a calibration into a URDF (update_urdf: the XML scan
// and the attribute edits). The input is the URDF; the model is one fixed
// calibrated three-joint arm (base -> tool through j1, j2, j3). Bad input must
// be an InputError; an update that is accepted must pass check_urdf_update:
// urdfdom reads it back with the same links and joints, the chain equal to the
// model, every other joint unchanged.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/io/urdf_update.hpp"

#include <stdexcept>
#include <string>

namespace {

constexpr const char* kArm = R"(<robot name="arm"><link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
<link name="tool"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
<limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/></joint>
<joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
<limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
<joint name="t" type="fixed"><parent link="l3"/><child link="tool"/><origin xyz="0 0 0.1"/></joint></robot>
)";

const poecal::Model& calibrated() {
  static const poecal::Model model = [] {
    const poecal::Model nominal = poecal::parse_urdf(kArm, "arm.urdf", {"base", "tool", {}, true}).model;
    poecal::Model m = poecal::perturbed_robot(nominal, 1, {2e-3, 2e-3});
    m.urdf = nominal.urdf;
    return m;
  }();
  return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string urdf(poecal::fuzz::as_text(data, size));
  poecal::UrdfUpdate update;
  try {
    update = poecal::update_urdf(calibrated(), urdf, "fuzz.urdf");
  } catch (const poecal::InputError&) {
    return 0;
  }
  try {
    poecal::check_urdf_update(calibrated(), urdf, update, "written.urdf", 20);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    poecal::fuzz::require(false, "an accepted update does not read back as the model");
  }
  return 0;
}
