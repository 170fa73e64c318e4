// The paper's Calibration I and II (METHOD.md, The paper's numbers) on kr500,
// printed as figures: 50 calibration poses with noise, 20 noise-free
// verification poses, every method (TIM, MIM, ML and the baselines) against
// the statistical floor.
//   build/release/tests/bench/paper_protocol [trials]
#include "poecal/calib/calibration.hpp"
#include "poecal/calib/simulation.hpp"
#include "poecal/calib/statistical_floor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace poecal;

/// Mean and max over trials of each trial's verification mean and max error.
struct Figures {
  double mean_p = 0, max_p = 0, mean_r = 0, max_r = 0, rms_p = 0, iterations = 0;
  void add(const SetStatistics& s, int trials) {
    mean_p += s.position.mean / trials;
    max_p = std::max(max_p, s.position.max);
    mean_r += s.orientation->mean / trials;
    max_r = std::max(max_r, s.orientation->max);
    rms_p += s.position.rms * s.position.rms / trials;
  }
};

void run(const char* name, const NoiseModel& noise, const NoiseSigma& sigma, int trials) {
  const Model nominal = *builtin_robot("kr500");
  const MinimalModel model(nominal);
  Figures before;
  std::vector<Figures> methods(all_methods().size());
  double floor2 = 0;
  for (int t = 1; t <= trials; ++t) {
    Random rng(static_cast<std::uint64_t>(t));
    const Model actual = perturbed_robot(nominal, static_cast<std::uint64_t>(t) + 1000);
    const MeasurementSet cal =
        simulate_measurements(actual, random_joints(nominal, 50, rng), MeasurementKind::pose, noise, rng, "cal");
    const MeasurementSet ver =
        simulate_measurements(actual, random_joints(nominal, 20, rng), MeasurementKind::pose, {}, rng, "ver");
    for (std::size_t i = 0; i < all_methods().size(); ++i) {
      const Method m = all_methods()[i];
      IdentificationOptions o;
      o.method = m;
      const CalibrationResult r = calibrate(nominal, cal, &ver, o);
      methods[i].add(r.verification->after_stats, trials);
      methods[i].iterations += static_cast<double>(r.identification.iterations.size() - 1) / trials;
      if (m == Method::ml) {
        before.add(r.verification->before_stats, trials);
        floor2 += std::pow(statistical_floor(model, r.identification.eta, cal, sigma, ver.joints).position_rms, 2) / trials;
      }
    }
  }
  fmt::print("{} ({} trials): verification errors, mean of the trials' means and max over all trials\n", name, trials);
  fmt::print("  {:<8} {:>10} {:>10} {:>12} {:>12} {:>10} {:>8} {:>6}\n", "", "mean mm", "max mm", "mean mrad",
             "max mrad", "RMS mm", "/floor", "iter");
  const auto row = [&](std::string_view label, const Figures& f) {
    fmt::print("  {:<8} {:>10.4f} {:>10.4f} {:>12.4f} {:>12.4f} {:>10.4f} {:>8.2f} {:>6.1f}\n", label, f.mean_p * 1e3,
               f.max_p * 1e3, f.mean_r * 1e3, f.max_r * 1e3, std::sqrt(f.rms_p) * 1e3, std::sqrt(f.rms_p / floor2),
               f.iterations);
  };
  row("before", before);
  for (std::size_t i = 0; i < methods.size(); ++i) row(method_name(all_methods()[i]), methods[i]);
  fmt::print("  statistical floor (RMS): {:.4f} mm\n\n", std::sqrt(floor2) * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 30;
  run("Calibration I, uniform +-0.1 mm, +-1 mrad", {NoiseModel::Type::uniform, 1e-4, 1e-3},
      {1e-4 / std::sqrt(3.0), 1e-3 / std::sqrt(3.0)}, trials);
  run("Calibration II, Gaussian 0.5 mm, 5 mrad", {NoiseModel::Type::gauss, 5e-4, 5e-3}, {5e-4, 5e-3}, trials);
}
