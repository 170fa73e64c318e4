// Shared helpers of the calib tests: seeded random inputs and named tolerances.
#pragma once

#include "poecal/core/error.hpp"
#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace poecal::test {

/// The message of the InputError `f` throws; a test failure if it throws none.
/// Other exceptions pass through, so they fail the test loudly.
template <typename F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Noise-free data must calibrate to this, in m and rad.
inline constexpr double kNoiseFreeError = 1e-9;
// Central differences: check_jacobian and its step and tolerance in
// poecal/core/jacobian_check.hpp.

inline Vec3 random_vec3(Random& rng, double scale) {
  return {rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale)};
}

inline Vec6 random_twist(Random& rng, double angle, double length) {
  Vec6 x;
  x << random_vec3(rng, angle), random_vec3(rng, length);
  return x;
}

inline SE3 random_pose(Random& rng) { return exp_se3(random_twist(rng, 2.0, 1.0)); }

inline Eigen::VectorXd random_joint_vector(const Model& m, Random& rng) {
  Eigen::VectorXd q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    const JointLimits& l = m.joints[static_cast<std::size_t>(i)].limits;
    q[i] = rng.uniform(l.lower, l.upper);
  }
  return q;
}

inline Model builtin(std::string_view name) { return *builtin_robot(name); }

/// |a b^-1| as a 6-vector norm: zero when the poses are equal.
inline double pose_distance(const SE3& a, const SE3& b) { return log_se3(a * b.inverse()).norm(); }

/// An actual robot with its calibration set (with noise) and its noise-free
/// verification set, as in the paper: verification measures the model error itself.
struct Scenario {
  Model actual;
  MeasurementSet calibration, verification;
};

inline Scenario simulate(const Model& nominal, MeasurementKind kind, const NoiseModel& noise, std::uint64_t seed,
                         int calibration_poses = 50, int verification_poses = 20) {
  Random rng(seed);
  Scenario s{perturbed_robot(nominal, seed + 1000), {}, {}};
  s.calibration =
      simulate_measurements(s.actual, random_joints(nominal, calibration_poses, rng), kind, noise, rng, "cal.csv");
  s.verification =
      simulate_measurements(s.actual, random_joints(nominal, verification_poses, rng), kind, {}, rng, "ver.csv");
  return s;
}

/// A noise-free calibration case: robot, data kind, method.
using NoiseFreeCase = std::tuple<std::string, MeasurementKind, Method>;

inline std::string noise_free_name(const ::testing::TestParamInfo<NoiseFreeCase>& info) {
  return fmt::format("{}_{}_{}", std::get<0>(info.param), kind_name(std::get<1>(info.param)),
                     method_name(std::get<2>(info.param)));
}

/// The case calibrated on 50 noise-free poses and verified on 20.
inline CalibrationResult calibrate_noise_free(const NoiseFreeCase& c) {
  const auto& [robot, kind, method] = c;
  const Model nominal = builtin(robot);
  const Scenario s = simulate(nominal, kind, {}, 42);
  IdentificationOptions options;
  options.method = method;
  return calibrate(nominal, s.calibration, &s.verification, options);
}

}  // namespace poecal::test
