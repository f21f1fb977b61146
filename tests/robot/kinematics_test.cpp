#include "robot/kinematics.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"
#include "test_urdfs.h"

namespace pgb {
namespace {

using testing::dhArmUrdf;
using testing::dhForward;
using testing::wamDh;

RobotModel wamModel() { return RobotModel::fromUrdfString(dhArmUrdf(wamDh()), "mount", "flange"); }

VecX randomQ(const RobotModel& m, Rng& rng) {
  VecX q(m.dof());
  for (int i = 0; i < m.dof(); ++i) q[i] = rng.uniform(m.lowerLimits()[i], m.upperLimits()[i]);
  return q;
}

TEST(RobotModel, ChainLimitsAndLinks) {
  const RobotModel m = wamModel();
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.joints()[0].name, "j1");
  EXPECT_EQ(m.joints()[6].name, "j7");
  EXPECT_DOUBLE_EQ(m.joints()[3].effort, 30.0);
  EXPECT_DOUBLE_EQ(m.joints()[3].velocity, 2.0);
  EXPECT_DOUBLE_EQ(m.lowerLimits()[2], -2.5);
  EXPECT_EQ(m.link(m.linkIndex("link3")).frame, 3);
  EXPECT_EQ(m.link(m.linkIndex("flange")).frame, 7);
  // The finger hangs from the flange through a joint that is not in the chain.
  EXPECT_EQ(m.link(m.linkIndex("finger")).frame, 7);
  EXPECT_EQ(m.link(m.linkIndex("world_link")).frame, 0);
  EXPECT_EQ(m.linkIndex("nope"), -1);
  EXPECT_TRUE(m.adjacent(m.linkIndex("link3"), m.linkIndex("link4")));
  EXPECT_FALSE(m.adjacent(m.linkIndex("link2"), m.linkIndex("link5")));
}

TEST(RobotModel, BadUrdfInputsAreNamed) {
  const std::string xml = dhArmUrdf(wamDh());
  try {
    RobotModel::fromUrdfString(xml, "mount", "hand", "arm.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "arm.urdf: tip_link: expected a link of the URDF, got 'hand'");
  }
  try {
    RobotModel::fromUrdfString(xml, "link4", "link2", "arm.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "arm.urdf: tip_link: expected a link below 'link4', got 'link2'");
  }
  EXPECT_THROW(RobotModel::fromUrdfString("<robot", "a", "b"), InputError);
  EXPECT_THROW(RobotModel::fromUrdfFile("/nonexistent.urdf", "a", "b"), InputError);
}

// FK of the flange against the standard DH product, computed independently.
TEST(Kinematics, FlangeMatchesStandardDh) {
  const RobotModel m = wamModel();
  KinematicsData d(m);
  Rng rng(1);
  for (int t = 0; t < 200; ++t) {
    const VecX q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    const Iso3 fk = linkPose(m, d, m.linkIndex("flange"));
    const Iso3 dh = dhForward(wamDh(), q);
    EXPECT_LT((fk.translation() - dh.translation()).norm(), 1e-12);
    EXPECT_LT((fk.linear() - dh.linear()).norm(), 1e-12);
  }
}

TEST(Kinematics, BasePoseMovesEverything) {
  RobotModel m = wamModel();
  const Iso3 base = makePose(0.3, -0.2, 1.0, 0.1, 0.2, 0.3);
  m.setBasePose(base);
  KinematicsData d(m);
  Rng rng(2);
  const VecX q = randomQ(m, rng);
  forwardKinematics(m, d, q);
  const Iso3 expected = base * dhForward(wamDh(), q);
  EXPECT_LT((linkPose(m, d, m.linkIndex("flange")).matrix() - expected.matrix()).norm(), 1e-12);
}

// The 6-D frame Jacobian against central differences of FK.
TEST(Kinematics, FrameJacobianMatchesCentralDifferences) {
  RobotModel m = wamModel();
  m.setBasePose(makePose(0.1, 0.2, 0.3, 0.4, -0.2, 1.0));
  KinematicsData d(m);
  Rng rng(3);
  const Iso3 offset = makePose(0.02, -0.03, 0.1, 0.3, 0.2, 0.1);
  for (const char* link : {"flange", "link4", "finger"}) {
    for (int t = 0; t < 20; ++t) {
      const VecX q = randomQ(m, rng);
      forwardKinematics(m, d, q);
      const int li = m.linkIndex(link);
      const auto J = frameJacobian(m, d, li, offset);
      const Iso3 T0 = linkPose(m, d, li) * offset;
      const double h = 1e-6;
      for (int k = 0; k < m.dof(); ++k) {
        VecX qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        forwardKinematics(m, d, qp);
        const Iso3 Tp = linkPose(m, d, li) * offset;
        forwardKinematics(m, d, qm);
        const Iso3 Tm = linkPose(m, d, li) * offset;
        const Vec3 v = (Tp.translation() - Tm.translation()) / (2 * h);
        const Vec3 w = rotationLog(Tp.linear() * Tm.linear().transpose()) / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, k) - v).norm(), 1e-7) << link << " joint " << k;
        EXPECT_LT((J.block<3, 1>(3, k) - w).norm(), 1e-7) << link << " joint " << k;
      }
      (void)T0;
    }
  }
}

