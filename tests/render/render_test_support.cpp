#include "render_test_support.hpp"

#include "poecal/image/image_compare.hpp"
#include "poecal/image/png.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace poecal::render::test {

Renderer& shared_renderer() {
  static Renderer renderer;
  return renderer;
}

RobotInstance mesh_instance(const std::string& mesh_path) {
  RobotInstance r;
  r.name = "mesh";
  r.links = {SE3::identity()};
  LinkVisual v;
  v.mesh = mesh_path;
  r.visuals.push_back(v);
  return r;
}

RenderOptions test_options(View view) {
  RenderOptions o;
  o.width = kTestWidth;
  o.height = kTestHeight;
  o.view = view;
  return o;
}

namespace {

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::string bytes = image::encode_png(image);
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

::testing::AssertionResult matches_baseline(const Image& image, const std::string& name) {
  const auto baseline = kBaselineDir / (name + ".png");
  const auto actual = kBaselineDir / (name + ".actual.png");
  if (const char* update = std::getenv("POECAL_UPDATE_BASELINES"); update && std::string(update) == "1") {
    write_png(baseline, image);
    return ::testing::AssertionSuccess() << "rewrote " << baseline;
  }
  if (!std::filesystem::exists(baseline)) {
    write_png(actual, image);
    return ::testing::AssertionFailure() << "no baseline " << baseline << "; the render is in " << actual;
  }
  const double difference = image::image_difference(image, image::read_png(baseline));
  if (difference > kBaselineThreshold) {
    write_png(actual, image);
    return ::testing::AssertionFailure() << name << " differs from its baseline by " << difference << " (threshold "
                                         << kBaselineThreshold << "); the render is in " << actual;
  }
  std::filesystem::remove(actual);
  return ::testing::AssertionSuccess();
}

}  // namespace poecal::render::test
