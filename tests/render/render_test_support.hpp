// Shared helpers of the render tests: small scenes, one renderer for the
// whole suite, and baseline comparison.
#pragma once

#include "poecal/render/camera.hpp"
#include "poecal/render/renderer.hpp"
#include "poecal/render/scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace poecal::render::test {

inline const std::filesystem::path kDataDir = std::filesystem::path(POECAL_SOURCE_DIR) / "tests/render/data";
inline const std::filesystem::path kBaselineDir = std::filesystem::path(POECAL_SOURCE_DIR) / "tests/render/baselines";

// Small frames keep the suite fast; 4x MSAA still gives smooth edges.
inline constexpr int kTestWidth = 320;
inline constexpr int kTestHeight = 240;

/// One context for all tests: creating it (and compiling the shaders) is
/// most of a small frame's cost.
Renderer& shared_renderer();

/// A robot with no joints that shows one mesh at the origin.
RobotInstance mesh_instance(const std::string& mesh_path);

RenderOptions test_options(View view = View::iso);

/// Image tests (as f3d's RenderTest): compare with baselines/<name>.png;
/// above the threshold, or when the sizes differ, the actual image is written
/// beside it as <name>.actual.png. POECAL_UPDATE_BASELINES=1 rewrites them.
::testing::AssertionResult matches_baseline(const Image& image, const std::string& name);

/// The mean difference below which two renders are the same picture:
/// Mesa versions may round a few edge samples differently.
inline constexpr double kBaselineThreshold = 0.004;

/// The unit-cube test meshes, one per format assimp is asked to read.
inline const std::vector<std::string> kCubeMeshes{"cube_ascii.stl", "cube_binary.stl", "cube.obj",
                                                  "cube.dae",       "cube.gltf",       "cube.ply"};

/// Projects with the same pinhole model as the renderer: pixel centres at
/// half-integers, y down.
Eigen::Vector2d project(const Camera& c, const Vec3& p, int width, int height);

/// Area of the convex hull of points in the plane.
double hull_area(std::vector<Eigen::Vector2d> pts);

/// "cube.obj" -> "cube_obj": a test or baseline name.
inline std::string mesh_test_name(std::string file) {
  for (char& c : file)
    if (c == '.') c = '_';
  return file;
}

}  // namespace poecal::render::test
