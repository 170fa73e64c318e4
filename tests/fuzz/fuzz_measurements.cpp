// Fuzz target: measurement CSV files of every kind (pose, smr3, point, points), header
// included. Bad input must be an InputError; accepted input a consistent set of
// finite values.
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(poecal::fuzz::as_text(data, size))};
  try {
    check_set(poecal::parse_measurements(in, "fuzz.csv"));
  } catch (const poecal::InputError&) {
  }
  return 0;
}
