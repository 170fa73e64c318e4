// Milliseconds per frame of the three-robot overlay with the built-in
// meshes (nominal, actual, calibrated UR5 and their triads), iso view.
// Run with LP_NUM_THREADS=1 or 2 to choose llvmpipe's threads.
#include "poecal/core/minimal_model.hpp"
#include "poecal/image/png.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/render/renderer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>

int main(int argc, char** argv) {
  using namespace poecal;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 20;
  const Model nominal = *builtin_robot("ur5");
  const MinimalModel minimal(nominal);
  const Model actual = minimal.actual_model(Eigen::VectorXd::Constant(minimal.parameter_count(), 1e-3), "actual");
  const Model calibrated =
      minimal.actual_model(Eigen::VectorXd::Constant(minimal.parameter_count(), 8e-4), "calibrated");
  pipeline::Comparison c;
  c.actual = &actual;
  c.calibrated = &calibrated;
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, 1.3, -0.9, -1.4, 0.3;
  const render::Scene scene = pipeline::comparison_scene(nominal, c, q, 20);
  render::RenderOptions options;  // 1280 x 960, iso

  const auto t0 = std::chrono::steady_clock::now();
  render::Renderer renderer;
  renderer.render(scene, options);  // loads the meshes, allocates the layers
  const auto t1 = std::chrono::steady_clock::now();
  // a renderer's first 8 frames are drawn in smaller bands (band_rows): the
  // steady state is measured after them
  for (int i = 0; frames > 0 && i < 8; ++i) renderer.render(scene, options);
  const auto t_steady = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) renderer.render(scene, options);
  const auto t2 = std::chrono::steady_clock::now();
  std::string png;
  for (int i = 0; i < frames; ++i) png = image::encode_png(renderer.render(scene, options));
  const auto t3 = std::chrono::steady_clock::now();
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const char* threads = std::getenv("LP_NUM_THREADS");
  if (frames == 0) {  // the first frame alone, for perf stat
    fmt::print("{}\nLP_NUM_THREADS={}: first frame (context, shaders, meshes) {:.0f} ms\n", renderer.description(),
               threads ? threads : "(default)", ms(t1 - t0));
    return 0;
  }
  fmt::print("{}\nLP_NUM_THREADS={}: first frame (context, shaders, meshes) {:.0f} ms; {:.1f} ms per 1280x960 frame; "
             "{:.1f} ms per frame with PNG encoding ({} KB)\n",
             renderer.description(), threads ? threads : "(default)", ms(t1 - t0), ms(t2 - t_steady) / frames,
             ms(t3 - t2) / frames, png.size() / 1024);
}
