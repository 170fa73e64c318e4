#include "render_test_support.hpp"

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
  r.model.name = "mesh";
  LinkVisual v;
  v.mesh = mesh_path;
  r.model.visuals.push_back(v);
  r.joints = Eigen::VectorXd(0);
  r.tool_frame = false;
  return r;
}

RenderOptions test_options(View view) {
  RenderOptions o;
  o.width = kTestWidth;
  o.height = kTestHeight;
  o.view = view;
  return o;
}

double image_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 1;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    int largest = 0;
    for (int shift = 0; shift < 32; shift += 8) {
      const int ca = static_cast<int>((a.pixels[i] >> shift) & 0xff), cb = static_cast<int>((b.pixels[i] >> shift) & 0xff);
      largest = std::max(largest, std::abs(ca - cb));
    }
    sum += largest / 255.0;
  }
  return sum / static_cast<double>(a.pixels.size());
}

namespace {

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::string bytes = encode_png(image);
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
  const double difference = image_difference(image, read_png(baseline));
  if (difference > kBaselineThreshold) {
    write_png(actual, image);
    return ::testing::AssertionFailure() << name << " differs from its baseline by " << difference << " (threshold "
                                         << kBaselineThreshold << "); the render is in " << actual;
  }
  std::filesystem::remove(actual);
  return ::testing::AssertionSuccess();
}

}  // namespace poecal::render::test
