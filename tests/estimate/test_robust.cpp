// The robust estimator (docs/method.md, Identification): Huber IRLS on
// top of ML, against gross measurement errors.
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/result_record.hpp"

#include "robust_weights.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>

namespace poecal {
namespace {

using test::builtin;
using test::Scenario;
using test::simulate;

/// P(chi^2_d <= x) for odd d, in closed form: 2 Phi(sqrt x) - 1 - 2 phi(sqrt x) sum_k x^(k-1/2) / (2k-1)!!.
double chi_square_cdf_odd(double x, int d) {
  const double s = std::sqrt(x);
  const double phi = std::exp(-x / 2) / std::sqrt(2 * std::numbers::pi);
  double sum = 0, term = s;
  for (int k = 1; k <= (d - 1) / 2; ++k) {
    sum += term;
    term *= x / (2 * k + 1);
  }
  return std::erf(s / std::sqrt(2.0)) - 2 * phi * sum;
}

TEST(RobustWeights, ChiSquareMediansHalveTheDistribution) {
  for (int d : {1, 3, 9}) EXPECT_NEAR(chi_square_cdf_odd(detail::chi_square_median(d), d), 0.5, 1e-14) << d;
  EXPECT_NEAR(detail::chi_square_median(1), std::pow(0.6744897501960817, 2), 1e-15);  // MAD's 0.6745
}

TEST(RobustWeights, MediansOfOddAndEvenCountsAreTheSortedMiddle) {
  std::vector<double> odd{5, 1, 4, 2, 3};
  EXPECT_EQ(detail::median_in_place(odd), 3);
  std::vector<double> even{8, 1, 6, 2};  // sorted 1 2 6 8
  EXPECT_EQ(detail::median_in_place(even), 4);
  std::vector<double> one{7};
  EXPECT_EQ(detail::median_in_place(one), 7);
}

/// The asymptotic efficiency at the normal distribution of the location
/// estimate with radial Huber weights min(1, c/r) on d-dimensional blocks,
/// r ~ chi_d: (E[psi'])^2 / E[psi^2] per dimension, by Simpson's rule.
double radial_huber_efficiency(double c, int d) {
  const auto density = [d](double r) {
    return r == 0 ? (d == 1 ? std::sqrt(2 / std::numbers::pi) : 0.0)
                  : std::exp((d - 1) * std::log(r) - r * r / 2 - (d / 2.0 - 1) * std::log(2.0) - std::lgamma(d / 2.0));
  };
  double slope = 0, square = 0;  // E[d psi_i / d y_i], E[|psi|^2]
  const auto simpson = [&](double a, double b, bool inside) {
    constexpr int kSteps = 20000;
    const double h = (b - a) / kSteps;
    for (int i = 0; i <= kSteps; ++i) {
      const double r = a + i * h, w = (i == 0 || i == kSteps ? 1 : i % 2 ? 4 : 2) * h / 3 * density(r);
      slope += w * (inside ? 1.0 : (1 - 1.0 / d) * c / r);
      square += w * (inside ? r * r : c * c);
    }
  };
  simpson(0, c, true);
  simpson(c, 16, false);
  return slope * slope / (square / d);
}

TEST(RobustWeights, ThresholdsAre95PercentEfficientAtTheNormal) {
  for (int d : {1, 3, 9}) EXPECT_NEAR(radial_huber_efficiency(detail::huber_threshold(d), d), 0.95, 3e-4) << d;
  EXPECT_EQ(detail::huber_threshold(1), 1.345);  // the usual one
}

TEST(RobustWeights, HuberWeightIsOneInsideAndThresholdOverUBeyond) {
  EXPECT_EQ(detail::huber_weight(0.3, 1.345), 1.0);
  EXPECT_EQ(detail::huber_weight(1.345, 1.345), 1.0);
  EXPECT_DOUBLE_EQ(detail::huber_weight(2.69, 1.345), 0.5);
}

TEST(RobustWeights, ScaleOfGaussianBlocksIgnoresGrossOnes) {
  Random rng(5);
  constexpr double kSigma = 2e-4;
  detail::PerBlock squares(4000);
  for (auto& b : squares) {
    double s = 0;
    for (int r = 0; r < 3; ++r) s += std::pow(rng.normal(kSigma), 2);
    b = {s, 0.0};
  }
  for (std::size_t k = 0; k < squares.size(); k += 20) squares[k][0] = 1.0;  // 5% of 1 m errors
  std::vector<double> scratch;
  const double s = detail::robust_scale(squares, 0, 3, 1.0, 1e-13, scratch);
  // The outliers shift the median by 5% of the distribution: a few percent.
  EXPECT_NEAR(s / kSigma, 1.0, 0.06);
  detail::PerBlock w;
  detail::huber_weights(squares, {3, 0}, {s, 1.0}, w);
  for (std::size_t k = 0; k < squares.size(); k += 20) EXPECT_LT(w[k][0], 1e-3);
  EXPECT_EQ(w[1][1], 1.0);  // no rotation group: weight 1
}

/// Moves the measured position of every `every`-th pose by 5-50 mm in a random
/// direction (seeded); for smr3 data all three points, and the frame rebuilt.
std::set<std::size_t> corrupt(MeasurementSet& data, std::size_t every, Random& rng) {
  std::set<std::size_t> poses;
  for (std::size_t k = every / 2; k < data.size(); k += every) {
    const Vec3 direction = test::random_vec3(rng, 1.0).normalized();
    const Vec3 error = rng.uniform(5e-3, 50e-3) * direction;
    data.poses[k].p += error;
    if (data.kind == MeasurementKind::smr3) {
      for (Vec3& t : data.smr[k]) t += error;
      data.poses[k] = smr_frame(data.smr[k], data.source, data.lines[k]);
    }
    poses.insert(k + 1);
  }
  return poses;
}

double verification_rms(const Model& nominal, const MeasurementSet& cal, const MeasurementSet& ver, Method method) {
  IdentificationOptions options;
  options.method = method;
  return calibrate(nominal, cal, &ver, options).verification->after_stats.position.rms;
}

class GrossErrors : public ::testing::TestWithParam<MeasurementKind> {};

TEST_P(GrossErrors, RobustStaysNearCleanMlAndNamesTheCorruptedPoses) {
  constexpr int kTrials = 4, kPoses = 60;
  constexpr std::size_t kEvery = 20;  // 5% of the poses
  const Model nominal = builtin("kr500");
  const NoiseModel noise{NoiseModel::Type::gauss, 5e-4, 5e-3};  // the paper's Calibration II
  double clean = 0, ml = 0, robust = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    Scenario s = simulate(nominal, GetParam(), noise, static_cast<std::uint64_t>(100 + trial), kPoses);
    clean += std::pow(verification_rms(nominal, s.calibration, s.verification, Method::ml), 2) / kTrials;
    Random rng(static_cast<std::uint64_t>(200 + trial));
    const std::set<std::size_t> corrupted = corrupt(s.calibration, kEvery, rng);
    ml += std::pow(verification_rms(nominal, s.calibration, s.verification, Method::ml), 2) / kTrials;
    IdentificationOptions options;
    options.method = Method::robust;
    const CalibrationResult r = calibrate(nominal, s.calibration, &s.verification, options);
    robust += std::pow(r.verification->after_stats.position.rms, 2) / kTrials;
    // (ML itself creeps on noisy point data of kr500: its Gauss-Newton steps stay
    // near 1e-9 relative for 100 iterations, so the stopping rule is not met.)
    if (GetParam() != MeasurementKind::point) {
      EXPECT_TRUE(r.identification.converged) << stop_reason_name(r.identification.stop_reason);
    }

    // The corrupted poses carry the lowest weights, far below the others'.
    ASSERT_TRUE(r.identification.robust);
    const auto& down = r.identification.robust->downweighted;
    ASSERT_GE(down.size(), corrupted.size());
    std::set<std::size_t> lowest;
    for (std::size_t i = 0; i < corrupted.size(); ++i) lowest.insert(down[i].pose);
    EXPECT_EQ(lowest, corrupted) << "trial " << trial;
    for (std::size_t i = 0; i < corrupted.size(); ++i) {
      EXPECT_LT(down[i].weight, 0.3);
      EXPECT_EQ(down[i].line, s.calibration.lines[down[i].pose - 1]);
    }
    if (down.size() > corrupted.size()) {
      EXPECT_GT(down[corrupted.size()].weight, 0.3);
    }
  }
  clean = std::sqrt(clean), ml = std::sqrt(ml), robust = std::sqrt(robust);
  std::printf(
      "%s, 5%% gross errors of 5-50 mm: verification position RMS clean ML %.4f mm, ML %.4f mm, robust %.4f mm\n",
      std::string(kind_name(GetParam())).c_str(), clean * 1e3, ml * 1e3, robust * 1e3);
  EXPECT_LT(robust, 1.2 * clean);
  EXPECT_GT(ml, 3 * clean);
}

INSTANTIATE_TEST_SUITE_P(AllKinds, GrossErrors,
                         ::testing::Values(MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point),
                         [](const auto& info) { return std::string(kind_name(info.param)); });

TEST(Robust, CleanDataDownweightsLittleAndEstimatesTheNoise) {
  const Model nominal = builtin("ur5");
  const Scenario s = simulate(nominal, MeasurementKind::pose, {NoiseModel::Type::gauss, 1e-4, 1e-3}, 9, 100);
  IdentificationOptions options;
  options.method = Method::robust;
  const IdentificationResult r = identify(MinimalModel(nominal), s.calibration, options);
  ASSERT_TRUE(r.robust);
  EXPECT_EQ(r.robust->threshold, detail::huber_threshold(3));
  // c_3 = 1.628 clips about 40% of Gaussian blocks, and only mildly.
  for (const auto& p : r.robust->downweighted) EXPECT_GT(p.weight, 0.4);
  EXPECT_NEAR(r.sigma_position / 1e-4, 1.0, 0.15);
  EXPECT_NEAR(*r.sigma_orientation / 1e-3, 1.0, 0.15);
}

TEST(Robust, ResultJsonListsTheDownweightedPoses) {
  const Model nominal = builtin("ur5");
  Scenario s = simulate(nominal, MeasurementKind::pose, {NoiseModel::Type::gauss, 1e-4, 1e-3}, 11, 40);
  Random rng(3);
  const std::set<std::size_t> corrupted = corrupt(s.calibration, 20, rng);
  IdentificationOptions options;
  options.method = Method::robust;
  const CalibrationResult r = calibrate(nominal, s.calibration, &s.verification, options);
  const nlohmann::json j = nlohmann::json::parse(pipeline::result_json(r));
  EXPECT_EQ(j.at("method"), "robust");
  const nlohmann::json& robust = j.at("robust");
  EXPECT_EQ(robust.at("threshold").get<double>(), detail::huber_threshold(3));
  const auto& down = r.identification.robust->downweighted;
  ASSERT_EQ(robust.at("downweighted").size(), down.size());
  for (std::size_t i = 0; i < down.size(); ++i) {
    EXPECT_EQ(robust["downweighted"][i].at("pose").get<std::size_t>(), down[i].pose);
    EXPECT_EQ(robust["downweighted"][i].at("line").get<std::size_t>(), down[i].line);
    EXPECT_EQ(robust["downweighted"][i].at("weight").get<double>(), down[i].weight);
  }
  EXPECT_TRUE(corrupted.contains(robust["downweighted"][0].at("pose").get<std::size_t>()));
  // Other methods write no such key.
  options.method = Method::ml;
  EXPECT_FALSE(nlohmann::json::parse(pipeline::result_json(calibrate(nominal, s.calibration, &s.verification, options)))
                   .contains("robust"));
}

}  // namespace
}  // namespace poecal
