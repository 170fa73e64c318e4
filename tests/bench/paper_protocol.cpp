// The paper's Calibration I and II (docs/method.md, The paper's simulation) on kr500,
// printed as figures: 50 calibration poses with noise, 20 noise-free
// verification poses, every method (TIM, MIM, ML and the baselines) against
// the statistical floor. The trials are run_method_study's, as `poecal compare`
// runs them.
//   build/release/tests/bench/paper_protocol [trials]
#include "poecal/estimate/method_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace {

using namespace poecal;

/// Over the trials: the mean of the trials' means, the largest max, and the
/// RMS over all verification poses (root of the mean squared trial RMS).
struct Figures {
  double mean_p = 0, max_p = 0, mean_r = 0, max_r = 0, ms_p = 0, iterations = 0, seconds = 0;
  int count = 0;
  void add(const SetStatistics& s) {
    ++count;
    mean_p += s.position.mean;
    max_p = std::max(max_p, s.position.max);
    mean_r += s.orientation->mean;
    max_r = std::max(max_r, s.orientation->max);
    ms_p += s.position.rms * s.position.rms;
  }
  double rms_p() const { return std::sqrt(ms_p / count); }
};

void run(const char* name, const NoiseModel& noise, int trials) {
  StudySettings settings;
  settings.noise = noise;
  settings.trials = trials;
  const auto start = std::chrono::steady_clock::now();
  const MethodStudy study = run_method_study(*builtin_robot("kr500"), settings);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Figures before;
  std::vector<Figures> methods(study.methods.size());
  double floor2 = 0;
  for (const TrialResult& t : study.trials) {
    before.add(t.verification_before);
    if (t.floor) floor2 += std::pow(t.floor->position_rms, 2) / trials;  // absent only if ML diverged
    for (std::size_t i = 0; i < t.runs.size(); ++i) {
      const MethodRun& r = t.runs[i];
      if (r.failure) continue;
      methods[i].add(r.verification);
      methods[i].iterations += static_cast<double>(r.iterations.size() - 1);
      methods[i].seconds += r.seconds;
    }
  }
  fmt::print("{} ({} trials, {:.2f} s on {} threads): verification errors, mean of the trials' means and max over all "
             "trials\n",
             name, trials, wall, study.threads);
  fmt::print("  {:<8} {:>10} {:>10} {:>12} {:>12} {:>10} {:>8} {:>8} {:>6} {:>8}\n", "", "mean mm", "max mm",
             "mean mrad", "max mrad", "RMS mm", "/floor", "median/", "iter", "ms");
  // median/: the median over the trials of each trial's RMS over its own floor.
  const auto row = [&](std::string_view label, const Figures& f, std::string_view median_ratio) {
    const double n = std::max(f.count, 1);
    fmt::print("  {:<8} {:>10.4f} {:>10.4f} {:>12.4f} {:>12.4f} {:>10.4f} {:>8.2f} {:>8} {:>6.1f} {:>8.2f}\n", label,
               f.mean_p / n * 1e3, f.max_p * 1e3, f.mean_r / n * 1e3, f.max_r * 1e3, f.rms_p() * 1e3,
               f.rms_p() / std::sqrt(floor2), median_ratio, f.iterations / n, f.seconds / n * 1e3);
  };
  row("before", before, "-");
  for (std::size_t i = 0; i < methods.size(); ++i)
    row(method_name(study.methods[i]), methods[i],
        fmt::format("{:.2f}", summarize_method(study, i).floor_ratio->median));
  fmt::print("  statistical floor (RMS): {:.4f} mm\n\n", std::sqrt(floor2) * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 30;
  run("Calibration I, uniform +-0.1 mm, +-1 mrad", {NoiseModel::Type::uniform, 1e-4, 1e-3}, trials);
  run("Calibration II, Gaussian 0.5 mm, 5 mrad", {NoiseModel::Type::gauss, 5e-4, 5e-3}, trials);
}
