// Levenberg-Marquardt damping (docs/method.md, Identification): a step that would
// raise the cost is damped until it does not, for every method.
#include "poecal/core/error.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

namespace poecal {
namespace {

using test::builtin;

/// ur5 with kinematic errors of 0.1 m and 0.3 rad: so far from the nominal
/// that the first Gauss-Newton steps overshoot.
struct FarScenario {
  Model nominal = builtin("ur5");
  MeasurementSet calibration, verification;
  FarScenario() {
    Random rng(7);
    const Model actual = perturbed_robot(nominal, 77, {0.1, 0.3});
    calibration =
        simulate_measurements(actual, random_joints(nominal, 50, rng), MeasurementKind::pose, {}, rng, "cal.csv");
    verification =
        simulate_measurements(actual, random_joints(nominal, 20, rng), MeasurementKind::pose, {}, rng, "ver.csv");
  }
};

class Damping : public ::testing::TestWithParam<Method> {};

TEST_P(Damping, RescuesWhatGaussNewtonCannotDo) {
  const FarScenario s;
  IdentificationOptions options;
  options.method = GetParam();
  options.max_iterations = 50;
  options.damping = false;
  // Plain Gauss-Newton: its first steps raise the cost, or leave the model's domain.
  bool rose = false;
  try {
    const IdentificationResult gn = identify(MinimalModel(s.nominal), s.calibration, options);
    for (std::size_t k = 1; k < gn.iterations.size(); ++k) rose |= gn.iterations[k].cost > gn.iterations[k - 1].cost;
  } catch (const NotIdentifiableError&) {
    rose = true;
  }
  // The POE methods all fail undamped here; of the baselines only DH's
  // basic solutions do (cm2, cm3, cm4 converge undamped from this start).
  if (!is_baseline(GetParam()) || GetParam() == Method::dh) {
    EXPECT_TRUE(rose);
  }

  options.damping = true;
  const CalibrationResult r = calibrate(s.nominal, s.calibration, &s.verification, options);
  const auto& it = r.identification.iterations;
  EXPECT_TRUE(r.identification.converged) << stop_reason_name(r.identification.stop_reason);
  EXPECT_LT(r.verification->after_stats.position.max, 1e-9);
  // TIM's and the baselines' cost is one fixed sum of squares: it never rises.
  // (ML re-weights and MIM alternates two costs, so their records need not fall.)
  if (GetParam() == Method::tim || is_baseline(GetParam())) {
    for (std::size_t k = 1; k < it.size(); ++k) EXPECT_LE(it[k].cost, it[k - 1].cost) << "iteration " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Damping, ::testing::ValuesIn(all_methods()),
                         [](const ::testing::TestParamInfo<Method>& info) {
                           return std::string(method_name(info.param));
                         });

}  // namespace
}  // namespace poecal