TEST(Kinematics, PointJacobianMatchesCentralDifferences) {
  const RobotModel m = wamModel();
  KinematicsData d(m);
  Rng rng(4);
  Eigen::Matrix3Xd J;
  const Vec3 local(0.05, -0.02, 0.04);
  for (int frame = 1; frame <= 7; ++frame) {
    const VecX q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    pointJacobian(m, d, frame, d.frames[static_cast<size_t>(frame)] * local, J);
    const double h = 1e-6;
    for (int k = 0; k < m.dof(); ++k) {
      VecX qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      forwardKinematics(m, d, qp);
      const Vec3 pp = d.frames[static_cast<size_t>(frame)] * local;
      forwardKinematics(m, d, qm);
      const Vec3 pm = d.frames[static_cast<size_t>(frame)] * local;
      EXPECT_LT((J.col(k) - (pp - pm) / (2 * h)).norm(), 1e-7);
    }
  }
}

// Gravity torques are the gradient of the potential energy sum m g z_com: check by differences.
TEST(Kinematics, GravityTorquesAreThePotentialGradient) {
  const RobotModel m = wamModel();
  KinematicsData d(m);
  Rng rng(5);
  const Vec3 payload_local(0.0, 0.0, 0.12);
  const double payload = 1.8;
  const auto potential = [&](const VecX& q) {
    forwardKinematics(m, d, q);
    double V = 0;
    for (int i = 0; i < static_cast<int>(m.links().size()); ++i) {
      const LinkInfo& l = m.link(i);
      V += l.mass * 9.81 * (linkPose(m, d, i) * l.com).z();
    }
    return V + payload * 9.81 * (d.frames[7] * payload_local).z();
  };
  for (int t = 0; t < 20; ++t) {
    const VecX q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    const VecX tau = gravityTorques(m, d, payload, d.frames[7] * payload_local);
    const double h = 1e-6;
    for (int k = 0; k < m.dof(); ++k) {
      VecX qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      EXPECT_NEAR(tau[k], (potential(qp) - potential(qm)) / (2 * h), 1e-5);
    }
  }
}

// Two-link planar arm in a vertical plane, by hand: tau1 = g (m1 l1c + m2 l1) cos q1 + ...
TEST(Kinematics, GravityTorquesTwoLinkByHand) {
  const std::string xml = R"(<robot name="two">
    <link name="base"/>
    <link name="l1"><inertial><origin xyz="0.25 0 0"/><mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    <link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="1.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
      <axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
    <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
      <origin xyz="0.5 0 0"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  </robot>)";
  const RobotModel m = RobotModel::fromUrdfString(xml, "base", "l2");
  KinematicsData d(m);
  const double g = 9.81, q1 = 0.4, q2 = -0.7;
  VecX q(2);
  q << q1, q2;
  forwardKinematics(m, d, q);
  const VecX tau = gravityTorques(m, d);
  // Rotation about -y lifts +x towards +z: z1 = 0.25 sin q1, z2 = 0.5 sin q1 + 0.2 sin(q1 + q2).
  const double t2 = 1.5 * g * 0.2 * std::cos(q1 + q2);
  const double t1 = 2 * g * 0.25 * std::cos(q1) + 1.5 * g * 0.5 * std::cos(q1) + t2;
  EXPECT_NEAR(tau[0], t1, 1e-12);
  EXPECT_NEAR(tau[1], t2, 1e-12);
}

}  // namespace
}  // namespace pgb
