// Joint loads under gravity and the elastic minimal model (docs/compliance.md),
// each against an independent check: the potential energy's derivative, the
// POE model of the same robot, central differences.
#include "poecal/core/compliance.hpp"
#include "poecal/core/jacobian_check.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/core/minimal_model.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace poecal {
namespace compliance_test {

using test::builtin;

/// A mass on every link, off its axes, and a tilted gravity: no load vanishes by symmetry.
Model loaded(std::string_view name, Random& rng) {
  Model m = builtin(name);
  for (int link = 0; link <= m.dof(); ++link)
    m.masses.push_back({link, rng.uniform(0.5, 5.0), test::random_vec3(rng, 0.8)});
  return m;
}

Loading tilted_loading() {
  Loading l;
  l.gravity = Vec3(0.8, -0.5, -9.7);
  l.payload = Payload{2.5, Vec3(0.02, -0.05, 0.1)};
  return l;
}

/// Gravity's work: sum m g . c(q), its derivative the generalised force on each joint.
double gravity_work(const Model& m, const Eigen::VectorXd& q, const Loading& l) {
  const std::vector<SE3> P = link_placements(m, q);
  double work = 0;
  for (const PointMass& b : m.masses) work += b.mass * l.gravity.dot(P[static_cast<std::size_t>(b.link)] * b.centre);
  if (l.payload) work += l.payload->mass * l.gravity.dot(forward_kinematics(m, q) * l.payload->centre);
  return work;
}

TEST(GravityTorques, AreTheDerivativeOfGravitysWork) {
  Random rng(7);
  for (const std::string& name : builtin_robot_names()) {  // the scara has a prismatic joint
    const Model m = loaded(name, rng);
    const Loading l = tilted_loading();
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = test::random_joint_vector(m, rng);
      const Eigen::VectorXd tau = gravity_torques(m, q, l);
      const auto work = [&](const Eigen::VectorXd& x) { return gravity_work(m, x, l); };
      const JacobianCheck c = check_jacobian(work, q, tau.transpose());
      EXPECT_LT(c.max_relative_error, 100 * kCentralDifferenceTolerance) << name << ": " << c.summary();
    }
  }
}

TEST(GravityTorques, VanishForAVerticalFirstAxis) {
  Random rng(8);
  const Model m = loaded("ur5", rng);  // joint 1 along z: gravity does no work turning it
  for (int trial = 0; trial < 5; ++trial)
    EXPECT_NEAR(gravity_torques(m, test::random_joint_vector(m, rng), Loading{})[0], 0.0, 1e-12);
}

/// A random elastic robot eta: geometry a little off, a k on the chosen joints.
Eigen::VectorXd elastic_eta(const MinimalModel& mm, Random& rng) {
  Eigen::VectorXd eta(mm.parameter_count());
  for (int k = 0; k < mm.parameter_count(); ++k)
    eta[k] = mm.parameters()[static_cast<std::size_t>(k)].name == "k" ? rng.uniform(1e-4, 2e-3)
                                                                      : rng.uniform(-0.02, 0.02);
  return eta;
}

std::vector<int> all_joints(const Model& m) {
  std::vector<int> joints;
  for (int i = 0; i < m.dof(); ++i) joints.push_back(i);
  return joints;
}

TEST(ElasticMinimalModel, IsThePoeModelItDescribes) {
  Random rng(9);
  for (const std::string& name : builtin_robot_names()) {
    const Model nominal = loaded(name, rng);
    const MinimalModel mm(nominal, ComplianceSpec{all_joints(nominal), tilted_loading()});
    EXPECT_EQ(mm.parameter_count(), MinimalModel(nominal).parameter_count() + nominal.dof());
    const Eigen::VectorXd eta = elastic_eta(mm, rng);
    const Model actual = mm.actual_model(eta, "actual");
    double largest_deflection = 0;
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
      EXPECT_LT(test::pose_distance(mm.forward_kinematics(q, eta), forward_kinematics(actual, q)), 1e-12) << name;
      largest_deflection = std::max(largest_deflection, (deflected_joints(actual, q) - q).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(largest_deflection, 1e-3) << name << ": the masses should deflect the joints measurably";
    const std::optional<Eigen::VectorXd> back = mm.eta_of(actual);
    ASSERT_TRUE(back) << name;
    EXPECT_LT((*back - eta).cwiseAbs().maxCoeff(), 1e-12) << name;
  }
}

TEST(ElasticMinimalModel, ComplianceColumnsMatchCentralDifferences) {
  Random rng(10);
  for (const std::string& name : builtin_robot_names()) {
    const Model nominal = loaded(name, rng);
    const MinimalModel mm(nominal, ComplianceSpec{all_joints(nominal), tilted_loading()});
    const Eigen::VectorXd eta = elastic_eta(mm, rng);
    const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
    PoseJacobian J(6, mm.parameter_count());
    mm.identification_jacobian(q, eta, J);
    const int first_k = mm.compliance_parameter(0);
    const Eigen::VectorXd k = eta.tail(nominal.dof());
    const auto f = [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd e = eta;
      e.tail(nominal.dof()) = x;
      return mm.forward_kinematics(q, e);
    };
    const JacobianCheck c = check_pose_jacobian(f, k, J.rightCols(nominal.dof()));
    EXPECT_EQ(first_k, MinimalModel(nominal).parameter_count());
    EXPECT_LT(c.max_relative_error, 100 * kCentralDifferenceTolerance) << name << ": " << c.summary();
  }
}

/// The geometric columns carry the loads' change with the geometry too: all
/// columns match central differences of f^a in all of eta.
TEST(ElasticMinimalModel, IdentificationJacobianMatchesCentralDifferences) {
  Random rng(11);
  for (const std::string& name : builtin_robot_names()) {
    const Model nominal = loaded(name, rng);
    const MinimalModel rigid(nominal);
    const MinimalModel mm(nominal, ComplianceSpec{all_joints(nominal), tilted_loading()});
    const Eigen::VectorXd eta = elastic_eta(mm, rng);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
      PoseJacobian J(6, mm.parameter_count()), Jr(6, rigid.parameter_count());
      mm.identification_jacobian(q, eta, J);
      const auto f = [&](const Eigen::VectorXd& x) { return mm.forward_kinematics(q, x); };
      const JacobianCheck c = check_pose_jacobian(f, eta, J);
      EXPECT_LT(c.max_relative_error, 100 * kCentralDifferenceTolerance) << name << ": " << c.summary();
      // The loads' change is no small correction here: leaving it out would show.
      const Eigen::VectorXd deflected = deflected_joints(mm.actual_model(eta, "a"), q);
      rigid.identification_jacobian(deflected, eta.head(rigid.parameter_count()), Jr);
      EXPECT_GT((J.leftCols(rigid.parameter_count()) - Jr).cwiseAbs().maxCoeff(), 1e-3) << name;
    }
  }
}

