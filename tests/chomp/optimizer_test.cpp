// End-to-end behaviour of the optimizer against independent solutions.
#include <gtest/gtest.h>

#include <limits>

#include "chomp/start_projection.h"
#include "chomp_fixture.h"
#include "core/error.h"
#include "core/rng.h"
#include "world/collision_checker.h"

namespace pgb {
namespace {

using testing::chompArm;
using testing::vec7;

// A level surface through the object pose at q_s: the grasp is chosen so that the object is
// level there, heading 0, at world height z of the flange.
struct SurfaceSetup {
  RobotModel model = chompArm();
  std::vector<BodySphere> spheres = testing::armSpheres(model);
  VecX qs = vec7(0.3, 0.7, -0.2, 1.4, 0.1, 0.6, 0.2);
  VecX goal = vec7(-0.4, 0.2, 0.3, 0.8, -0.3, 0.4, -0.2);
  StartConstraint constraint;
  Iso3 level = Iso3::Identity();
  SurfaceSetup() {
    KinematicsData d(model);
    forwardKinematics(model, d, qs);
    const Iso3 tip = linkPose(model, d, model.tipLink());
    level = Iso3::Identity();
    level.translation() = tip.translation();
    constraint.grasp = tip.inverse() * level;
    constraint.frame = makePose(0, 0, tip.translation().z());
    constraint.select = {false, false, true, true, true, false};  // drill: z, roll, pitch
  }
  ChompProblem problem() const {
    ChompProblem p;
    p.model = &model;
    p.spheres = &spheres;
    p.goal = goal;
    p.constraint = constraint;
    return p;
  }
};

ChompOptions quiet() {
  ChompOptions o;
  o.self_weight = 0.0;
  return o;
}

TEST(ChompOptions, DefaultsValidateAndBadFieldsAreNamed) {
  EXPECT_NO_THROW(ChompOptions().validate());
  ChompOptions o;
  o.lambda = -1;
  try {
    o.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda"), std::string::npos) << e.what();
  }
  for (ChompStatus s : {ChompStatus::Converged, ChompStatus::Timeout, ChompStatus::Numerical})
    EXPECT_EQ(chompStatusFromString(toString(s)), s);
}

TEST(Chomp, FreeSpacePlainChompConvergesToTheStraightLine) {
  const RobotModel model = chompArm();
  const auto spheres = testing::armSpheres(model);
  ChompProblem p;
  p.model = &model;
  p.spheres = &spheres;
  const VecX a = vec7(0.2, 0.3, 0, 1.0, 0, 0.5, 0), b = vec7(-0.5, 0.6, 0.4, 1.5, 0.3, 0.2, 1);
  p.goal = b;
  ChompOptions o = quiet();
  o.lambda = 5;
  o.max_iterations = 400;
  o.relative_tolerance = 1e-14;
  const ChompResult r = optimizeTrajectory(p, o, testing::curvedTrajectory(a, b, 101, 0.3));
  const MatX line = straightLineTrajectory(a, b, 101);
  EXPECT_LT((r.trajectory - line).cwiseAbs().maxCoeff(), 1e-6) << toString(r.status);
  EXPECT_NEAR(r.costs.smoothness, 0.5 * (a - b).squaredNorm(), 1e-9);
  for (size_t k = 1; k < r.cost_history.size(); ++k)
    EXPECT_LE(r.cost_history[k], r.cost_history[k - 1] + 1e-12);
}

TEST(Chomp, ProjectionReachesTheSurfaceFromRandomStarts) {
  SurfaceSetup s;
  const ChompProblem p = s.problem();
  ChompOptions o = quiet();
  ChompWorkspace ws(p, o);
  Rng rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    VecX q0 = s.qs;
    for (int j = 0; j < 7; ++j) q0[j] += rng.uniform(-0.3, 0.3);
    MatX xi = straightLineTrajectory(q0, s.goal, o.n_points);
    const double res = enforceConstraints(ws, xi);
    KinematicsData d(s.model);
    forwardKinematics(s.model, d, xi.row(0).transpose());
    EXPECT_LE(constraintResidual(s.model, d, s.constraint), 1e-6) << "trial " << trial;
    EXPECT_LE(res, 1e-6);
    EXPECT_EQ(xi.row(o.n_points - 1), s.goal.transpose());
  }
}

// The informed start's correction (correctOffsetWithinLimits): from starts off the surface
// with one joint at its limit, where the plain Newton correction leaves the limit in some
// trials, it ends on the surface and within the limits, both checked afresh.
TEST(Chomp, OffsetCorrectionWithinLimitsKeepsTheLimits) {
  SurfaceSetup s;
  const VecX& lo = s.model.lowerLimits();
  const VecX& hi = s.model.upperLimits();
  Rng rng(11);
  int plain_outside = 0, solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    MatX q = s.qs.transpose();
    for (int j = 0; j < 7; ++j) q(0, j) += rng.uniform(-0.2, 0.2);
    const int j = trial % 7;
    q(0, j) = trial % 2 == 0 ? hi[j] : lo[j];
    KinematicsData d(s.model);
    MatX plain = q;
    correctOffset(s.model, d, s.constraint, VecX::Ones(1), plain, 1e-10, 10);
    if (!s.model.withinLimits(plain.row(0).transpose(), 0.0)) ++plain_outside;
    if (!correctOffsetWithinLimits(s.model, d, s.constraint, 1e-10, 1e-6, q)) continue;
    ++solved;
    EXPECT_TRUE(s.model.withinLimits(q.row(0).transpose(), 0.0)) << "trial " << trial;
    KinematicsData fresh(s.model);
    forwardKinematics(s.model, fresh, q.row(0).transpose());
    EXPECT_LE(constraintResidual(s.model, fresh, s.constraint), 1e-6) << "trial " << trial;
  }
  EXPECT_GT(plain_outside, 0) << "no trial where the plain correction leaves a limit";
  EXPECT_GE(solved, 30);
}

