// Holding the drill on HERB's WAM (drill/drill_holding.h): the gravity torques against a hand
// computation from the URDF's published masses, the holding ratio against the effort limits,
// and the brute-force torque optimum against a re-evaluation of what it returns.
#include "drill/drill_holding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot/kinematics.h"
#include "scene/loader.h"

namespace pgb {
namespace {

const std::string kHerb = std::string(PGB_SOURCE_DIR) + "/scenes/robots/herb.urdf";

VecX shoulderForward() {
  // j2 = pi/2 turns the straight, upright arm about the shoulder's horizontal axis (world +y)
  // until it points forward (+x), level with the shoulder.
  VecX q = VecX::Zero(7);
  q[1] = M_PI / 2;
  return q;
}

// Joint 2's torque with the arm level and straight, by hand: g times the sum of mass x lever,
// each lever the centre of mass's height above the shoulder in the upright arm (q = 0), from
// the URDF's inertial origins (Barrett AC-02) and its DH offsets (d3 = 0.55, d5 = 0.3, the
// flange 0.06 beyond joint 7's origin, the palm 0.045 and the finger pads 0.135 from it).
double shoulderTorqueByHand(double payload_kg) {
  const double g = 9.81;
  const double flange = 0.55 + 0.3 + 0.06;
  const double sum = 3.87493756 * 0.0154211401              // link 2 (local -y is world z)
                     + 1.80228141 * 0.3424923001            // link 3
                     + 2.40016804 * (0.55 + 0.1327166201)   // link 4 (local -y is world z)
                     + 0.12376019 * (0.55 + 0.2948878311)   // link 5
                     + 0.41797364 * (0.85 + 0.02468336041)  // link 6 (local -y is world z)
                     + 0.06864753 * (0.85 + 0.05676448665)  // link 7
                     + 0.001 * flange                       // flange
                     + 0.9 * (flange + 0.045)               // palm
                     + 3 * 0.1 * (flange + 0.085 + 0.05)    // three fingers
                     + 0.001 * (flange + 0.135)             // grasp frame
                     + payload_kg * (flange + 0.135);       // payload at the grasp frame
  return g * sum;
}

// Joints 4 and 6 (the elbow and the wrist's pitch) turn about axes parallel to joint 2's in
// this configuration, 0.55 m and 0.85 m out along the arm: the same sum over the links beyond
// them, each lever the height above that joint in the upright arm.
double elbowTorqueByHand(double payload_kg) {
  const double g = 9.81, flange = 0.3 + 0.06;
  return g * (2.40016804 * 0.1327166201 + 0.12376019 * 0.2948878311 +
              0.41797364 * (0.3 + 0.02468336041) + 0.06864753 * (0.3 + 0.05676448665) +
              0.001 * flange + 0.9 * (flange + 0.045) + 0.3 * (flange + 0.135) +
              (0.001 + payload_kg) * (flange + 0.135));
}

double wristTorqueByHand(double payload_kg) {
  const double g = 9.81, flange = 0.06;
  return g * (0.41797364 * 0.02468336041 + 0.06864753 * 0.05676448665 + 0.001 * flange +
              0.9 * (flange + 0.045) + 0.3 * (flange + 0.135) +
              (0.001 + payload_kg) * (flange + 0.135));
}

TEST(DrillHolding, WamGravityTorquesEqualAHandComputation) {
  const RobotModel m = RobotModel::fromUrdfFile(kHerb, "herb_base", "right_hand_grasp");
  ASSERT_EQ(m.dof(), 7);
  KinematicsData d(m);
  forwardKinematics(m, d, shoulderForward());
  const Vec3 grasp = linkPose(m, d, m.tipLink()).translation();
  for (double payload : {0.0, 3.0}) {
    const VecX tau = gravityTorques(m, d, payload, grasp);
    EXPECT_NEAR(std::abs(tau[1]), shoulderTorqueByHand(payload), 1e-9) << payload << " kg";
    EXPECT_NEAR(std::abs(tau[3]), elbowTorqueByHand(payload), 1e-9) << payload << " kg";
    EXPECT_NEAR(std::abs(tau[5]), wristTorqueByHand(payload), 1e-9) << payload << " kg";
    EXPECT_NEAR(tau[0], 0.0, 1e-9);  // joint 1's axis is vertical: gravity has no moment on it
  }
  // Barrett's continuous limits through the drive ratios: 42.09 N m at the shoulder, 26.82 at
  // the elbow, 3.37 at the wrist. Level and straight, the arm holds itself (39.5 N m at the
  // shoulder) but not a 3 kg tool besides; the wrist is the first to give out.
  const VecX effort = m.effortLimits();
  EXPECT_NEAR(effort[1], 42.09, 0.01);
  EXPECT_NEAR(effort[3], 26.82, 0.01);
  EXPECT_NEAR(effort[5], 3.37, 0.01);
  EXPECT_LT(shoulderTorqueByHand(0.0), effort[1]);
  EXPECT_GT(shoulderTorqueByHand(3.0), effort[1]);
  DrillCostParams p;
  p.mass_kg = 3.0;
  p.com_in_tip = Vec3::Zero();
  // The other joints' axes lie along the arm; their torques come from millimetre offsets.
  const double largest =
      std::max({shoulderTorqueByHand(3.0) / effort[1], elbowTorqueByHand(3.0) / effort[3],
                wristTorqueByHand(3.0) / effort[5]});
  EXPECT_NEAR(holdingRatio(m, d, shoulderForward(), p), largest, 1e-9);
}

// The ratio is the largest share of an effort limit, from gravityTorques directly.
TEST(DrillHolding, HoldingRatioIsTheLargestShareOfALimit) {
  const RobotModel m = RobotModel::fromUrdfFile(kHerb, "herb_base", "right_hand_grasp");
  KinematicsData d(m);
  DrillCostParams p;
  p.mass_kg = 2.5;
  p.com_in_tip = Vec3(0.0, 0.08, 0.115);
  VecX q(7);
  q << 0.3, 0.9, -0.2, 1.6, 0.4, -0.7, 0.5;
  forwardKinematics(m, d, q);
  const VecX tau = gravityTorques(m, d, p.mass_kg, linkPose(m, d, m.tipLink()) * p.com_in_tip);
  double expected = 0.0;
  for (int j = 0; j < 7; ++j) expected = std::max(expected, std::abs(tau[j]) / m.effortLimits()[j]);
  EXPECT_NEAR(holdingRatio(m, d, q, p), expected, 1e-12);
}

// What the brute force returns holds: its grasp puts the drill at the reported pose, free of
// collision, with the reported u_f; a pure rotation keeps o_s's x, y; the whole grid's optimum
// is no worse than the rotation's (the grid's headings at o_s are poses of the grid only when
// o_s lies on it, so the rotation is checked against its own value).
TEST(DrillHolding, TheBruteForceOptimumIsWhatItSays) {
  Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/drill_04.yaml");
  const TaskContext ctx(std::move(scene), ContextOptions{});
  SurfacePoint at;
  at.free = Vec3(0.05, -0.1, 0.4);
  const Pose2 start = planarOf(surfacePose(ctx.scene(), at));
  const DrillCostParams p = drillParamsOf(ctx, start);
  HoldingOptions h;
  h.attempts = 2;
  const TorqueOptimum all = bruteForceTorqueOptimum(ctx, p, 0.1, M_PI / 2, h, 7);
  const TorqueOptimum turn = bruteForceTorqueOptimum(ctx, p, 0.1, M_PI / 2, h, 7, &at);
  EXPECT_EQ(turn.cells, 5);  // -pi, -pi/2, 0, pi/2, pi
  ASSERT_GT(all.graspable, 0);
  ASSERT_GT(turn.graspable, 0);
  EXPECT_NEAR(turn.pose.x, start.x, 1e-12);
  EXPECT_NEAR(turn.pose.y, start.y, 1e-12);
  KinematicsData d(ctx.model());
  for (const TorqueOptimum* o : {&all, &turn}) {
    const VecX& q = o->holding.q_min_u_f;
    const Iso3 object = ctx.objectPose(q, d);
    const Iso3 expected = surfacePose(ctx.scene(), o->point);
    EXPECT_LT((object.translation() - expected.translation()).norm(), 1e-3);
    EXPECT_FALSE(ctx.checker().check(q, d).collision);
    forwardKinematics(ctx.model(), d, q);
    EXPECT_NEAR(drillTorqueCost(ctx.model(), d, p), o->holding.min_u_f, 1e-9);
    EXPECT_LE(o->holding.min_ratio, holdingRatio(ctx.model(), d, q, p) + 1e-12);
  }
}

}  // namespace
}  // namespace pgb