/// A minimal model that identifies the payload's mass too, and an eta with 3.2 kg.
struct PayloadCase {
  MinimalModel mm;
  Eigen::VectorXd eta;
};

PayloadCase payload_case(const Model& nominal, Random& rng) {
  ComplianceSpec spec{all_joints(nominal), tilted_loading(), true};
  PayloadCase c{MinimalModel(nominal, spec), {}};
  c.eta = elastic_eta(c.mm, rng);
  c.eta[c.mm.payload_mass_parameter()] = 3.2;
  return c;
}

TEST(ElasticMinimalModel, IdentifiesThePayloadsMass) {
  Random rng(12);
  for (const std::string& name : builtin_robot_names()) {
    const Model nominal = loaded(name, rng);
    const PayloadCase c = payload_case(nominal, rng);
    ASSERT_EQ(c.mm.payload_mass_parameter(), c.mm.parameter_count() - 1);
    EXPECT_EQ(c.mm.parameter_label(c.mm.payload_mass_parameter()), "tool m_payload");
    // the actual robot carries the mass, and eta_of reads it back
    const Model actual = c.mm.actual_model(c.eta, "actual");
    ASSERT_TRUE(actual.compliance && actual.compliance->loading.payload);
    EXPECT_EQ(actual.compliance->loading.payload->mass, 3.2);
    const std::optional<Eigen::VectorXd> back = c.mm.eta_of(actual);
    ASSERT_TRUE(back);
    EXPECT_LT((*back - c.eta).cwiseAbs().maxCoeff(), 1e-12) << name;
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd q = test::random_joint_vector(nominal, rng);
      EXPECT_LT(test::pose_distance(c.mm.forward_kinematics(q, c.eta), forward_kinematics(actual, q)), 1e-12);
      PoseJacobian J(6, c.mm.parameter_count());
      c.mm.identification_jacobian(q, c.eta, J);
      const auto f = [&](const Eigen::VectorXd& x) { return c.mm.forward_kinematics(q, x); };
      const JacobianCheck check = check_pose_jacobian(f, c.eta, J);
      EXPECT_LT(check.max_relative_error, 100 * kCentralDifferenceTolerance) << name << ": " << check.summary();
      EXPECT_GT(J.col(c.mm.payload_mass_parameter()).norm(), 1e-6) << name << ": the mass deflects the joints";
    }
  }
}

TEST(ElasticMinimalModel, ThePayloadsMassNeedsACompliantJoint) {
  EXPECT_THROW(MinimalModel(builtin("ur5"), ComplianceSpec{{}, {}, true}), InputError);
  const MinimalModel mm(builtin("ur5"), ComplianceSpec{{1}, {}, true});  // no payload given: it starts at 0 kg
  const std::optional<Eigen::VectorXd> eta = mm.eta_of(builtin("ur5"));
  ASSERT_TRUE(eta);
  EXPECT_EQ((*eta)[mm.payload_mass_parameter()], 0.0);
}

TEST(ElasticMinimalModel, RefusesAJointTwiceOrOutOfRange) {
  const Model m = builtin("ur5");
  EXPECT_THROW(MinimalModel(m, ComplianceSpec{{1, 1}, {}}), InputError);
  EXPECT_THROW(MinimalModel(m, ComplianceSpec{{6}, {}}), InputError);
  Model bad = m;
  bad.masses.push_back({7, 1.0, Vec3::Zero()});
  EXPECT_THROW(MinimalModel(bad, ComplianceSpec{{1}, {}}), InputError);
}

TEST(ElasticMinimalModel, LabelsItsCompliances) {
  const MinimalModel mm(builtin("ur5"), ComplianceSpec{{1, 2}, {}});
  EXPECT_EQ(mm.parameter_label(30), "joint 2 k");
  EXPECT_EQ(mm.parameter_label(31), "joint 3 k");
  EXPECT_EQ(mm.compliance_parameter(0), -1);
  EXPECT_TRUE(mm.parameters()[30].orientation);
}

}  // namespace compliance_test
}  // namespace poecal
