// Every cost term's gradient against central differences of its value.
#include <gtest/gtest.h>

#include "chomp/penalty.h"
#include "chomp_fixture.h"
#include "core/rng.h"

namespace pgb {
namespace {

using testing::chompArm;

VecX q(std::initializer_list<double> v) {
  VecX r(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) r[i++] = x;
  return r;
}

struct ObstacleSetup {
  RobotModel model = chompArm();
  std::vector<BodySphere> spheres = testing::armSpheres(model);
  DistanceField sdf =
      testing::fieldOf({testing::boxObject("box", Vec3(0.3, 0.3, 0.3), Vec3(0.45, 0.0, 0.75))});
  MatX trajectory(int n) const {
    return testing::curvedTrajectory(q({0.0, -0.2, 0.0, 0.3, 0.0, 0.2, 0.0}),
                                     q({0.0, 0.9, 0.3, 0.9, 0.2, 0.6, 0.1}), n, 0.15);
  }
  double value(ObstacleCost& c, TrajectoryKinematics& kin, const MatX& xi, int f0, MatX* g) {
    updateKinematics(model, xi, spheres, kin);
    return c.evaluate(kin, f0, g);
  }
};

ObstacleTermConfig config(const DistanceField& sdf, ObstacleGradient form) {
  ObstacleTermConfig c;
  c.sdf = &sdf;
  c.epsilon_m = 0.1;
  c.weight = 2.0;
  c.gradient = form;
  return c;
}

TEST(ObstacleCost, DiscreteGradientMatchesCentralDifferences) {
  ObstacleSetup s;
  for (int f0 : {0, 1}) {  // free start (forward difference at 0) and fixed start
    const int n = 31;
    TrajectoryKinematics kin(s.model, n, static_cast<int>(s.spheres.size()));
    ObstacleCost cost(s.model, s.spheres, config(s.sdf, ObstacleGradient::Discrete), n);
    const MatX xi = s.trajectory(n);
    MatX g = MatX::Zero(n, 7);
    const double f = s.value(cost, kin, xi, f0, &g);
    ASSERT_GT(f, 0.1) << "the trajectory must pass near the box";
    const MatX num = testing::numericGradient(
        [&](const MatX& x) { return s.value(cost, kin, x, f0, nullptr); }, xi, f0);
    EXPECT_LT((g - num).cwiseAbs().maxCoeff(), 1e-5 * g.cwiseAbs().maxCoeff()) << "f0 " << f0;
  }
}

// The header's sum, unweighted, computed directly: every segment of every moving sphere,
// the trapezoid rule on its two halves, no point skipped (kin holds the trajectory).
double directSum(const ObstacleSetup& s, const ObstacleCost& cost, const TrajectoryKinematics& kin,
                 int n) {
  double direct = 0.0;
  for (int u = 0; u < static_cast<int>(s.spheres.size()); ++u) {
    if (s.spheres[static_cast<size_t>(u)].frame == 0) continue;
    auto c = [&](const Vec3& x) {
      double slope;
      return chompPenalty(cost.clearance(u, x, nullptr), 0.1, &slope);
    };
    for (int t = 0; t + 1 < n; ++t) {
      const Vec3 a = kin.center(t, u), b = kin.center(t + 1, u);
      direct += (b - a).norm() * (0.25 * c(a) + 0.5 * c(0.5 * (a + b)) + 0.25 * c(b));
    }
  }
  return direct;
}

// The value against a second, direct implementation of the header's sum: every segment of
// every moving sphere, the trapezoid rule on its two halves, no point skipped. Trajectories
// near the box, through it and far from it (where the evaluator skips most lookups).
TEST(ObstacleCost, ValueIsTheTrapezoidRuleOverEverySegment) {
  ObstacleSetup s;
  const int n = 31;
  TrajectoryKinematics kin(s.model, n, static_cast<int>(s.spheres.size()));
  ObstacleCost cost(s.model, s.spheres, config(s.sdf, ObstacleGradient::Discrete), n);
  Rng rng(7);
  int near = 0;
  for (int trial = 0; trial < 12; ++trial) {
    MatX xi = s.trajectory(n);
    xi += 0.8 * static_cast<double>(trial % 4) *
          MatX::NullaryExpr(1, 7, [&] { return rng.uniform(-1.0, 1.0); }).replicate(n, 1);
    const double f = s.value(cost, kin, xi, 0, nullptr);
    const double direct = directSum(s, cost, kin, n);
    EXPECT_NEAR(f, 2.0 * direct, 1e-12 * std::max(1.0, f)) << "trial " << trial;
    near += f > 0.0;
  }
  EXPECT_GE(near, 3);
  EXPECT_LT(near, 12) << "some trajectory must stay clear of the box";
}

// The skip above rests on this: the field's clearance changes by at most sqrt(3) times the
// distance moved inside the grid, and across its faces by at most the interpolation error.
TEST(DistanceField, ClearanceIsSqrt3LipschitzUpToTheInterpolationError) {
  ObstacleSetup s;
  Rng rng(11);
  const double slack = 0.5 * std::sqrt(3.0) * s.sdf.resolution();
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a(rng.uniform(-0.5, 1.5), rng.uniform(-1.0, 1.0), rng.uniform(-0.2, 2.0));
    const Vec3 step = 0.05 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double da = s.sdf.distance(a, nullptr), db = s.sdf.distance(a + step, nullptr);
    worst = std::max(worst, std::abs(da - db) - std::sqrt(3.0) * step.norm());
  }
  EXPECT_LE(worst, 2.0 * slack + 1e-9);
}

// The evaluator's second bound rests on this: over any distance, inside the grid, outside it
// or across its faces, the clearance changes by at most the distance moved plus twice the
// interpolation error (the exact distance is 1-Lipschitz).
TEST(DistanceField, ClearanceIs1LipschitzUpToTwiceTheInterpolationError) {
  ObstacleSetup s;
  Rng rng(13);
  const double err = 0.5 * std::sqrt(3.0) * s.sdf.resolution();
  double worst = -1.0;
  int outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a(rng.uniform(-0.5, 1.5), rng.uniform(-1.0, 1.0), rng.uniform(-0.2, 2.0));
    const double reach = i % 2 ? 0.05 : 1.0;
    const Vec3 step = reach * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double da = s.sdf.distance(a, nullptr), db = s.sdf.distance(a + step, nullptr);
    worst = std::max(worst, std::abs(da - db) - step.norm() - 2.0 * err);
    outside += !s.sdf.covers(a) || !s.sdf.covers(a + step);
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_GT(outside, 1000) << "the pairs must cross the grid's faces too";
}

// Trajectories of large random steps (the arm's frames turn by up to about a radian between
// waypoints), near the box and far from it: the sum with the lookups the evaluator skips
// equals the direct sum of ValueIsTheTrapezoidRuleOverEverySegment.
TEST(ObstacleCost, SkippedLookupsLeaveTheSumUnchangedOverLargeSteps) {
  ObstacleSetup s;
  const int n = 21;
  TrajectoryKinematics kin(s.model, n, static_cast<int>(s.spheres.size()));
  ObstacleCost cost(s.model, s.spheres, config(s.sdf, ObstacleGradient::Discrete), n);
  Rng rng(17);
  int near = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double spread = trial % 2 ? 0.3 : 1.0;
    MatX xi = s.trajectory(n);
    xi += 0.8 * static_cast<double>(trial % 4) *
          MatX::NullaryExpr(1, 7, [&] { return rng.uniform(-1.0, 1.0); }).replicate(n, 1);
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < 7; ++k) xi(t, k) += spread * rng.uniform(-1.0, 1.0);
    MatX g = MatX::Zero(n, 7);
    const double f = s.value(cost, kin, xi, 0, &g);
    const double direct = directSum(s, cost, kin, n);
    EXPECT_NEAR(f, 2.0 * direct, 1e-12 * std::max(1.0, f)) << "trial " << trial;
    EXPECT_EQ(s.value(cost, kin, xi, 0, nullptr), f) << "value alone, trial " << trial;
    near += f > 0.0;
  }
  EXPECT_GE(near, 5);
  EXPECT_LT(near, 40) << "some trajectory must stay clear of the box";
}

