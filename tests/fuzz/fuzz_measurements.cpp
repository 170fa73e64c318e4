// Fuzz target: measurement CSV files of every kind (pose, smr3, point, points), header
// included, as instruments write them (columns in any order, unit suffixes,
// quotes, comments). The first byte picks the read options (units, strict
// columns, a prismatic joint). Bad input must be an InputError; accepted input
// a consistent set of finite values.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_csv.hpp"

#include <sstream>
#include <string>

namespace {

void check_set(const poecal::MeasurementSet& set) {
  using poecal::fuzz::require;
  require(set.size() > 0, "no poses accepted");
  require(static_cast<std::size_t>(set.joints.cols()) == set.size(), "joint columns != poses");
  require(set.lines.size() == set.size(), "line numbers != poses");
  require(set.kind != poecal::MeasurementKind::smr3 || set.smr.size() == set.size(), "SMR points != poses");
  require(set.kind != poecal::MeasurementKind::points ||
              (set.points_per_pose >= 3 && set.points.size() == set.points_per_pose * set.size()),
          "body points != k x poses");
  for (const poecal::Vec3& p : set.points) require(p.allFinite(), "non-finite body point");
  require(set.joints.allFinite(), "non-finite joint value");
  for (const poecal::SE3& g : set.poses) {
    require(g.p.allFinite() && g.R.allFinite(), "non-finite pose");
    require((g.R.transpose() * g.R - poecal::Mat3::Identity()).norm() < 1e-9, "rotation not orthonormal");
  }
}

/// Bits 0-1 the length unit, 2 the angle unit, 3 strict columns, 4 joint 3
/// prismatic (of six joints; with bit 4 clear the model is not known).
poecal::ReadOptions read_options(std::uint8_t byte) {
  poecal::ReadOptions o;
  o.length_unit = static_cast<poecal::LengthUnit>(byte & 3u);
  o.angle_unit = (byte & 4u) ? poecal::AngleUnit::deg : poecal::AngleUnit::rad;
  o.strict_columns = (byte & 8u) != 0;
  if (byte & 16u) {
    o.joint_types.assign(6, poecal::JointType::revolute);
    o.joint_types[2] = poecal::JointType::prismatic;
  }
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::istringstream in{std::string(poecal::fuzz::as_text(data + 1, size - 1))};
  try {
    check_set(poecal::parse_measurements(in, "fuzz.csv", read_options(data[0])));
  } catch (const poecal::InputError&) {
  }
  return 0;
}
