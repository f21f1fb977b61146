// Obstacle avoidance end to end, and the carried object's contact with its support.
#include <gtest/gtest.h>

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

// The object lies on a table at waypoint 0 and is lifted clear of it by waypoint 1.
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
  ChompCosts evaluate(const DistanceField& sdf, const DistanceField* free_field, int release,
                      MatX* grad) {
    ChompProblem p;
    p.model = &model;
    p.spheres = &none;
    p.sdf = &sdf;
    p.sdf_without_support = free_field;
    p.goal = up;
    p.constraint = StartConstraint{};
    p.constraint->grasp = grasp;
    p.object = CarriedObject{size, grasp, -1, {}};
    ChompOptions o;
    o.n_points = 11;
    o.self_weight = 0;
    o.support_release_waypoints = release;
    ChompWorkspace ws(p, o);
    MatX xi = MatX::Zero(11, 7);
    for (int t = 0; t < 11; ++t) xi.row(t) = (t == 0 ? qs : up).transpose();
    MatX g = MatX::Zero(11, 7);
    const ChompCosts c = ws.evaluate(xi, &g);
    if (grad) *grad = g - ws.smooth_grad;  // the obstacle part of the gradient
    return c;
  }
};

TEST(SupportContact, ObjectRestingOnItsSupportIsNotChargedAtTheStart) {
  SupportSetup s;
  const DistanceField with_table = testing::fieldOf(s.table);
  // Sanity: the object's covering spheres reach into the table at the start...
  MatX g;
  EXPECT_GT(s.evaluate(with_table, nullptr, 0, &g).obstacle, 0.0);
  EXPECT_GT(g.row(0).norm(), 0.0);
  // ...but with the start released the contact costs nothing and pushes nothing.
  EXPECT_EQ(s.evaluate(with_table, nullptr, 1, &g).obstacle, 0.0);
  EXPECT_EQ(g.row(0).norm(), 0.0);
}

TEST(SupportContact, OtherObstaclesStillCountAtTheStart) {
  SupportSetup s;
  std::vector<CollisionObject> all = s.table;
  all.insert(all.end(), s.shelf.begin(), s.shelf.end());
  const DistanceField with_all = testing::fieldOf(all);
  const DistanceField without_support = testing::fieldOf(s.shelf);
  MatX g;
  // The block 4 cm from the object is inside the 10 cm margin: charged at waypoint 0 through
  // the support-free field, while the table contact is not.
  const double c = s.evaluate(with_all, &without_support, 1, &g).obstacle;
  EXPECT_GT(c, 0.0);
  EXPECT_GT(g.row(0).norm(), 0.0);
  const DistanceField table_only = testing::fieldOf(s.table);
  EXPECT_EQ(s.evaluate(table_only, &without_support, 1, nullptr).obstacle, c)
      << "waypoint 0 must not see the table, later waypoints are clear of both";
}

}  // namespace
}  // namespace pgb
