#include "poecal/estimate/cross_validation.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/statistics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace poecal {

namespace {

/// Uniform in [0, n) without the modulo bias: draws in the top partial block
/// of 2^64 are redrawn.
std::uint64_t uniform_below(Random& rng, std::uint64_t n) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = kMax - kMax % n;  // a multiple of n
  std::uint64_t x = rng.next();
  while (x >= limit) x = rng.next();
  return x % n;
}

/// Sums of squared held-out errors, pooled over folds.
struct Pooled {
  double position = 0, orientation = 0;
  std::size_t poses = 0;
};

std::string line_list(const MeasurementSet& held_out) {
  constexpr std::size_t kShown = 8;
  std::string s;
  for (std::size_t k = 0; k < held_out.size() && k < kShown; ++k)
    s += fmt::format("{}{}", k ? ", " : "", held_out.lines[k]);
  if (held_out.size() > kShown) s += fmt::format(" and {} more", held_out.size() - kShown);
  return s;
}

/// The training and held-out parts of every fold, made once for all variants.
struct Fold {
  MeasurementSet training, held_out;
};

std::vector<Fold> make_folds(const MeasurementSet& data, const std::vector<int>& fold_of, int folds) {
  std::vector<Fold> out;
  out.reserve(static_cast<std::size_t>(folds));
  std::vector<std::size_t> training, held_out;
  for (int f = 0; f < folds; ++f) {
    training.clear();
    held_out.clear();
    for (std::size_t k = 0; k < data.size(); ++k) (fold_of[k] == f ? held_out : training).push_back(k);
    out.push_back({pose_subset(data, training), pose_subset(data, held_out)});
  }
  return out;
}

[[noreturn]] void throw_all_failed(const VariantValidation& v) {
  std::string message = fmt::format("cross-validation ({}): no fold identified", v.label);
  for (const FoldFailure& f : v.failures) message += fmt::format("; fold {}: {}", f.fold, f.message);
  throw NotIdentifiableError(message);
}

}  // namespace

std::vector<int> assign_folds(std::size_t poses, int folds, std::uint64_t seed) {
  if (folds < 2 || static_cast<std::size_t>(folds) > poses)
    throw UsageError(fmt::format("--cross-validate {}: the number of folds must be from 2 to the calibration set's "
                                 "{} poses",
                                 folds, poses));
  std::vector<std::size_t> order(poses);
  for (std::size_t k = 0; k < poses; ++k) order[k] = k;
  Random rng(seed);
  for (std::size_t i = poses - 1; i > 0; --i) std::swap(order[i], order[uniform_below(rng, i + 1)]);
  std::vector<int> fold_of(poses);
  for (std::size_t p = 0; p < poses; ++p) fold_of[order[p]] = static_cast<int>(p % static_cast<std::size_t>(folds));
  return fold_of;
}

std::vector<std::string> CrossValidation::warnings() const {
  std::vector<std::string> out;
  for (const VariantValidation& v : variants)
    for (const FoldFailure& f : v.failures)
      out.push_back(fmt::format("cross-validation ({}): fold {} of {} did not identify: {}", v.label, f.fold, folds,
                                f.message));
  return out;
}

CrossValidation cross_validate(const Model& nominal, const MeasurementSet& calibration,
                               const std::vector<CrossValidationVariant>& variants, RegistrationMode mode, int folds,
                               std::uint64_t seed, const std::function<void(int done, int total)>& progress) {
  CrossValidation cv;
  cv.folds = folds;
  cv.seed = seed;
  cv.poses = calibration.size();
  cv.fold_of = assign_folds(calibration.size(), folds, seed);
  const std::vector<Fold> parts = make_folds(calibration, cv.fold_of, folds);
  const int total = folds * static_cast<int>(variants.size());
  int done = 0;
  for (const CrossValidationVariant& variant : variants) {
    VariantValidation v;
    v.label = variant.label;
    Pooled pooled;
    for (int f = 0; f < folds; ++f) {
      const Fold& part = parts[static_cast<std::size_t>(f)];
      try {
        const CalibrationResult r = calibrate_registered(nominal, part.training, nullptr, variant.options, mode);
        // r.calibrated is in the measurement frame when registered: the held-out
        // poses are scored as the verification set would be (evaluate_set).
        const PoseErrors e = pose_errors(r.calibrated, part.held_out);
        double position = 0, orientation = 0;
        for (double x : e.position) position += x * x;
        for (double x : e.orientation) orientation += x * x;
        // As calibrate's check_finite: errors that overflow are a failure, not a number.
        if (!std::isfinite(position) || !std::isfinite(orientation))
          throw NotIdentifiableError(fmt::format("{}: the held-out errors are not finite", calibration.source));
        pooled.position += position;
        pooled.orientation += orientation;
        pooled.poses += e.position.size();
        v.fold_position_rms.emplace_back(std::sqrt(position / static_cast<double>(e.position.size())));
      } catch (const NotIdentifiableError& e) {
        v.fold_position_rms.emplace_back();
        v.failures.push_back({f + 1, fmt::format("holding out lines {}: {}", line_list(part.held_out), e.what())});
      }
      if (progress) progress(++done, total);
    }
    if (v.failed_folds() == folds) throw_all_failed(v);
    const auto n = static_cast<double>(pooled.poses);
    v.position_rms = std::sqrt(pooled.position / n);
    if (calibration.has_orientation()) v.orientation_rms = std::sqrt(pooled.orientation / n);
    cv.variants.push_back(std::move(v));
  }
  return cv;
}

}  // namespace poecal
