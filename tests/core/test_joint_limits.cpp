// Joint values far outside the model's limits (joint_limits.hpp).
#include "poecal/core/joint_limits.hpp"

#include <gtest/gtest.h>

namespace poecal {
namespace {

TEST(JointLimits, OnlyValuesBeyondTheMarginAreReported) {
  Model model;
  model.name = "two";
  model.joints.resize(2);
  model.joints[0].limits = {-1, 1};  // margin 0.2
  model.joints[1].limits = {0, 0};   // no limits: never reported
  MeasurementSet set;
  set.source = "cal.csv";
  set.joints.resize(2, 4);
  set.joints << 1.19, 1.21, -1.5, 0.0,  //
      100, -100, 0, 1e9;
  set.poses.resize(4);
  set.lines = {2, 3, 5, 9};
  const std::vector<JointLimitViolation> found = joint_limit_violations(set, model);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_EQ(found[0].joint, 0);
  EXPECT_EQ(found[0].value, 1.21);
  EXPECT_EQ(found[1].line, 5u);
  EXPECT_EQ(found[1].value, -1.5);
  EXPECT_EQ(found[1].limits.lower, -1.0);
}

TEST(JointLimits, ADegreeValueOnABuiltinRobotIsFound) {
  const Model ur5 = *builtin_robot("ur5");
  MeasurementSet set;
  set.joints = Eigen::MatrixXd::Zero(6, 3);
  set.joints(2, 1) = 180.0;  // degrees given as radians
  set.poses.resize(3);
  set.lines = {2, 3, 4};
  const std::vector<JointLimitViolation> found = joint_limit_violations(set, ur5);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].line, 3u);
  EXPECT_EQ(found[0].joint, 2);
}

}  // namespace
}  // namespace poecal
