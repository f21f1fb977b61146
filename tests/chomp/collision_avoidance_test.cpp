// Obstacle avoidance end to end, and the carried object's contact with its support.
#include <gtest/gtest.h>

#include <memory>

#include "chomp_fixture.h"
#include "world/collision_checker.h"

namespace pgb {
namespace {

using testing::chompArm;
using testing::vec7;

// Smallest clearance of any body sphere along the trajectory, by the exact distance to the
// primitives (independent of the distance field's grid).
double minSphereClearance(const RobotModel& model, const std::vector<BodySphere>& spheres,
                          const DistanceField& sdf, const MatX& xi) {
  KinematicsData d(model);
  std::vector<Vec3> c;
  double m = 1e9;
  for (int t = 0; t < xi.rows(); ++t) {
    forwardKinematics(model, d, xi.row(t).transpose());
    sphereCenters(d, spheres, c);
    for (size_t u = 0; u < spheres.size(); ++u)
      if (spheres[u].frame > 0) m = std::min(m, sdf.exactDistance(c[u]) - spheres[u].radius);
  }
  return m;
}

// The test arm's link cylinders overlap at the shoulder and wrist by construction (several DH
// frames share an origin): such link pairs, in contact at both ends already, are allowed.
std::vector<std::pair<std::string, std::string>> builtInContacts(const RobotModel& model,
                                                                 const VecX& a, const VecX& b) {
  std::vector<std::pair<std::string, std::string>> allowed;
  KinematicsData d(model);
  for (int k = 0; k < 20; ++k) {
    const CollisionChecker c(model, {}, std::nullopt, allowed);
    CollisionReport r = c.check(a, d);
    if (!r.collision) r = c.check(b, d);
    if (!r.collision) break;
    const size_t bar = r.pair.find('|');
    allowed.emplace_back(r.pair.substr(0, bar), r.pair.substr(bar + 1));
  }
  return allowed;
}

TEST(Chomp, SeedThroughABoxEndsCollisionFree) {
  const RobotModel model = chompArm();
  const auto spheres = testing::armSpheres(model);
  const VecX a = vec7(-0.9, 0.8, 0, 1.2, 0, 0.4, 0), b = vec7(0.9, 0.8, 0, 1.2, 0, 0.4, 0);
  // The box sits where the straight seed's forearm passes half-way.
  KinematicsData d(model);
  forwardKinematics(model, d, 0.5 * (a + b));
  const Vec3 elbow = d.origins_world[4];
  const std::vector<CollisionObject> world = {
      testing::boxObject("box", Vec3(0.12, 0.12, 0.12), elbow)};
  const DistanceField sdf = testing::fieldOf(world);
  const CollisionChecker checker(model, world, std::nullopt, builtInContacts(model, a, b));
  const MatX seed = straightLineTrajectory(a, b, 101);
  ASSERT_LT(minSphereClearance(model, spheres, sdf, seed), -0.02) << "the seed must collide";
  KinematicsData kd(model);
  ASSERT_TRUE(checker.checkTrajectory(seed, kd, 0.02).collision);
  ChompProblem p;
  p.model = &model;
  p.spheres = &spheres;
  p.sdf = &sdf;
  p.goal = b;
  p.checker = &checker;
  ChompOptions o;
  o.max_iterations = 500;
  const ChompResult r = optimizeTrajectory(p, o, seed);
  EXPECT_EQ(r.status, ChompStatus::Converged) << r.message;
  EXPECT_GT(minSphereClearance(model, spheres, sdf, r.trajectory), 0.0);
  int seg = -1;
  const CollisionReport rep = checker.checkTrajectory(r.trajectory, kd, 0.02, &seg);
  EXPECT_FALSE(rep.collision) << rep.pair << " at segment " << seg;
  EXPECT_LT(r.cost_history.back(), r.cost_history.front());
}

// The box of the test above with a descent that cannot avoid it (collision weights 0, no
// recoveries; no self-collision term): the run ends in collision unless the problem's planner gives
// a collision-free path, from which the descent goes on with every iterate checked; the result is
// then the collision-free iterate of least U, scored with the options' weights.
struct BoxInTheWay {
  RobotModel model = chompArm();
  std::vector<BodySphere> spheres = testing::armSpheres(model);
  VecX a = vec7(-0.9, 0.8, 0, 1.2, 0, 0.4, 0), b = vec7(0.9, 0.8, 0, 1.2, 0, 0.4, 0);
  std::vector<CollisionObject> world;
  std::unique_ptr<DistanceField> sdf;
  std::unique_ptr<CollisionChecker> checker;
  BoxInTheWay() {
    KinematicsData d(model);
    forwardKinematics(model, d, 0.5 * (a + b));
    world = {testing::boxObject("box", Vec3(0.12, 0.12, 0.12), d.origins_world[4])};
    sdf = std::make_unique<DistanceField>(testing::fieldOf(world));
    checker = std::make_unique<CollisionChecker>(model, world, std::nullopt,
                                                 builtInContacts(model, a, b));
  }
  ChompProblem problem() const {
    ChompProblem p;
    p.model = &model;
    p.spheres = &spheres;
    p.sdf = sdf.get();
    p.goal = b;
    p.checker = checker.get();
    return p;
  }
  static ChompOptions options() {
    ChompOptions o;
    o.obstacle_weight = 0.0;
    o.self_weight = 0.0;
    o.max_recoveries = 0;
    o.max_iterations = 300;
    return o;
  }
  // a -> via -> b, piecewise straight, n waypoints; via lifts the arm over the box.
  MatX detour(const VecX& via, int n) const {
    MatX xi(n, model.dof());
    const int h = n / 2;
    for (int t = 0; t <= h; ++t) xi.row(t) = (a + (via - a) * (double(t) / h)).transpose();
    for (int t = h; t < n; ++t)
      xi.row(t) = (via + (b - via) * (double(t - h) / (n - 1 - h))).transpose();
    return xi;
  }
};

TEST(ChompRecovery, RestartsFromThePlannersPathWhenTheDescentEndsInCollision) {
  BoxInTheWay s;
  const ChompOptions o = BoxInTheWay::options();
  const MatX seed = straightLineTrajectory(s.a, s.b, o.n_points);
  KinematicsData kd(s.model);
  ASSERT_TRUE(s.checker->checkTrajectory(seed, kd, 0.04).collision);
  // Without a planner the descent ends in collision.
  const ChompResult plain = optimizeTrajectory(s.problem(), o, seed);
  ASSERT_EQ(plain.status, ChompStatus::Collision) << plain.message;
  EXPECT_EQ(plain.restarts, 0);
  // A detour the checker finds free: the arm's second joint lifted half-way.
  MatX path;
  for (double lift : {-0.6, -0.9, -1.2, 0.4, 0.7}) {
    VecX via = 0.5 * (s.a + s.b);
    via[1] += lift;
    const MatX d = s.detour(via, o.n_points);
    if (!s.checker->checkTrajectory(d, kd, 0.04).collision) {
      path = d;
      break;
    }
  }
  ASSERT_GT(path.rows(), 0) << "no free detour for the test";
  ChompProblem p = s.problem();
  int calls = 0;
  VecX asked;
  p.restart_path = [&](const VecX& from) -> std::optional<MatX> {
    ++calls;
    asked = from;
    return path;
  };
  const ChompResult r = optimizeTrajectory(p, o, seed);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(asked == s.a) << "the planner plans from the iterate's start";
  EXPECT_EQ(r.restarts, 1);
  EXPECT_NE(r.status, ChompStatus::Collision) << r.message;
  int seg = -1;
  const CollisionReport rep = s.checker->checkTrajectory(r.trajectory, kd, 0.04, &seg);
  EXPECT_FALSE(rep.collision) << rep.pair << " at segment " << seg;
  // Scored with the options' weights, and no worse than the planner's path it started from.
  ChompWorkspace ws(p, o);
  const double u = ws.evaluate(r.trajectory, nullptr).total();
  EXPECT_NEAR(r.costs.total(), u, 1e-9 * u);
  EXPECT_LE(u, ws.evaluate(path, nullptr).total());
  // The restart is a new phase of cost_history.
  ASSERT_FALSE(r.recovery_starts.empty());
  EXPECT_EQ(r.cost_history[static_cast<size_t>(r.recovery_starts.back())],
            ws.evaluate(path, nullptr).total());
}

TEST(ChompRecovery, APlannerWithoutAPathLeavesTheRunAsItWas) {
  BoxInTheWay s;
  ChompOptions o = BoxInTheWay::options();
  const MatX seed = straightLineTrajectory(s.a, s.b, o.n_points);
  ChompProblem p = s.problem();
  int calls = 0;
  p.restart_path = [&](const VecX&) -> std::optional<MatX> {
    ++calls;
    return std::nullopt;
  };
  const ChompResult r = optimizeTrajectory(p, o, seed);
  o.planner_restarts = 0;
  const ChompResult none = optimizeTrajectory(p, o, seed);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.status, ChompStatus::Collision);
  EXPECT_EQ(none.status, ChompStatus::Collision);
  EXPECT_TRUE(r.trajectory == none.trajectory);
  EXPECT_EQ(r.iterations, none.iterations);
  EXPECT_EQ(r.costs.total(), none.costs.total());
}

// The object lies on a table at waypoint 0 and is lifted clear of it by the last waypoint.
struct SupportSetup {
  RobotModel model = chompArm();
  std::vector<BodySphere> none;  // only the object's spheres are charged in these tests
  VecX qs = vec7(0.3, 0.7, -0.2, 1.4, 0.1, 0.6, 0.2);
  VecX up = vec7(0.3, 0.3, -0.2, 1.4, 0.1, 0.6, 0.2);
  Vec3 size{0.24, 0.18, 0.04};
  Iso3 grasp = Iso3::Identity();
  double table_top = 0;
  std::vector<CollisionObject> table, shelf;
  SupportSetup() {
    KinematicsData d(model);
    forwardKinematics(model, d, qs);
    const Iso3 tip = linkPose(model, d, model.tipLink());
    Iso3 level = Iso3::Identity();
    level.translation() = tip.translation();
    grasp = tip.inverse() * level;
    table_top = level.translation().z() - size.z() / 2;
    const Vec3 c = level.translation();
    table = {
        testing::boxObject("table", Vec3(1.0, 1.0, 0.1), Vec3(c.x(), c.y(), table_top - 0.05))};
    // A box on the table next to the object, 4 cm from its edge.
    shelf = {testing::boxObject("block", Vec3(0.1, 0.1, 0.1),
                                Vec3(c.x() + size.x() / 2 + 0.09, c.y(), table_top + 0.05))};
  }
  ChompProblem problem(const DistanceField& all, const DistanceField* without_support,
                       const DistanceField* support) const {
    ChompProblem p;
    p.model = &model;
    p.spheres = &none;
    p.sdf = &all;
    p.sdf_without_support = without_support;
    p.sdf_support = support;
    p.goal = up;
    p.constraint = StartConstraint{};
    p.constraint->grasp = grasp;
    p.object = CarriedObject{size, grasp, -1, {}};
    return p;
  }
  static ChompOptions options() {
    ChompOptions o;
    o.n_points = 11;
    o.self_weight = 0;
    return o;
  }
  // Rest at waypoint 0, then straight (in joint space) up to `up`.
  MatX lift() const { return straightLineTrajectory(qs, up, 11); }
};

TEST(SupportContact, RestingObjectHasZeroClearanceToItsSupport) {
  SupportSetup s;
  std::vector<CollisionObject> all = s.table;
  all.insert(all.end(), s.shelf.begin(), s.shelf.end());
  const DistanceField f_all = testing::fieldOf(all), f_shelf = testing::fieldOf(s.shelf),
                      f_table = testing::fieldOf(s.table);
  const ChompProblem with = s.problem(f_all, &f_shelf, &f_table);
  const ChompProblem without = s.problem(f_all, nullptr, nullptr);
  const ChompOptions o = SupportSetup::options();
  ChompWorkspace ws(with, o), plain(without, o);
  ws.evaluate(s.lift(), nullptr);
  ASSERT_GT(ws.spheres.size(), 4u);
  int near_block = 0, resting = 0;
  for (int u = 0; u < static_cast<int>(ws.spheres.size()); ++u) {
    const Vec3 x = ws.kin.center(0, u);
    const double r = ws.spheres[static_cast<size_t>(u)].radius;
    // Hand computation: at rest the centre's height above the table top is its height z_u
    // above the object's resting face, so against the table the clearance is
    // z_u - min(r, z_u): 0 for the spheres of the bottom layer, whose radius exceeds z_u...
    const double height = x.z() - s.table_top;
    ASSERT_GT(height, 0.0);
    ASSERT_LT(height, s.size.z());
    const double to_table = height - std::min(r, height);
    resting += to_table == 0.0 ? 1 : 0;
    const double to_block = f_shelf.distance(x) - r;  // ...and against the block, full radius
    EXPECT_NEAR(ws.obstacle->clearance(u, x, nullptr), std::min(to_table, to_block), 1e-4) << u;
    near_block += to_block < 0.0 ? 1 : 0;
    // With the full radius against the table a bottom sphere reports a penetration.
    if (r > height) {
      EXPECT_LT(plain.obstacle->clearance(u, x, nullptr), height - r + 1e-4);
    }
    // Lifted by 3 cm: 3 cm further from the table.
    const Vec3 lifted = x + Vec3(0, 0, 0.03);
    EXPECT_NEAR(ws.obstacle->clearance(u, lifted, nullptr),
                std::min(to_table + 0.03, f_shelf.distance(lifted) - r), 1e-4)
        << u;
  }
  EXPECT_GE(resting, 4) << "the bottom layer of spheres rests on the table";
  EXPECT_EQ(near_block, 0) << "the block is 4 cm away: no sphere may overlap it";
}

TEST(SupportContact, LiftingOffTheSupportCostsNoMoreThanTheRestingPenalty) {
  // The covering spheres' overlap with the table used to make the first waypoints of a lift
  // carry a penetration-sized cost. Against the support from the resting face, no waypoint
  // of a lift is charged more than the resting penalty c(0) = eps/2 per sphere.
  SupportSetup s;
  const DistanceField f_table = testing::fieldOf(s.table), f_none = testing::fieldOf({});
  const ChompOptions o = SupportSetup::options();
  const ChompProblem with = s.problem(f_table, &f_none, &f_table);
  const ChompProblem without = s.problem(f_table, nullptr, nullptr);
  ChompWorkspace ws(with, o), plain(without, o);
  const MatX xi = s.lift();
  const double c = ws.evaluate(xi, nullptr).obstacle;
  const double c_plain = plain.evaluate(xi, nullptr).obstacle;
  double bound = 0.0;  // sum over t, u of weight * eps/2 * |v| dt, velocities as charged
  for (int t = 0; t + 1 < xi.rows(); ++t)
    for (int u = 0; u < static_cast<int>(ws.spheres.size()); ++u) {
      const Vec3 v = t == 0 ? Vec3((ws.kin.center(1, u) - ws.kin.center(0, u)) * 10.0)
                            : Vec3((ws.kin.center(t + 1, u) - ws.kin.center(t - 1, u)) * 5.0);
      bound += o.obstacle_weight * 0.5 * o.epsilon_m * v.norm() * 0.1;
    }
  EXPECT_GT(c, 0.0);
  EXPECT_LE(c, bound);
  EXPECT_GT(c_plain, c) << "with full radii the resting spheres penetrate the table";
}

TEST(SupportContact, GradientWithTheSupportFieldsMatchesCentralDifferences) {
  SupportSetup s;
  std::vector<CollisionObject> all = s.table;
  all.insert(all.end(), s.shelf.begin(), s.shelf.end());
  const DistanceField f_all = testing::fieldOf(all), f_shelf = testing::fieldOf(s.shelf),
                      f_table = testing::fieldOf(s.table);
  const ChompProblem p = s.problem(f_all, &f_shelf, &f_table);
  ChompOptions o = SupportSetup::options();
  o.smoothness = SmoothnessType::Velocity;
  ChompWorkspace ws(p, o);
  // A lift that bends (not a straight line), so velocities and clearances vary.
  const MatX xi = testing::curvedTrajectory(s.qs, s.up, 11, 0.05);
  MatX g = MatX::Zero(xi.rows(), xi.cols());
  ws.evaluate(xi, &g);
  const MatX obstacle_grad = g - ws.smooth_grad;
  const MatX num = testing::numericGradient(
      [&](const MatX& x) { return ws.evaluate(x, nullptr).obstacle; }, xi, 0);
  ASSERT_GT(num.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((obstacle_grad - num).cwiseAbs().maxCoeff(), 1e-4 * num.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace pgb
