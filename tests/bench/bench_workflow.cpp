// Timings of the workflow around identification (issue: plan 50 of 5000
// candidates for kr500 under 2 s; compensation of 1000 targets under 0.2 s).
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/inverse_kinematics.hpp"
#include "poecal/estimate/pose_plan.hpp"
#include "poecal/estimate/simulation.hpp"

#include <benchmark/benchmark.h>

namespace poecal {
namespace {

void BM_Plan50Of5000_KR500(benchmark::State& state) {
  const Model nominal = *builtin_robot("kr500");
  const MinimalModel model(nominal);
  Random rng(1);
  const Eigen::MatrixXd candidates = random_joints(nominal, 5000, rng);
  PlanOptions options;
  options.criterion = static_cast<PlanCriterion>(state.range(0));
  for (auto _ : state) {
    const CandidateSet set(model, candidates, options);
    const PoseSelection s = select_poses(set, 50, options);
    benchmark::DoNotOptimize(s.observability.o1);
    state.counters["exchanges"] = s.exchanges;
  }
}
BENCHMARK(BM_Plan50Of5000_KR500)
    ->Arg(static_cast<int>(PlanCriterion::o1))
    ->Arg(static_cast<int>(PlanCriterion::o5))
    ->Unit(benchmark::kMillisecond);

void BM_Compensate1000_KR500(benchmark::State& state) {
  const Model calibrated = perturbed_robot(*builtin_robot("kr500"), 2);
  Random rng(3);
  const Eigen::MatrixXd q = random_joints(calibrated, 1000, rng);
  std::vector<SE3> targets;
  Eigen::MatrixXd seeds = q;
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    targets.push_back(forward_kinematics(calibrated, q.col(k)));
    for (Eigen::Index i = 0; i < q.rows(); ++i) seeds(i, k) += rng.normal(0.02);  // a nominal solution's error
  }
  InverseKinematics ik(calibrated);
  for (auto _ : state)
    for (std::size_t k = 0; k < targets.size(); ++k)
      benchmark::DoNotOptimize(ik.solve(targets[k], seeds.col(static_cast<Eigen::Index>(k))).position_residual);
}
BENCHMARK(BM_Compensate1000_KR500)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace poecal