// The CHOMP form dt * J^T |v| [(I - vv^T) grad c - c kappa] is the Euler-Lagrange expression of
// the continuous f_obs = int c |xdot| dt (mapped by J^T, which is exact for E-L expressions);
// the Euclidean gradient of the discretised f_obs is its finite-difference counterpart.
// They differ by discretisation terms that vanish with dt: the relative gap must shrink as N grows.
TEST(ObstacleCost, FunctionalGradientConvergesToTheDiscreteOne) {
  ObstacleSetup s;
  // A ball obstacle: its distance is smooth, so the comparison is not dominated by box edges.
  CollisionObject ball;
  ball.id = "ball";
  ball.shapes.push_back(Shape::sphere(0.15, makePose(0.45, 0.0, 0.75)));
  s.sdf = testing::fieldOf({ball});
  double gap[2];
  const int sizes[2] = {41, 161};
  for (int k = 0; k < 2; ++k) {
    const int n = sizes[k];
    TrajectoryKinematics kin(s.model, n, static_cast<int>(s.spheres.size()));
    ObstacleCost fun(s.model, s.spheres, config(s.sdf, ObstacleGradient::Functional), n);
    ObstacleCost dis(s.model, s.spheres, config(s.sdf, ObstacleGradient::Discrete), n);
    const MatX xi = s.trajectory(n);
    MatX gf = MatX::Zero(n, 7), gd = MatX::Zero(n, 7);
    const double vf = s.value(fun, kin, xi, 1, &gf), vd = s.value(dis, kin, xi, 1, &gd);
    EXPECT_DOUBLE_EQ(vf, vd);  // one value, two gradients
    gap[k] = (gf - gd).norm() / gd.norm();
  }
  EXPECT_LT(gap[1], 0.6 * gap[0]) << gap[0] << " " << gap[1];
  EXPECT_LT(gap[1], 0.1) << gap[0] << " " << gap[1];
}

