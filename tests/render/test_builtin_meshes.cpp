// The built-in robots' meshes and the assets folder they are found in.
#include "poecal/core/model.hpp"
#include "poecal/render/assets.hpp"
#include "poecal/render/mesh.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace poecal::render {
namespace {

class BuiltinRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRobot, HasOneReadableMeshPerLink) {
  const Model m = *builtin_robot(GetParam());
  ASSERT_EQ(m.visuals.size(), static_cast<std::size_t>(m.dof() + 1));
  for (int i = 0; i <= m.dof(); ++i) {
    const LinkVisual& v = m.visuals[static_cast<std::size_t>(i)];
    EXPECT_EQ(v.link, i);
    EXPECT_TRUE(v.mesh.starts_with(kAssetsScheme)) << v.mesh;
    EXPECT_GT(load_mesh(resolve_asset_path(v.mesh)).triangle_count(), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(RobotScenes, BuiltinRobot, ::testing::ValuesIn(builtin_robot_names()));

TEST(Assets, EnvironmentVariableOverridesTheFolder) {
  const char* before = std::getenv("POECAL_ASSETS_DIR");
  const std::string saved = before ? before : "";
  ::setenv("POECAL_ASSETS_DIR", "/somewhere/else", 1);
  EXPECT_EQ(resolve_asset_path("assets://meshes/ur5/link1.obj"),
            std::filesystem::path("/somewhere/else/meshes/ur5/link1.obj"));
  EXPECT_EQ(resolve_asset_path("my/own.stl"), std::filesystem::path("my/own.stl"));
  if (before) ::setenv("POECAL_ASSETS_DIR", saved.c_str(), 1);
  else ::unsetenv("POECAL_ASSETS_DIR");
}

}  // namespace
}  // namespace poecal::render
