// Internal: the comparison models of docs/method.md, Baselines (the paper's CM II,
// CM III, CM IV, and DH with Hayati's beta), each in its own error parameters,
// linearised about its current geometry.
#pragma once

#include "poecal/core/minimal_model.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/identification.hpp"

#include <Eigen/Core>

#include <memory>

namespace poecal::detail {

class BaselineModel {
 public:
  virtual ~BaselineModel() = default;

  virtual int parameter_count() const = 0;
  /// f(q) at the current geometry, and in J (6 x parameter_count) the derivative
  /// of vee(log(f(q; d) f(q)^-1)) in the error parameters d at d = 0, rows [dw; dv] in {S}.
  virtual SE3 jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<PoseJacobian> J) const = 0;
  /// Moves the geometry by the error parameters d.
  virtual void update(const Eigen::VectorXd& d) = 0;
  virtual std::unique_ptr<BaselineModel> clone() const = 0;
  /// The current geometry as a POE model (twists in {S}, home pose).
  virtual Model poe_model() const = 0;
  /// cm3's redundant columns get the minimum-norm solution; DH's are dropped by
  /// column pivoting (a basic solution), as the papers do.
  virtual bool minimum_norm() const { return true; }
};

/// The baseline of `method` (cm2, cm3, cm4, dh) at the nominal geometry of
/// `model`. Throws UsageError for dh when the model has no DH table.
std::unique_ptr<BaselineModel> make_baseline(Method method, const MinimalModel& model);

}  // namespace poecal::detail