TEST(SelfCollisionCost, GradientMatchesCentralDifferences) {
  const RobotModel model = chompArm();
  const auto spheres = testing::armSpheres(model);
  const auto pairs = selfCollisionPairs(model, spheres, {}, {});
  ASSERT_FALSE(pairs.empty());
  for (const auto& [i, j] : pairs) {
    EXPECT_NE(spheres[static_cast<size_t>(i)].frame, spheres[static_cast<size_t>(j)].frame);
    EXPECT_FALSE(
        model.adjacent(spheres[static_cast<size_t>(i)].link, spheres[static_cast<size_t>(j)].link));
  }
  SelfCollisionCost cost(model, spheres, pairs, 0.04, 3.0);
  const int n = 21;
  TrajectoryKinematics kin(model, n, static_cast<int>(spheres.size()));
  // Elbow folded hard: forearm and wrist come close to the upper arm.
  const MatX xi = testing::curvedTrajectory(q({0, 0.3, 0, 2.2, 0, 1.9, 0}),
                                            q({0.2, 0.2, 0.3, 2.45, 0.4, 2.2, 0}), n, 0.05);
  auto value = [&](const MatX& x, MatX* g) {
    updateKinematics(model, x, spheres, kin);
    return cost.evaluate(kin, 0, g);
  };
  MatX g = MatX::Zero(n, 7);
  ASSERT_GT(value(xi, &g), 0.0) << "the folded arm must come within the self margin";
  const MatX num =
      testing::numericGradient([&](const MatX& x) { return value(x, nullptr); }, xi, 0);
  EXPECT_LT((g - num).cwiseAbs().maxCoeff(), 1e-5 * (1e-9 + g.cwiseAbs().maxCoeff()));
}

TEST(StartConstraint, JacobianMatchesCentralDifferences) {
  const RobotModel model = chompArm();
  KinematicsData data(model);
  StartConstraint c;
  c.frame = makePose(0.3, -0.2, 0.4, 0.1, -0.2, 0.5);
  c.grasp = makePose(0.02, 0.0, 0.1, 0.0, M_PI / 2, 0.3);
  Rng rng(7);
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 5; ++trial) {
    VecX q0(7);
    for (int j = 0; j < 7; ++j) q0[j] = rng.uniform(-1.5, 1.5);
    forwardKinematics(model, data, q0);
    Mat6X J;
    const Vec6 p = constraintPose(model, data, c, &J);
    if (std::abs(p[4]) > 1.3 || std::abs(p[5]) > 3.0) continue;  // away from the chart's edges
    ++checked;
    Mat6X num(6, 7);
    for (int j = 0; j < 7; ++j) {
      VecX a = q0, b = q0;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      forwardKinematics(model, data, a);
      const Vec6 pa = constraintPose(model, data, c, nullptr);
      forwardKinematics(model, data, b);
      num.col(j) = (pa - constraintPose(model, data, c, nullptr)) / 2e-6;
    }
    EXPECT_LT((J - num).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
  }
  EXPECT_EQ(checked, 5) << "too few configurations away from the chart's edges";
}

