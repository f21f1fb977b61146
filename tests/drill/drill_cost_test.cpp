// The drill task's cost (eq. 16-17) and lift feasibility, against references computed
// here independently: the kinematic Hessian by hand, a recursive Newton-Euler pass over the
// URDF's joints and a two-link arm whose torques are written in closed form.
#include "drill/drill_cost.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot/kinematics.h"
#include "scene/loader.h"
#include "tasks/context.h"

namespace pgb {
namespace {

const std::string kIiwa = std::string(PGB_SOURCE_DIR) + "/scenes/robots/iiwa_bimanual.urdf";

RobotModel iiwa() { return RobotModel::fromUrdfFile(kIiwa, "iiwa_base", "right_hand_grasp"); }

VecX q7(double a, double b, double c, double d, double e, double f, double g) {
  VecX v(7);
  v << a, b, c, d, e, f, g;
  return v;
}

// A few configurations: the drill low over the table, a bent arm, a stretched one.
std::vector<VecX> configurations() {
  return {q7(0.1, 0.9, -0.2, -1.3, 0.3, 1.0, 0.4), q7(-0.5, 0.4, 0.7, -1.9, -0.6, 0.8, -1.1),
          q7(0.3, 1.3, 0.1, -0.4, 0.2, 0.5, 0.0)};
}

DrillCostParams drillParams() {
  DrillCostParams p;
  p.mass_kg = 1.8;
  p.com_in_tip = Vec3(0.0, 0.08, 0.115);  // the drill_01 grasp: T_g's translation
  p.start = Pose2{0.75, -0.3, 0.0};
  return p;
}

// d u_f / d q from the kinematic Hessian, by hand: tau_i = a_i . ((p - o_i) x F), so with
// revolute joints d tau_i / d q_k = ((a_k x a_i) x (p - o_i)) . F + (a_i x (a_k x (p - o_i))) . F
// for k < i (joint k turns axis i and the lever), a_i x (a_k x (p - o_k)) . F for k >= i (only
// the point moves); grad u_f = 2 sum_i tau_i d tau_i / d q.
VecX analyticTorqueGradient(const RobotModel& m, const KinematicsData& d, const Vec3& p,
                            const Vec3& F) {
  const int n = m.dof();
  VecX tau(n), g = VecX::Zero(n);
  for (int i = 0; i < n; ++i) tau[i] = d.axes_world[i].cross(p - d.origins_world[i]).dot(F);
  for (int k = 0; k < n; ++k) {
    const Vec3& ak = d.axes_world[k];
    for (int i = 0; i < n; ++i) {
      const Vec3& ai = d.axes_world[i];
      const Vec3 r = p - d.origins_world[i];
      double dtau;
      if (k < i)
        dtau = ak.cross(ai).cross(r).dot(F) + ai.cross(ak.cross(r)).dot(F);
      else
        dtau = ai.cross(ak.cross(p - d.origins_world[k])).dot(F);
      g[k] += 2.0 * tau[i] * dtau;
    }
  }
  return g;
}

TEST(DrillCost, TorqueCostIsTheSumOfSquaredTorquesOfTheDrillsWeight) {
  const RobotModel m = iiwa();
  KinematicsData d(m);
  const DrillCostParams p = drillParams();
  for (const VecX& q : configurations()) {
    forwardKinematics(m, d, q);
    const Vec3 com = linkPose(m, d, m.tipLink()) * p.com_in_tip;
    // The payload's share of the holding torques, from the general gravity routine.
    const VecX tau = gravityTorques(m, d, p.mass_kg, com) - gravityTorques(m, d, 0.0);
    EXPECT_NEAR(drillTorqueCost(m, d, p), tau.squaredNorm(), 1e-9 * tau.squaredNorm());
    EXPECT_GT(tau.squaredNorm(), 1.0);
  }
}

// The finite-difference gradient of u_f (the paper's method) against the analytic one and
// against central differences of other step sizes.
TEST(DrillCost, TorqueGradientMatchesTheKinematicHessian) {
  const RobotModel m = iiwa();
  KinematicsData d(m), scratch(m);
  const DrillCostParams p = drillParams();
  const Vec3 F(0, 0, -p.mass_kg * p.gravity);
  for (const VecX& q : configurations()) {
    forwardKinematics(m, d, q);
    const Vec3 com = linkPose(m, d, m.tipLink()) * p.com_in_tip;
    const VecX exact = analyticTorqueGradient(m, d, com, F);
    ASSERT_GT(exact.norm(), 1.0);
    for (double h : {1e-3, 1e-4, 1e-5}) {
      const VecX fd = drillTorqueCostGradient(m, scratch, q, p, h);
      // Central differences: truncation error ~ h^2 |u'''|.
      const double tol = (h >= 1e-3 ? 1e-4 : 1e-6) * exact.norm();
      EXPECT_LT((fd - exact).norm(), tol)
          << "h = " << h << "\nfd " << fd.transpose() << "\nexact " << exact.transpose();
    }
  }
}

// Central differences of a scalar function of q.
template <class Fn>
VecX numeric(Fn f, VecX q, double h) {
  VecX g(q.size());
  for (int j = 0; j < q.size(); ++j) {
    const double v = q[j];
    q[j] = v + h;
    const double a = f(q);
    q[j] = v - h;
    const double b = f(q);
    q[j] = v;
    g[j] = (a - b) / (2 * h);
  }
  return g;
}

TEST(DrillCost, DistanceCostAndItsLiftedGradient) {
  const RobotModel m = iiwa();
  KinematicsData d(m), scratch(m), probe(m);
  DrillCostParams p = drillParams();
  p.beta_f = 0.0;
  p.beta_d = 3.0;
  const Iso3 grasp = makePose(Vec3(0, 0.08, 0.115), Eigen::Quaterniond(0, 0.7071068, 0.7071068, 0));
  const DrillStartCost cost(p);
  // The planar value is the (smoothed) distance in the plane.
  Eigen::Vector3d g3;
  const double u = cost.value(Pose2{0.75 + 0.3, -0.3 - 0.4, 1.0}, &g3);
  EXPECT_NEAR(u, 3.0 * (std::sqrt(0.25 + 1e-6) - 1e-3), 1e-12);
  EXPECT_NEAR(g3.x(), 3.0 * 0.3 / std::sqrt(0.25 + 1e-6), 1e-12);
  EXPECT_NEAR(g3.y(), -3.0 * 0.4 / std::sqrt(0.25 + 1e-6), 1e-12);
  EXPECT_EQ(g3.z(), 0.0);
  for (const VecX& q : configurations()) {
    forwardKinematics(m, d, q);
    VecX g;
    cost.valueAtStart(m, d, scratch, m.tipLink(), grasp, &g);
    const auto f = [&](const VecX& x) {
      forwardKinematics(m, probe, x);
      return cost.valueAtStart(m, probe, scratch, m.tipLink(), grasp, nullptr);
    };
    const VecX fd = numeric(f, q, 1e-6);
    ASSERT_GT(fd.norm(), 0.1);
    EXPECT_LT((g - fd).norm(), 1e-6 * fd.norm()) << g.transpose() << "\n" << fd.transpose();
  }
}

TEST(DrillCost, FullStartCostGradientAndParts) {
  const RobotModel m = iiwa();
  KinematicsData d(m), scratch(m), probe(m);
  DrillCostParams p = drillParams();
  p.beta_f = 0.01;
  p.beta_d = 2.0;
  const Iso3 grasp = makePose(Vec3(0, 0.08, 0.115), Eigen::Quaterniond(0, 0.7071068, 0.7071068, 0));
  const DrillStartCost cost(p);
  for (const VecX& q : configurations()) {
    forwardKinematics(m, d, q);
    VecX g;
    const double u = cost.valueAtStart(m, d, scratch, m.tipLink(), grasp, &g);
    const DrillCostParts parts = cost.parts(m, d, grasp);
    EXPECT_NEAR(u, parts.total, 1e-9 * u);
    EXPECT_NEAR(parts.total, 0.01 * parts.u_f + 2.0 * parts.u_d, 1e-12 * parts.total);
    const auto f = [&](const VecX& x) {
      forwardKinematics(m, probe, x);
      return cost.valueAtStart(m, probe, scratch, m.tipLink(), grasp, nullptr);
    };
    const VecX fd = numeric(f, q, 1e-5);
    EXPECT_LT((g - fd).norm(), 1e-5 * fd.norm());
  }
}

// Recursive Newton-Euler, static case (zero velocity and acceleration): forward pass of the
// joint frames from the URDF joints' origins and axes (Rodrigues), backward pass of the
// forces and moments each subtree exerts; tau_k = axis_k . n_k.
VecX rneaStatic(const RobotModel& m, const VecX& q, double payload_kg, const Vec3& payload_in_tip,
                double g) {
  const int n = m.dof();
  std::vector<Iso3> frame(static_cast<size_t>(n) + 1);
  frame[0] = m.basePose();
  std::vector<Vec3> axis(static_cast<size_t>(n)), origin(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const JointInfo& j = m.joints()[static_cast<size_t>(k)];
    const Iso3 T = frame[static_cast<size_t>(k)] * j.origin;
    axis[static_cast<size_t>(k)] = T.linear() * j.axis;
    origin[static_cast<size_t>(k)] = T.translation();
    const Vec3 w = j.axis.normalized();
    Mat3 W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    Iso3 R = Iso3::Identity();
    R.linear() = Mat3::Identity() + std::sin(q[k]) * W + (1 - std::cos(q[k])) * W * W;
    frame[static_cast<size_t>(k) + 1] = T * R;
  }
  // Per frame: the weight (force the arm must hold, + up) and the point it acts at, summed
  // as a force and a moment about the world origin.
  std::vector<Vec3> f(static_cast<size_t>(n) + 1, Vec3::Zero()), mo(f);
  for (const LinkInfo& l : m.links()) {
    if (l.frame == 0) continue;
    const Vec3 c = frame[static_cast<size_t>(l.frame)] * (l.offset * l.com);
    const Vec3 w(0, 0, l.mass * g);
    f[static_cast<size_t>(l.frame)] += w;
    mo[static_cast<size_t>(l.frame)] += c.cross(w);
  }
  const LinkInfo& tip = m.link(m.tipLink());
  const Vec3 pc = frame[static_cast<size_t>(tip.frame)] * (tip.offset * payload_in_tip);
  f[static_cast<size_t>(tip.frame)] += Vec3(0, 0, payload_kg * g);
  mo[static_cast<size_t>(tip.frame)] += pc.cross(Vec3(0, 0, payload_kg * g));
  // Backward: subtree force F_k and moment N_k about the origin; about joint k's origin the
  // moment is N_k - o_k x F_k.
  VecX tau(n);
  Vec3 F = Vec3::Zero(), N = Vec3::Zero();
  for (int k = n; k >= 1; --k) {
    F += f[static_cast<size_t>(k)];
    N += mo[static_cast<size_t>(k)];
    const Vec3& o = origin[static_cast<size_t>(k) - 1];
    tau[k - 1] = axis[static_cast<size_t>(k) - 1].dot(N - o.cross(F));
  }
  return tau;
}

TEST(LiftTorques, MatchRecursiveNewtonEulerOnTheIiwa) {
  const RobotModel m = iiwa();
  KinematicsData d(m);
  const DrillCostParams p = drillParams();
  for (const VecX& q : configurations()) {
    forwardKinematics(m, d, q);
    const VecX tau = liftTorques(m, d, p);
    const VecX ref = rneaStatic(m, q, p.mass_kg, p.com_in_tip, p.gravity);
    EXPECT_LT((tau - ref).cwiseAbs().maxCoeff(), 1e-9) << tau.transpose() << "\n"
                                                       << ref.transpose();
    EXPECT_GT(ref.cwiseAbs().maxCoeff(), 10.0);  // the shoulder holds the whole arm
  }
}

// Two links in a vertical plane, joints about the world -y so that q = 0 points along +x and
// q > 0 raises the arm; links of 0.5 m and 0.4 m (to the tool), masses 3 kg and 2 kg with
// their centres at 0.2 m and 0.15 m, the drill (M) at the tool: tau_2 = g (m2 c2 + M l2) cos(q1 +
// q2), tau_1 = tau_2 + g (m1 c1 + (m2 + M) l1) cos q1.
std::string twoLinkUrdf(double effort1, double effort2) {
  const std::string e1 = std::to_string(effort1), e2 = std::to_string(effort2);
  return "<robot name=\"two\"><link name=\"base\"/>"
         "<link name=\"l1\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"3\"/>"
         "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
         "</inertial></link>"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/>"
         "<origin xyz=\"0 0 1\" rpy=\"0 0 0\"/><axis xyz=\"0 -1 0\"/>"
         "<limit lower=\"-3\" upper=\"3\" effort=\"" +
         e1 +
         "\" velocity=\"1\"/></joint>"
         "<link name=\"l2\"><inertial><origin xyz=\"0.15 0 0\"/><mass value=\"2\"/>"
         "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
         "</inertial></link>"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/>"
         "<origin xyz=\"0.5 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 -1 0\"/>"
         "<limit lower=\"-3\" upper=\"3\" effort=\"" +
         e2 +
         "\" velocity=\"1\"/></joint>"
         "<link name=\"tool\"/><joint name=\"jt\" type=\"fixed\"><parent link=\"l2\"/>"
         "<child link=\"tool\"/><origin xyz=\"0.4 0 0\"/></joint></robot>";
}

TEST(LiftTorques, TwoLinkArmByHand) {
  const RobotModel m = RobotModel::fromUrdfString(twoLinkUrdf(50, 20), "base", "tool");
  KinematicsData d(m);
  DrillCostParams p;
  p.mass_kg = 1.5;
  p.com_in_tip = Vec3::Zero();  // at the tool, 0.4 m beyond joint 2
  const double g = p.gravity, M = p.mass_kg;
  for (double q1 : {0.0, 0.4, -0.7, 1.2})
    for (double q2 : {0.0, -0.5, 0.9}) {
      VecX q(2);
      q << q1, q2;
      forwardKinematics(m, d, q);
      const VecX tau = liftTorques(m, d, p);
      const double t2 = g * (2 * 0.15 + M * 0.4) * std::cos(q1 + q2);
      const double t1 = t2 + g * (3 * 0.2 + (2 + M) * 0.5) * std::cos(q1);
      EXPECT_NEAR(tau[0], t1, 1e-9);
      EXPECT_NEAR(tau[1], t2, 1e-9);
    }
}

TEST(LiftTorques, FeasibilityFlagsTorquesBeyondTheLimits) {
  // Joint 1 may give 30 N m, joint 2 20 N m.
  const RobotModel m = RobotModel::fromUrdfString(twoLinkUrdf(30, 20), "base", "tool");
  KinematicsData d(m);
  DrillCostParams p;
  p.mass_kg = 1.5;
  MatX traj(3, 2);
  traj << 1.5, 0.0,  // nearly upright: small torques
      0.8, 0.2,      // tilted
      1.2, 0.0;
  TorqueCheck ok = checkLiftTorques(m, d, traj, p);
  EXPECT_TRUE(ok.feasible);
  EXPECT_GT(ok.max_ratio, 0.0);
  EXPECT_LE(ok.max_ratio, 1.0);
  // Add a horizontal waypoint: joint 1 needs g (0.6 + 1.75 + 0.3 + 0.6) = 31.9 N m > 30.
  MatX lift(4, 2);
  lift << traj, MatX::Zero(1, 2);
  const TorqueCheck bad = checkLiftTorques(m, d, lift, p);
  EXPECT_FALSE(bad.feasible);
  EXPECT_EQ(bad.waypoint, 3);
  EXPECT_EQ(bad.joint, 0);
  EXPECT_NEAR(bad.torque, 9.81 * (0.6 + 1.75 + 0.3 + 0.6), 1e-9);
  EXPECT_NEAR(bad.max_ratio, bad.torque / 30.0, 1e-12);
  // The same lift passes with a light enough drill, and fails a derated limit.
  p.mass_kg = 0.5;
  EXPECT_TRUE(checkLiftTorques(m, d, lift, p).feasible);
  EXPECT_FALSE(checkLiftTorques(m, d, lift, p, 0.5).feasible);
}

}  // namespace
}  // namespace pgb
