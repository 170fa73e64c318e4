// Fuzz target: UR kinematics files (parse_ur_kinematics). Bad input must be an
// InputError; accepted origins must be finite rigid transforms that the
// writer's format reads back to the same values.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/ur_kinematics.hpp"

#include <string>

namespace {
/// rpy -> rotation -> rpy moves the last digits.
constexpr double kRounding = 1e-9;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using poecal::fuzz::require;
  std::array<poecal::SE3, 6> origins;
  try {
    origins = poecal::parse_ur_kinematics(std::string(poecal::fuzz::as_text(data, size)), "fuzz.yaml");
  } catch (const poecal::InputError&) {
    return 0;
  }
  poecal::UrKinematics k;
  for (std::size_t i = 0; i < origins.size(); ++i) {
    const poecal::SE3& g = origins[i];
    require(g.R.allFinite() && g.p.allFinite(), "non-finite origin");
    require((g.R.transpose() * g.R - poecal::Mat3::Identity()).norm() < kRounding, "origin is not a rotation");
    k.origins[i] = g;
  }
  const std::array<poecal::SE3, 6> again =
      poecal::parse_ur_kinematics(poecal::ur_kinematics_yaml(k, "fuzz"), "again.yaml");  // must not throw
  for (std::size_t i = 0; i < origins.size(); ++i)
    require((again[i].R - origins[i].R).norm() < kRounding &&
                (again[i].p - origins[i].p).norm() <= kRounding * (1 + origins[i].p.norm()),
            "write and read back changed an origin");
  return 0;
}