TEST(StartCost, LiftedGradientMatchesCentralDifferencesThroughFk) {
  const RobotModel model = chompArm();
  KinematicsData data(model);
  const Iso3 grasp = makePose(0.0, 0.05, 0.12, 0.2, 0.1, -0.4);
  const QuadraticStartCost cost({0.3, -0.1, 0.7}, 4.0, 0.5);
  Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    VecX q0(7);
    for (int j = 0; j < 7; ++j) q0[j] = rng.uniform(-1.2, 1.2);
    forwardKinematics(model, data, q0);
    VecX g;
    liftedStartCost(model, data, -1, grasp, cost, &g);
    for (int j = 0; j < 7; ++j) {
      VecX a = q0, b = q0;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      forwardKinematics(model, data, a);
      const double ua = liftedStartCost(model, data, -1, grasp, cost, nullptr);
      forwardKinematics(model, data, b);
      const double ub = liftedStartCost(model, data, -1, grasp, cost, nullptr);
      EXPECT_NEAR(g[j], (ua - ub) / 2e-6, 1e-6) << "trial " << trial << " joint " << j;
    }
  }
}

// The self-collision term against a direct implementation of its header's sum: the pairs'
// penalties at every waypoint, the goal's included, by the trapezoid rule along the
// joint-space path (segment lengths |q_{t+1} - q_t|).
TEST(SelfCollisionCost, ValueIsTheTrapezoidRuleAlongTheJointSpacePath) {
  const RobotModel model = chompArm();
  const auto spheres = testing::armSpheres(model);
  const auto pairs = selfCollisionPairs(model, spheres, {}, {});
  const double eps = 0.04;
  SelfCollisionCost cost(model, spheres, pairs, eps, 3.0);
  const int n = 21;
  TrajectoryKinematics kin(model, n, static_cast<int>(spheres.size()));
  const MatX xi = testing::curvedTrajectory(q({0, 0.3, 0, 2.2, 0, 1.9, 0}),
                                            q({0.2, 0.2, 0.3, 2.45, 0.4, 2.2, 0}), n, 0.05);
  updateKinematics(model, xi, spheres, kin);
  const double f = cost.evaluate(kin, 0, nullptr);
  std::vector<double> C(n, 0.0);
  for (int t = 0; t < n; ++t)
    for (const auto& [i, j] : pairs) {
      const BodySphere &a = spheres[static_cast<size_t>(i)], &b = spheres[static_cast<size_t>(j)];
      double slope;
      C[static_cast<size_t>(t)] += chompPenalty(
          (kin.center(t, i) - kin.center(t, j)).norm() - a.radius - b.radius, eps, &slope);
    }
  double direct = 0.0;
  for (int t = 0; t + 1 < n; ++t)
    direct += (xi.row(t + 1) - xi.row(t)).norm() * 0.5 *
              (C[static_cast<size_t>(t)] + C[static_cast<size_t>(t + 1)]);
  ASSERT_GT(direct, 0.0) << "the folded arm must come within the self margin";
  EXPECT_NEAR(f, 3.0 * direct, 1e-12 * f);
}

