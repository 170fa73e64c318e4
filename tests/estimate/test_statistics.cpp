// Per-pose errors: the error vector is measured minus model position, checked
// against the model's DH table evaluated link by link (not the POE forward
// kinematics that pose_errors uses), and its norm is the position error.
#include "poecal/core/model.hpp"
#include "poecal/estimate/statistics.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace poecal {
namespace {

TEST(PoseErrors, VectorIsMeasuredMinusModelPosition) {
  const Model ur5 = test::builtin("ur5");
  ASSERT_TRUE(ur5.dh.has_value());
  Random rng(3);
  MeasurementSet data;
  data.kind = MeasurementKind::pose;
  data.joints.resize(ur5.dof(), 8);
  std::vector<Vec3> offsets;
  for (Eigen::Index k = 0; k < data.joints.cols(); ++k) {
    data.joints.col(k) = test::random_joint_vector(ur5, rng);
    SE3 measured = dh_forward_kinematics(*ur5.dh, data.joints.col(k));
    offsets.push_back(test::random_vec3(rng, 2e-3));
    measured.p += offsets.back();
    data.poses.push_back(measured);
    data.lines.push_back(static_cast<std::size_t>(k) + 2);
  }
  const PoseErrors e = pose_errors(ur5, data);
  ASSERT_EQ(e.position_vector.size(), data.size());
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Vec3 expected = data.poses[k].p -
                          dh_forward_kinematics(*ur5.dh, data.joints.col(static_cast<Eigen::Index>(k))).p;
    EXPECT_LT((e.position_vector[k] - expected).norm(), 1e-12) << k;
    EXPECT_LT((e.position_vector[k] - offsets[k]).norm(), 1e-12) << k;  // the offset put in
    EXPECT_NEAR(e.position_vector[k].norm(), e.position[k], 1e-15) << k;
  }
}

}  // namespace
}  // namespace poecal
