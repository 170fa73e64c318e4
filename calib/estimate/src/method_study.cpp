#include "poecal/estimate/method_study.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/estimate/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace poecal {

std::optional<std::string> unsupported_reason(Method method, const Model& nominal, MeasurementKind kind,
                                              std::size_t points) {
  if (method == Method::mim && kind == MeasurementKind::point)
    return std::string("mim identifies the orientation parameters from the orientation errors first, and point "
                       "data has none (tim and ml handle point data)");
  // As identify() refuses it: Huber's threshold and the robust scale are set for blocks of 1, 3 and 9 rows.
  if (method == Method::robust && kind == MeasurementKind::points && points != 3)
    return fmt::format("method robust cannot handle points data with {} points per pose, only 3 (as smr3); ml "
                       "handles any number",
                       points);
  if (method == Method::dh && !nominal.dh)
    return fmt::format("dh needs a robot with a DH table; {} is given by its joint twists only", nominal.name);
  return std::nullopt;
}

int minimum_calibration_poses(const Model& nominal, MeasurementKind kind) {
  // Point data cannot see the tool's orientation (phi); a pose gives six
  // independent equations, also as three SMR points.
  const bool point = kind == MeasurementKind::point;
  const int parameters = MinimalModel(nominal).parameter_count() - (point ? 3 : 0);
  const int per_pose = point ? 3 : 6;
  return parameters / per_pose + 1;
}

MethodSelection select_methods(const std::vector<Method>& requested, const Model& nominal, MeasurementKind kind,
                               std::size_t points) {
  MethodSelection s;
  for (Method m : requested.empty() ? all_methods() : requested) {
    const std::optional<std::string> reason = unsupported_reason(m, nominal, kind, points);
    if (reason && !requested.empty())
      throw UsageError(fmt::format("--methods: {} cannot handle {} data: {}", method_name(m), kind_name(kind),
                                   *reason));
    if (reason) s.skipped.push_back({m, *reason});
    else if (std::find(s.methods.begin(), s.methods.end(), m) == s.methods.end()) s.methods.push_back(m);
  }
  return s;
}

std::optional<NoiseSigma> floor_sigma(const NoiseModel& noise, MeasurementKind kind) {
  NoiseSigma s;
  switch (noise.type) {
    case NoiseModel::Type::none: return std::nullopt;
    case NoiseModel::Type::gauss: s = {noise.position, noise.orientation}; break;
    case NoiseModel::Type::uniform: s = {noise.position / std::sqrt(3.0), noise.orientation / std::sqrt(3.0)}; break;
    case NoiseModel::Type::smr:
      // Frames built from three noisy points have correlated, anisotropic noise.
      if (kind == MeasurementKind::pose) return std::nullopt;
      s = {noise.position, 0};
      break;
  }
  // smr3 and point data carry position noise only (simulation.hpp).
  if (kind != MeasurementKind::pose) s.orientation = 0;
  if (s.position <= 0 || (kind == MeasurementKind::pose && s.orientation <= 0)) return std::nullopt;
  return s;
}

namespace {

/// splitmix64's finaliser: nearby inputs give unrelated seeds.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

TrialSeeds trial_seeds(std::uint64_t seed, int trial) {
  const std::uint64_t base = mix(seed) + 3 * static_cast<std::uint64_t>(trial) * 0x9e3779b97f4a7c15ULL;
  return {mix(base), mix(base + 0x9e3779b97f4a7c15ULL), mix(base + 2 * 0x9e3779b97f4a7c15ULL)};
}

TrialData simulate_trial(const Model& nominal, const StudySettings& settings, const TrialSeeds& seeds) {
  // As `poecal simulate --seed S --actual-seed A` draws them, so each trial can be rebuilt from files.
  TrialData d{perturbed_robot(nominal, seeds.actual), {}, {}};
  Random cal_rng(seeds.calibration);
  const Eigen::MatrixXd cal_joints = random_joints(nominal, settings.calibration_poses, cal_rng);
  d.calibration = simulate_measurements(d.actual, cal_joints, settings.kind, settings.noise, cal_rng, "calibration",
                                        settings.points);
  Random ver_rng(seeds.verification);
  const Eigen::MatrixXd ver_joints = random_joints(nominal, settings.verification_poses, ver_rng);
  const MeasurementKind ver_kind = settings.kind == MeasurementKind::point ? MeasurementKind::point
                                                                           : MeasurementKind::pose;
  d.verification = simulate_measurements(d.actual, ver_joints, ver_kind, {}, ver_rng, "verification");
  return d;
}

namespace {

MethodRun run_method(const Model& nominal, const TrialData& d, Method method, const StudySettings& settings,
                     std::optional<CalibrationResult>* kept) {
  MethodRun run;
  run.method = method;
  IdentificationOptions o;
  o.method = method;
  o.max_iterations = settings.max_iterations;
  const auto start = std::chrono::steady_clock::now();
  try {
    CalibrationResult r = calibrate(nominal, d.calibration, &d.verification, o);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.iterations = r.identification.iterations;
    run.converged = r.identification.converged;
    run.stop_reason = r.identification.stop_reason;
    run.verification = r.verification->after_stats;
    if (kept) *kept = std::move(r);
  } catch (const NotIdentifiableError& e) {
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.failure = e.what();
  }
  return run;
}

TrialResult run_trial(const Model& nominal, const MinimalModel& model, const StudySettings& settings,
                      const std::vector<Method>& methods, const std::optional<NoiseSigma>& sigma, int index) {
  TrialResult t;
  t.seeds = trial_seeds(settings.seed, index);
  const TrialData d = simulate_trial(nominal, settings, t.seeds);
  t.verification_before = summarize(pose_errors(nominal, d.verification));
  std::optional<CalibrationResult> ml;
  for (Method m : methods) t.runs.push_back(run_method(nominal, d, m, settings, m == Method::ml ? &ml : nullptr));
  if (!sigma) return t;
  // The floor is taken at ML's solution (docs/method.md: J at the solution), found here if ML was not asked for.
  if (!ml && std::find(methods.begin(), methods.end(), Method::ml) == methods.end())
    run_method(nominal, d, Method::ml, settings, &ml);
  if (ml) t.floor = statistical_floor(model, ml->identification.eta, d.calibration, *sigma, d.verification.joints);
  return t;
}

int thread_count(const StudySettings& s) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(s.threads > 0 ? s.threads : cores, 1, std::max(1, s.trials));
}

}  // namespace

MethodStudy run_method_study(const Model& nominal, const StudySettings& settings, const StudyProgress& progress) {
  settings.validate();
  MethodStudy study;
  study.robot = nominal.name;
  study.settings = settings;
  MethodSelection selection = select_methods(settings.methods, nominal, settings.kind, settings.points);
  study.methods = std::move(selection.methods);
  study.skipped = std::move(selection.skipped);
  study.sigma = floor_sigma(settings.noise, settings.kind);
  study.trials.resize(static_cast<std::size_t>(std::max(0, settings.trials)));

  const MinimalModel model(nominal);
  std::atomic<int> next{0};
  int done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (int i = next++; i < settings.trials; i = next++) {
      try {
        study.trials[static_cast<std::size_t>(i)] = run_trial(nominal, model, settings, study.methods, study.sigma, i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = settings.trials;  // the others stop after their current trial
        return;
      }
      const std::lock_guard lock(mutex);
      ++done;
      if (progress) progress(done, settings.trials);
    }
  };
  std::vector<std::thread> threads;
  study.threads = thread_count(settings);
  for (int k = 1; k < study.threads; ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return study;
}

}  // namespace poecal