// refineTrajectory: a segment whose largest joint motion L exceeds the step is cut into
// ceil(L / step) equal parts on the joint-space line; the others are kept whole.
TEST(RefineTrajectory, CutsLongSegmentsIntoEqualPartsOnTheJointSpaceLine) {
  MatX xi(4, 2);
  xi << 0.0, 0.0,  //
      0.05, 0.02,  // 0.05: kept
      0.05, 0.27,  // 0.25: 4 parts of 0.0625
      -0.1, 0.27;  // 0.15: 2 parts
  RefinedTrajectory r;
  EXPECT_FALSE(refineTrajectory(xi, 0.3, r)) << "no segment is longer than 0.3";
  ASSERT_TRUE(refineTrajectory(xi, 0.08, r));
  ASSERT_EQ(r.points.rows(), 1 + 1 + 4 + 2);
  const std::vector<int> segment{0, 1, 1, 1, 1, 2, 2, 3};
  const std::vector<double> offset{0, 0, 0.25, 0.5, 0.75, 0, 0.5, 0};
  for (int p = 0; p < r.points.rows(); ++p) {
    const size_t ps = static_cast<size_t>(p);
    EXPECT_EQ(r.segment[ps], segment[ps]) << p;
    EXPECT_DOUBLE_EQ(r.offset[ps], offset[ps]) << p;
    const int t = segment[ps];
    const MatX expected = t + 1 < xi.rows()
                              ? MatX((1 - offset[ps]) * xi.row(t) + offset[ps] * xi.row(t + 1))
                              : MatX(xi.row(t));
    EXPECT_LT((r.points.row(p) - expected).cwiseAbs().maxCoeff(), 1e-15) << p;
    if (p + 1 < r.points.rows()) {
      EXPECT_LE((r.points.row(p + 1) - r.points.row(p)).cwiseAbs().maxCoeff(), 0.08 + 1e-15);
    }
  }
}

// A trajectory with segments longer than twice the checker's step is charged by the collision
// terms as the trajectory with those segments cut on the joint-space line: the same value as
// a second workspace gives for that longer trajectory written out (every segment there short),
// and a gradient that matches central differences.
TEST(ChompWorkspace, LongSegmentsAreChargedOnTheirJointSpaceParts) {
  ObstacleSetup s;
  ChompProblem p;
  p.model = &s.model;
  p.spheres = &s.spheres;
  p.sdf = &s.sdf;
  p.check_step_rad = 0.04;
  const VecX a = q({0.0, -0.2, 0.0, 0.3, 0.0, 0.2, 0.0}),
             b = q({0.0, 0.9, 0.3, 0.9, 0.2, 0.6, 0.1});
  // 7 waypoints on a straight line: every segment moves joint 1 by 1.1 / 6 = 0.183 rad, cut
  // into 3 parts of 0.061 rad (<= 0.08).
  const int n = 7, m = 3, fine = (n - 1) * m + 1;
  ChompOptions o;
  o.n_points = n;
  p.goal = b;
  ChompWorkspace coarse(p, o);
  ChompOptions of = o;
  of.n_points = fine;
  ChompWorkspace written(p, of);
  const MatX xi = straightLineTrajectory(a, b, n);
  const ChompCosts c = coarse.evaluate(xi, nullptr);
  const ChompCosts w = written.evaluate(straightLineTrajectory(a, b, fine), nullptr);
  ASSERT_GT(w.obstacle, 1.0) << "the line must pass near the box";
  EXPECT_NEAR(c.obstacle, w.obstacle, 1e-9 * w.obstacle);
  EXPECT_NEAR(c.self, w.self, 1e-9 * std::max(1.0, w.self));
  // Unrefined, the same 7 waypoints would be charged less: the parts matter here.
  ObstacleCost plain(s.model, s.spheres, config(s.sdf, ObstacleGradient::Discrete), n);
  TrajectoryKinematics kin(s.model, n, static_cast<int>(s.spheres.size()));
  const double unrefined = s.value(plain, kin, xi, 1, nullptr) / 2.0 * o.obstacle_weight;
  EXPECT_GT(std::abs(unrefined - c.obstacle), 1e-3 * c.obstacle);

  // The gradient of a bent trajectory with long segments (fixed start: rows 1..N-2).
  const MatX bent = testing::curvedTrajectory(a, b, n, 0.2);
  MatX g = MatX::Zero(n, 7);
  coarse.evaluate(bent, &g);
  const MatX num = testing::numericGradient(
      [&](const MatX& x) {
        const ChompCosts k = coarse.evaluate(x, nullptr);
        return k.obstacle + k.self + k.smoothness;
      },
      bent, 1);
  EXPECT_LT((g - num).cwiseAbs().maxCoeff(), 1e-5 * g.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace pgb
