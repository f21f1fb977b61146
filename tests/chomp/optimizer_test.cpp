// End-to-end behaviour of the optimizer against independent solutions.
#include <gtest/gtest.h>

#include <algorithm>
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
  o.max_start_step_m = 0.0;
  ChompWorkspace ws(p, o);
  // The seed bulges out of the limits in every joint.
  MatX xi = testing::curvedTrajectory(s.qs, s.goal, o.n_points, 2.0);
  ChompCosts costs = prepareIterations(ws, xi);
  const VecX lo = s.model.lowerLimits(), hi = s.model.upperLimits();
  int at_limit = 0;
  for (int it = 0; it < 60; ++it) {
    ASSERT_TRUE(xi.allFinite());
    for (int t = 0; t < xi.rows(); ++t)
      ASSERT_TRUE(s.model.withinLimits(xi.row(t).transpose(), 1e-12)) << "iteration " << it;
    at_limit += (xi.row(0).transpose() - lo).minCoeff() < 1e-3 ||
                (hi - xi.row(0).transpose()).minCoeff() < 1e-3;
    chompIteration(ws, xi, costs);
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

// The book-like setting of the descent tests: the object held level on the surface at the
// start, a table under it (its support), a block beside it, a start cost on the surface.
struct DescentSetup : SurfaceSetup {
  Vec3 size{0.24, 0.18, 0.04};
  std::vector<CollisionObject> table, block, all;
  DistanceField f_all, f_block, f_table;
  QuadraticStartCost cost;
  DescentSetup()
      : cost({level.translation().x() - 0.1, level.translation().y() + 0.05, 0.3}, 4.0, 1.0) {
    const Vec3 c = level.translation();
    const double top = c.z() - size.z() / 2;
    table = {testing::boxObject("table", Vec3(1.0, 1.0, 0.1), Vec3(c.x(), c.y(), top - 0.05))};
    block = {
        testing::boxObject("block", Vec3(0.1, 0.1, 0.2), Vec3(c.x() + 0.25, c.y(), top + 0.1))};
    all = table;
    all.insert(all.end(), block.begin(), block.end());
    f_all = testing::fieldOf(all);
    f_block = testing::fieldOf(block);
    f_table = testing::fieldOf(table);
  }
  ChompProblem problem(bool start_cost) const {
    ChompProblem p = SurfaceSetup::problem();
    p.sdf = &f_all;
    p.sdf_without_support = &f_block;
    p.sdf_support = &f_table;
    p.object = CarriedObject{size, constraint.grasp, -1, {}};
    if (start_cost) p.start_cost = &cost;
    return p;
  }
  // A random trajectory from near q_s (projected onto the surface by the optimizer) that
  // bends through the neighbourhood of the table and the block.
  MatX randomSeed(Rng& rng, int n) const {
    VecX a = qs, b = goal;
    for (int j = 0; j < a.size(); ++j) {
      a[j] += rng.uniform(-0.15, 0.15);
      b[j] += rng.uniform(-0.2, 0.2);
    }
    return testing::curvedTrajectory(a, b, n, rng.uniform(-0.3, 0.3));
  }
};

TEST(ChompDescent, SearchDirectionDescendsTheReportedObjective) {
  DescentSetup s;
  Rng rng(20261216);
  int near_obstacles = 0, split = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // Half with a steep start cost, where the start's and the transport's steps are capped
    // apart; with and without a free start.
    const bool free_start = trial % 4 != 3;
    ChompProblem p = s.problem(free_start);
    if (!free_start) p.constraint.reset();
    ChompOptions o;
    o.n_points = 31;
    o.start_cost_weight = trial % 2 ? 200.0 : 1.0;
    ChompWorkspace ws(p, o);
    MatX xi = s.randomSeed(rng, o.n_points);
    const ChompCosts c = prepareIterations(ws, xi);
    near_obstacles += c.obstacle > 0.0 ? 1 : 0;
    const MatX grad = ws.grad;
    const double slope = searchDirection(ws);
    const MatX d = ws.step;
    split += free_start && o.start_cost_weight > 1.0 ? 1 : 0;
    ASSERT_LT(slope, 0.0) << "trial " << trial;
    EXPECT_NEAR(slope, (grad.array() * d.array()).sum(), 1e-12 * std::abs(slope));
    // Central differences of U along the direction, the reported objective itself.
    const double h = 1e-6;
    const double up = ws.evaluate(xi + h * d, nullptr).total();
    const double down = ws.evaluate(xi - h * d, nullptr).total();
    const double fd = (up - down) / (2 * h);
    EXPECT_LT(fd, 0.0) << "trial " << trial;
    EXPECT_NEAR(fd, slope, 1e-3 * std::abs(slope) + 1e-9) << "trial " << trial;
  }
  EXPECT_GE(near_obstacles, 10) << "the trajectories must come near the obstacles";
  EXPECT_GE(split, 5);
}

