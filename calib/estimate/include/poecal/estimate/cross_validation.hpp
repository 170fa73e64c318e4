// K-fold cross-validation of a calibration (docs/cross-validation.md): each
// fold of the calibration set's poses held out in turn, the model calibrated
// on the others and scored on it. Held-out errors judge an option (another
// method, a model with more parameters) where the calibration set's own
// residuals cannot: every extra parameter lowers those.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// One way to calibrate, scored beside the others on the same folds.
struct CrossValidationVariant {
  std::string label;  // "ml", "geometric", ...
  IdentificationOptions options;
};

/// A fold whose identification threw NotIdentifiableError.
struct FoldFailure {
  int fold = 0;  // 1-based
  std::string message;
};

/// One variant's held-out errors.
struct VariantValidation {
  std::string label;
  /// Pooled over the held-out poses of the folds that identified (m, rad);
  /// no orientation for point data.
  double position_rms = 0;
  std::optional<double> orientation_rms;
  /// Per fold, its held-out poses' position RMS (m); empty where it failed.
  std::vector<std::optional<double>> fold_position_rms;
  std::vector<FoldFailure> failures;

  int failed_folds() const { return static_cast<int>(failures.size()); }
};

struct CrossValidation {
  int folds = 0;
  std::uint64_t seed = 0;
  std::size_t poses = 0;
  /// The fold (0-based) that holds out each pose of the calibration set.
  std::vector<int> fold_of;
  std::vector<VariantValidation> variants;

  /// One per failed fold: "cross-validation (ml): fold 2 of 5 (lines 3, 9, ...) did not identify: ...".
  std::vector<std::string> warnings() const;
};

/// The seed the command line uses when none is given (--cv-seed).
inline constexpr std::uint64_t kDefaultCrossValidationSeed = 1;

/// The fold (0-based) of each of `poses` poses: a Fisher-Yates shuffle driven
/// by poecal::Random (the same folds on every platform), then dealt round, so
/// the folds' sizes differ by one at most. UsageError naming --cross-validate
/// unless 2 <= folds <= poses.
std::vector<int> assign_folds(std::size_t poses, int folds, std::uint64_t seed);

/// For each fold and variant: calibrate_registered on the other folds (each
/// training part registered from itself when `mode` asks for it), then the
/// held-out poses' errors with that calibrated model, in the frame its
/// registration put the data in (as calibrate_registered scores a
/// verification set). A fold that throws NotIdentifiableError is recorded in
/// the variant's failures; when every fold of a variant fails, that is the
/// error (NotIdentifiableError naming the variant). `progress(done, total)`
/// after each fold and variant, in sequence.
CrossValidation cross_validate(const Model& nominal, const MeasurementSet& calibration,
                               const std::vector<CrossValidationVariant>& variants, RegistrationMode mode, int folds,
                               std::uint64_t seed, const std::function<void(int done, int total)>& progress = {});

}  // namespace poecal
