// Timings of the error-field figure (figures/error_field.png; issue: the
// demo's render step with it under 0.6 s, a frame under 100 ms): its two
// 800x600 panels with the demo's 30 + 20 markers, framing and PNG included,
// and one panel alone, with a renderer made and warmed up beforehand; and the
// figure with the error arrows (--error-arrows auto).
#include "poecal/core/kinematics.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/error_field.hpp"

#include <benchmark/benchmark.h>

namespace poecal {
namespace {

pipeline::ErrorFieldData demo_like_field() {
  pipeline::ErrorFieldData d;
  d.robot = *builtin_robot("ur5");
  Random rng(1), directions(2);  // the arrows' own: the rest as before them
  auto set = [&](int poses) {
    pipeline::ErrorFieldData::Set s;
    const Eigen::MatrixXd q = random_joints(d.robot, poses, rng);
    for (Eigen::Index k = 0; k < q.cols(); ++k) {
      s.positions.push_back(forward_kinematics(d.robot, q.col(k)).p);
      s.before.push_back(1e-3 * (1 + 0.1 * static_cast<double>(k)));
      s.after.push_back(5e-5);
      const Vec3 direction =
          Vec3(directions.uniform(-1, 1), directions.uniform(-1, 1), directions.uniform(-1, 1)).normalized();
      s.before_vector.push_back(s.before.back() * direction);
      s.after_vector.push_back(s.after.back() * direction);
    }
    return s;
  };
  d.calibration = set(30);
  d.verification = set(20);
  d.q = random_joints(d.robot, 1, rng).col(0);
  return d;
}

void BM_ErrorFieldFigure_UR5(benchmark::State& state) {
  const pipeline::ErrorFieldData d = demo_like_field();
  render::Renderer renderer;
  pipeline::ErrorFieldOptions o;
  o.renderer = &renderer;
  pipeline::render_error_field(d, o);  // context, shaders, meshes
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::render_error_field(d, o).figure.png.size());
}
BENCHMARK(BM_ErrorFieldFigure_UR5)->Unit(benchmark::kMillisecond);

void BM_ErrorFieldFigureArrows_UR5(benchmark::State& state) {
  const pipeline::ErrorFieldData d = demo_like_field();
  render::Renderer renderer;
  pipeline::ErrorFieldOptions o;
  o.renderer = &renderer;
  o.arrows = 0.0;  // --error-arrows auto
  pipeline::render_error_field(d, o);
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::render_error_field(d, o).figure.png.size());
}
BENCHMARK(BM_ErrorFieldFigureArrows_UR5)->Unit(benchmark::kMillisecond);

void BM_ErrorFieldFirstFigure_UR5(benchmark::State& state) {
  const pipeline::ErrorFieldData d = demo_like_field();
  for (auto _ : state) {
    render::Renderer renderer;  // what a process pays once
    pipeline::ErrorFieldOptions o;
    o.renderer = &renderer;
    benchmark::DoNotOptimize(pipeline::render_error_field(d, o).figure.png.size());
  }
}
BENCHMARK(BM_ErrorFieldFirstFigure_UR5)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace poecal