TEST(ChompDescent, ObjectiveNeverRisesAndTheResultIsTheBestIterate) {
  DescentSetup s;
  Rng rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    ChompOptions o;
    o.n_points = 31;
    o.start_cost_weight = trial % 2 ? 200.0 : 1.0;
    const ChompProblem p = s.problem(true);
    ChompWorkspace ws(p, o);
    const MatX seed = s.randomSeed(rng, o.n_points);
    std::vector<double> seen;
    const ChompResult r = optimizeTrajectory(
        ws, seed, [&](int, const MatX&, const ChompCosts& c) { seen.push_back(c.total()); });
    ASSERT_NE(r.status, ChompStatus::Numerical) << r.message;
    ASSERT_EQ(seen, r.cost_history);
    ASSERT_GE(r.cost_history.size(), 2u);
    for (size_t k = 1; k < r.cost_history.size(); ++k)
      EXPECT_LE(r.cost_history[k], r.cost_history[k - 1]) << "trial " << trial << " it " << k;
    EXPECT_EQ(r.costs.total(), r.cost_history.back());
    EXPECT_EQ(r.costs.total(), *std::min_element(r.cost_history.begin(), r.cost_history.end()));
    // The returned trajectory's objective, evaluated afresh, is the one reported.
    EXPECT_NEAR(ws.evaluate(r.trajectory, nullptr).total(), r.costs.total(),
                1e-12 * std::abs(r.costs.total()));
  }
}

TEST(ChompDescent, EveryAcceptedStepMeetsTheArmijoCondition) {
  // chompIteration's line search, read from outside: every accepted step lowers U by at least
  // sufficient_decrease times the decrease its slope predicts for the accepted fraction t of
  // the step, t > 0 and the accepted step within the joint cap (t may exceed 1 up to the
  // factor that reaches the caps), an unaccepted iteration leaves xi as it was, and the
  // halvings it reports are counted (a steep start cost makes some).
  DescentSetup s;
  Rng rng(31);
  int accepted = 0, backtracks = 0, held = 0, expanded = 0;
  for (int trial = 0; trial < 12; ++trial) {
    ChompOptions o;
    o.n_points = 31;
    o.start_cost_weight = trial % 2 ? 200.0 : 1.0;
    const ChompProblem p = s.problem(true);
    ChompWorkspace ws(p, o);
    MatX xi = s.randomSeed(rng, o.n_points);
    ChompCosts costs = prepareIterations(ws, xi);
    for (int it = 0; it < 60; ++it) {
      const double before = costs.total();
      const MatX xi_before = xi;
      const IterationOutcome out = chompIteration(ws, xi, costs);
      backtracks += out.backtracks;
      if (!out.accepted) {
        EXPECT_TRUE(xi == xi_before);
        EXPECT_EQ(costs.total(), before);
        break;
      }
      ++accepted;
      held += out.start_held;
      SCOPED_TRACE("trial " + std::to_string(trial) + " iteration " + std::to_string(it));
      EXPECT_LT(out.slope, 0.0);
      EXPECT_GT(out.step, 0.0);
      EXPECT_LE(out.step, 64.0);
      expanded += out.step > 1.0;
      const MatX moved = xi - xi_before;
      EXPECT_LE(moved.middleRows(1, moved.rows() - 2).cwiseAbs().maxCoeff(),
                o.max_joint_step_rad + 1e-4);  // + the joint-limit corrections
      EXPECT_LE(costs.total(), before + o.sufficient_decrease * out.step * out.slope);
      // The costs handed back are those of the new iterate.
      EXPECT_NEAR(ws.evaluate(xi, nullptr).total(), costs.total(), 1e-9 * std::abs(before));
      ws.evaluate(xi, &ws.grad, &ws.start_grad);
    }
  }
  EXPECT_GT(accepted, 100);
  EXPECT_GT(backtracks, 0);
  EXPECT_GT(held, 0) << "the start-held step must be among the accepted ones";
  EXPECT_GT(expanded, 0) << "steps beyond D, within the caps, must be among the accepted ones";
}