// Free space, velocity metric, free start on the surface: the optimum is the straight line
// from the q_0 on the surface nearest the goal (smoothness = 1/2 |q_0 - goal|^2). The
// independent solve: SQP on min 1/2 |q - goal|^2 s.t. h(q) = 0 with a numerical Jacobian.
TEST(Chomp, FreeStartMatchesAnIndependentConstrainedSolve) {
  SurfaceSetup s;
  const ChompProblem p = s.problem();
  ChompOptions o = quiet();
  o.lambda = 1;
  o.max_iterations = 300;
  o.relative_tolerance = 1e-15;
  const ChompResult r = optimizeTrajectory(p, o, straightLineTrajectory(s.qs, s.goal, 101));
  ASSERT_NE(r.status, ChompStatus::Numerical);
  KinematicsData d(s.model);
  auto h = [&](const VecX& q) {
    forwardKinematics(s.model, d, q);
    const Vec6 p6 = constraintPose(s.model, d, s.constraint, nullptr);
    return Eigen::Vector3d(p6[2], p6[3], p6[4]);
  };
  VecX q = s.qs;
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix<double, 3, 7> C;
    for (int j = 0; j < 7; ++j) {
      VecX a = q, b = q;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      C.col(j) = (h(a) - h(b)) / 2e-6;
    }
    const Eigen::Matrix3d G = C * C.transpose();
    const VecX e = q - s.goal;
    q += -e + C.transpose() * G.ldlt().solve(C * e - h(q));
  }
  EXPECT_LT(h(q).norm(), 1e-9);
  EXPECT_LT((r.trajectory.row(0).transpose() - q).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((r.trajectory - straightLineTrajectory(q, s.goal, 101)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LE(r.constraint_residual, 1e-6);
}

TEST(Chomp, QuadraticStartCostMovesTheStartToItsMinimumOnTheSurface) {
  SurfaceSetup s;
  const Pose2 target{s.level.translation().x() + 0.06, s.level.translation().y() - 0.05, 0.25};
  const QuadraticStartCost cost(target, 1.0, 0.1);
  ChompProblem p = s.problem();
  p.start_cost = &cost;
  ChompOptions o = quiet();
  // Stiff start cost, step small enough for it: per iteration the start closes a fixed
  // fraction of its distance to the minimum (gain ~ weight |J|^2 / lambda < 1).
  o.start_cost_weight = 1e4;
  o.lambda = 1e4;
  o.max_iterations = 400;
  const ChompResult r = optimizeTrajectory(p, o, straightLineTrajectory(s.qs, s.goal, 101));
  KinematicsData d(s.model);
  forwardKinematics(s.model, d, r.trajectory.row(0).transpose());
  const Pose2 o0 = planarProjection(linkPose(s.model, d, s.model.tipLink()) * s.constraint.grasp);
  EXPECT_NEAR(o0.x, target.x, 2e-3);
  EXPECT_NEAR(o0.y, target.y, 2e-3);
  EXPECT_NEAR(o0.theta, target.theta, 2e-2);
  EXPECT_LE(r.constraint_residual, 1e-6);
}

TEST(Chomp, BoundedFreeCoordinateStopsAtItsBound) {
  SurfaceSetup s;
  // Book-like: only x is free along the edge, bounded to [-2, 2] cm; the cost pulls to +6 cm.
  s.constraint.select = {false, true, true, true, true, true};
  s.constraint.frame =
      makePose(s.level.translation().x(), s.level.translation().y(), s.level.translation().z());
  s.constraint.free_min = Vec3(-0.02, 0, 0);
  s.constraint.free_max = Vec3(0.02, 0, 0);
  const QuadraticStartCost cost({s.level.translation().x() + 0.06, s.level.translation().y(), 0},
                                1.0, 0.0);
  ChompProblem p = s.problem();
  p.start_cost = &cost;
  ChompOptions o = quiet();
  o.start_cost_weight = 1e4;
  o.lambda = 1e4;
  o.max_iterations = 200;
  const ChompResult r = optimizeTrajectory(p, o, straightLineTrajectory(s.qs, s.goal, 101));
  KinematicsData d(s.model);
  forwardKinematics(s.model, d, r.trajectory.row(0).transpose());
  const Vec6 p6 = constraintPose(s.model, d, s.constraint, nullptr);
  EXPECT_NEAR(p6[0], 0.02, 1e-4);  // at the bound, not at the cost minimum (0.06)
  EXPECT_LE(p6[0], 0.02 + 1e-8);
  EXPECT_LE(r.constraint_residual, 1e-6);
}

TEST(Chomp, JointLimitsHoldAtEveryIteration) {
  SurfaceSetup s;
  // A minimum far off pulls the arm into its limits; large steps make it overshoot them.
  const QuadraticStartCost cost({s.level.translation().x() - 0.8, 0.9, 2.5}, 1.0, 1.0);
  ChompProblem p = s.problem();
  p.start_cost = &cost;
  ChompOptions o = quiet();
  o.start_cost_weight = 1e3;
  o.lambda = 2;
  o.max_joint_step_rad = 0.0;  // uncapped steps, so that they overshoot the limits
  ChompWorkspace ws(p, o);
  // The seed bulges out of the limits in every joint.
  MatX xi = testing::curvedTrajectory(s.qs, s.goal, o.n_points, 2.0);
  enforceConstraints(ws, xi);
  ws.evaluate(xi, &ws.grad);
  const VecX lo = s.model.lowerLimits(), hi = s.model.upperLimits();
  int at_limit = 0;
  for (int it = 0; it < 60; ++it) {
    ASSERT_TRUE(xi.allFinite());
    for (int t = 0; t < xi.rows(); ++t)
      ASSERT_TRUE(s.model.withinLimits(xi.row(t).transpose(), 1e-12)) << "iteration " << it;
    at_limit += (xi.row(0).transpose() - lo).minCoeff() < 1e-3 ||
                (hi - xi.row(0).transpose()).minCoeff() < 1e-3;
    chompIteration(ws, xi);
  }
  EXPECT_GT(at_limit, 0) << "the test must drive the start against a limit";
}

TEST(Chomp, NonFiniteInputGivesNumericalStatus) {
  SurfaceSetup s;
  const ChompProblem p = s.problem();
  MatX seed = straightLineTrajectory(s.qs, s.goal, 101);
  seed(40, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(optimizeTrajectory(p, quiet(), seed).status, ChompStatus::Numerical);
  seed(40, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(optimizeTrajectory(p, quiet(), seed).status, ChompStatus::Numerical);
  ChompProblem bad = p;
  bad.goal[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(optimizeTrajectory(bad, quiet(), straightLineTrajectory(s.qs, s.goal, 101)).status,
            ChompStatus::Numerical);
}

}  // namespace
}  // namespace pgb
