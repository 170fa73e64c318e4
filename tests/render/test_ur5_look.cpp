// The built-in ur5 drawn with ROS-Industrial's UR5 meshes (assets/meshes/
// ur5_ros, written in the built-in model's link frames) stands where the
// UR5's own URDF (tests/data/ur) draws the same meshes by its visual origins:
// the robot masks of the two renders at the same joints overlap (IoU).
#include "poecal/io/urdf_model.hpp"
#include "poecal/pipeline/comparison.hpp"
#include "poecal/render/assets.hpp"
#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace poecal::render {
namespace {

using test::shared_renderer;

Image render_alone(const Model& model, const Eigen::VectorXd& q, bool real_looks) {
  Scene s = pipeline::comparison_scene(model, {}, q, 1);
  s.floor = false;  // the robot's pixels alone
  s.real_looks = real_looks;
  s.robots.front().tool.reset();  // the triads differ in length with the scene's size
  RenderOptions o;
  o.width = 640;
  o.height = 480;
  return shared_renderer().render(s, o);
}

double mask_iou(const Image& a, const Image& b) {
  int both = 0, either = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const bool x = a.pixels[i] != 0xffffffffu, y = b.pixels[i] != 0xffffffffu;
    both += x && y ? 1 : 0;
    either += x || y ? 1 : 0;
  }
  return either ? static_cast<double>(both) / either : 0;
}

TEST(Ur5Look, BuiltinWithTheRealMeshesMatchesTheUrdf) {
  ASSERT_EQ(real_look("assets://meshes/ur5/link3.ply"), "assets://meshes/ur5_ros/link3.ply");
  const std::string dir = std::string(POECAL_TEST_DATA_DIR) + "/ur";
  // the repository's copy of the URDF, its meshes from the assets' copy of the package
  UrdfOptions options{"base", "tool0", {std::string(POECAL_SOURCE_DIR) + "/assets/meshes/ur5_ros"}};
  const UrdfModel urdf = load_urdf(dir + "/ur_description/urdf/ur5_robot.urdf", options);
  ASSERT_TRUE(urdf.warnings.empty()) << urdf.warnings.front();
  const Model builtin = *builtin_robot("ur5");
  for (const Eigen::VectorXd& q :
       {Eigen::VectorXd::Zero(6).eval(), (Eigen::VectorXd(6) << 0.4, -1.1, 1.3, -0.9, -1.4, 0.3).finished()}) {
    const Image from_urdf = render_alone(urdf.model, q, false);
    const double real = mask_iou(render_alone(builtin, q, true), from_urdf);
    const double generated = mask_iou(render_alone(builtin, q, false), from_urdf);
    RecordProperty("iou_real", std::to_string(real));
    EXPECT_GT(real, 0.95);
    EXPECT_GT(real, generated);  // the generated meshes are another shape
  }
}

TEST(Ur5Look, OtherMeshesKeepTheirPaths) {
  EXPECT_EQ(real_look("assets://meshes/kr500/link1.ply"), "assets://meshes/kr500/link1.ply");
  EXPECT_EQ(real_look("meshes/ur5/link1.ply"), "meshes/ur5/link1.ply");
}

}  // namespace
}  // namespace poecal::render