TEST(ChompDescent, StartStepIsCappedApartFromTheTransport) {
  // A very steep start cost (alpha near 1): the start moves at most max_start_step_m a step,
  // while the transport's own step is not scaled down with it.
  DescentSetup s;
  ChompOptions o;
  o.n_points = 31;
  o.start_cost_weight = 1e5;
  const ChompProblem p = s.problem(true);
  ChompWorkspace ws(p, o);
  Rng rng(3);
  MatX xi = s.randomSeed(rng, o.n_points);
  prepareIterations(ws, xi);
  searchDirection(ws);
  const Mat6X J = frameJacobian(s.model, ws.kin.data[0], ws.start_link, ws.start_grasp);
  const Eigen::Matrix<double, 6, 1> v = J * ws.step.row(0).transpose();
  const double travel = v.head<2>().norm() + std::abs(v[5]) * ws.start_reach_m;
  EXPECT_LE(travel, 2 * o.max_start_step_m + 1e-12);  // each part within its cap
  EXPECT_GT(travel, 0.1 * o.max_start_step_m);
  // The transport's part alone, as it would be without any start cost, is still taken.
  ChompOptions no_cost = o;
  no_cost.start_cost_weight = 0.0;
  ChompWorkspace ws0(p, no_cost);
  Rng rng0(3);
  MatX xi0 = s.randomSeed(rng0, o.n_points);
  prepareIterations(ws0, xi0);
  searchDirection(ws0);
  const double interior = ws.step.middleRows(5, 20).cwiseAbs().maxCoeff();
  const double interior0 = ws0.step.middleRows(5, 20).cwiseAbs().maxCoeff();
  EXPECT_GT(interior, 0.2 * interior0) << "the transport must not be frozen by the start cost";
}

// A start cost with a kink (a V, as the interpolated u_R* has at its minimum) under the
// seed's start, and a steep weight (alpha near 1): along the whole step the start's part
// raises U beyond the kink by more than the transport's part lowers it. The transport must
// still be optimised (by the step with the start held), as far as a fixed-start run gets it,
// and the start must stay at the kink.
class VStartCost : public StartCost {
 public:
  explicit VStartCost(const Pose2& at) : at_(at) {}
  double value(const Pose2& o, Eigen::Vector3d* grad) const override {
    const double dx = o.x - at_.x, dy = o.y - at_.y;
    if (grad) *grad = Eigen::Vector3d(dx >= 0 ? 1.0 : -1.0, dy >= 0 ? 1.0 : -1.0, 0.0);
    return std::abs(dx) + std::abs(dy);
  }

 private:
  Pose2 at_;
};

TEST(ChompDescent, TransportGoesOnWhenTheStartSitsAtAKinkOfItsCost) {
  DescentSetup s;
  Rng rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    ChompOptions o;
    o.n_points = 31;
    o.start_cost_weight = 1e5;
    ChompProblem p = s.problem(false);
    // The seed's start on the surface, and the V under it.
    ChompWorkspace probe(p, o);
    MatX seed = s.randomSeed(rng, o.n_points);
    prepareIterations(probe, seed);
    KinematicsData data(s.model);
    forwardKinematics(s.model, data, seed.row(0).transpose());
    const Pose2 at =
        planarProjection(linkPose(s.model, data, s.model.tipLink()) * s.constraint.grasp);
    const VStartCost v(at);
    p.start_cost = &v;
    const ChompResult r = optimizeTrajectory(p, o, seed);
    ASSERT_NE(r.status, ChompStatus::Numerical) << r.message;
    // The same seed with the start fixed: the transport as Pre-Grasp CHOMP optimises it.
    ChompProblem fixed = s.problem(false);
    fixed.constraint.reset();
    const ChompResult f = optimizeTrajectory(fixed, o, seed);
    const double transport = r.costs.total() - r.costs.start;
    const double transport_fixed = f.costs.total();
    const double transport_seed = r.cost_history.front();  // u = 0 at the seed's start
    EXPECT_LT(transport, 1.05 * transport_fixed) << "trial " << trial;
    EXPECT_LT(r.costs.start, 1e5 * 1e-3) << "the start stays within 1 mm of the kink";
    EXPECT_LT(transport, 0.9 * transport_seed) << "trial " << trial;
  }
}

}  // namespace
}  // namespace pgb
