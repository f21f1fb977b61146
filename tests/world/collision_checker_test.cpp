#include "world/collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "common/meshes.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/rng.h"

namespace pgb {
namespace {

// A planar 3-link arm (joints about z, 0.4 + 0.4 + 0.2 m) on the side of a static
// torso, with a static "other_arm" block on the torso's other side. At q = 0 the
// arm points along +x at height 0.8 m from the shoulder at (0, 0.4).
const char* kArmUrdf = R"(<robot name="test_arm">
  <link name="world_link"/>
  <link name="torso"><collision><origin xyz="0 0 0.5"/>
    <geometry><box size="0.2 0.3 1.0"/></geometry></collision></link>
  <joint name="torso_fixed" type="fixed"><parent link="world_link"/><child link="torso"/></joint>
  <link name="other_arm"><collision><origin xyz="0 -0.4 0.8"/>
    <geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="other_fixed" type="fixed"><parent link="torso"/><child link="other_arm"/></joint>
  <link name="link1"><collision><origin xyz="0.2 0 0"/>
    <geometry><box size="0.4 0.06 0.06"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="torso"/><child link="link1"/>
    <origin xyz="0 0.4 0.8"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="link2"><collision><origin xyz="0.2 0 0"/>
    <geometry><box size="0.4 0.06 0.06"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="link3"><collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.03" length="0.2"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
</robot>)";

class CollisionCheckerTest : public ::testing::Test {
 protected:
  RobotModel model = RobotModel::fromUrdfString(kArmUrdf, "world_link", "link3", "test_arm");
  KinematicsData data{model};

  static VecX q(double a, double b, double c) { return Vec3(a, b, c); }
  static CollisionObject box(const std::string& id, const Vec3& centre, double edge = 0.1) {
    return {id, {Shape::box(Vec3::Constant(edge), makePose(centre.x(), centre.y(), centre.z()))}};
  }
  // A 0.1 m cube held 0.22 m along link3 (overlapping the link's last 3 cm).
  AttachedObject heldCube(bool touch) const {
    AttachedObject a;
    a.name = "object";
    a.link = model.linkIndex("link3");
    a.offset = makePose(0.22, 0, 0);
    a.shapes.push_back(Shape::box(Vec3::Constant(0.1)));
    if (touch) a.touch_links.insert(model.linkIndex("link3"));
    return a;
  }
};

TEST_F(CollisionCheckerTest, ArmThroughBoxCollidesAndClearOfItIsFree) {
  const CollisionChecker checker(model, {box("box", Vec3(0.6, 0.4, 0.8))});
  const auto hit = checker.check(q(0, 0, 0), data);
  EXPECT_TRUE(hit.collision);
  EXPECT_EQ(hit.pair, "link2|box");
  const auto hit_d = checker.check(q(0, 0, 0), data, true);
  EXPECT_TRUE(hit_d.collision);
  EXPECT_LT(hit_d.min_clearance_m, 0.0);  // penetration depth reported

  const auto free = checker.check(q(1.2, 0, 0), data, true);
  EXPECT_FALSE(free.collision) << free.pair;
  EXPECT_GT(free.min_clearance_m, 0.1);
}

TEST_F(CollisionCheckerTest, ClearanceMatchesClosedFormDistance) {
  // Ball 0.17 m beside link1's box face: clearance 0.17 - 0.05 = 0.12 m.
  const CollisionChecker checker(model, {{"ball", {Shape::sphere(0.05, makePose(0.2, 0.6, 0.8))}}});
  const auto r = checker.check(q(0, 0, 0), data, true);
  EXPECT_FALSE(r.collision);
  EXPECT_EQ(r.pair, "link1|ball");
  EXPECT_NEAR(r.min_clearance_m, 0.12, 1e-6);
  // And at a random pose of the arm, against the exact distance to the nearest link.
  Rng rng(2);
  int compared = 0;
  for (int n = 0; n < 50; ++n) {
    const VecX qr = q(rng.uniform(-0.5, 0.5), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const auto rr = checker.check(qr, data, true);
    forwardKinematics(model, data, qr);
    double exact = std::numeric_limits<double>::infinity();
    for (const char* l : {"link1", "link2", "link3"}) {
      const int i = model.linkIndex(l);
      Shape s = model.link(i).collision[0];
      s.pose = linkPose(model, data, i) * s.pose;
      exact = std::min(exact, signedDistance(s, Vec3(0.2, 0.6, 0.8)) - 0.05);
    }
    // Self-collision pairs may be closer than the ball.
    if (rr.pair.find("ball") != std::string::npos && exact > 0) {
      EXPECT_NEAR(rr.min_clearance_m, exact, 1e-5) << qr.transpose();
      ++compared;
    }
    EXPECT_LE(rr.min_clearance_m, std::max(exact, 0.0) + 1e-6);
  }
  EXPECT_GT(compared, 10);
}

TEST_F(CollisionCheckerTest, ArmFoldedOntoTorsoIsSelfCollision) {
  const CollisionChecker checker(model, {});
  // link2 heads back towards the torso and link3 enters it.
  const auto r = checker.check(q(0, -(M_PI / 2 + 0.6), 0), data);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.pair, "link3|torso");
  EXPECT_FALSE(checker.check(q(0, 0, 0), data).collision);
  // Adjacent links overlap at every joint by construction and are not reported.
  EXPECT_FALSE(checker.check(q(0, 0, 2.5), data).collision);
}

TEST_F(CollisionCheckerTest, StaticLinksAreCheckedAgainstTheWorld) {
  const CollisionChecker checker(model, {box("crate", Vec3(0.05, -0.45, 0.8))});
  const auto r = checker.check(q(0, 0, 0), data);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.pair, "other_arm|crate");
}

TEST_F(CollisionCheckerTest, AttachedObjectTouchingWorldBox) {
  // At q = 0 link3 ends at x = 1.0 and the cube spans x in [0.97, 1.07].
  const std::vector<CollisionObject> world{box("target", Vec3(1.1, 0.4, 0.8))};
  const CollisionChecker checker(model, world, heldCube(true));
  const auto r = checker.check(q(0, 0, 0), data);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.pair, "object|target");
  // Without the object the arm alone is clear of the box.
  EXPECT_FALSE(CollisionChecker(model, world).check(q(0, 0, 0), data).collision);
}

TEST_F(CollisionCheckerTest, AttachedContactsAreTheWorldBoxesTheHeldCubeOverlaps) {
  // At q = 0 the cube spans x in [0.97, 1.07], y in [0.35, 0.45], z in [0.75, 0.85]; boxes of
  // 0.1 m overlap it exactly when their centres are within 0.1 m of its centre (1.02, 0.4, 0.8)
  // on every axis. "near" and "far" are the other way round in the world's order.
  const std::vector<CollisionObject> world{
      box("far", Vec3(1.2, 0.4, 0.8)), box("x_overlap", Vec3(1.1, 0.4, 0.8)),
      box("beside_arm", Vec3(0.6, 0.4, 0.8)), box("diagonal", Vec3(1.1, 0.49, 0.89))};
  const CollisionChecker checker(model, world, heldCube(true));
  const std::vector<std::string> hit = checker.attachedContacts(q(0, 0, 0), data);
  EXPECT_EQ(hit, (std::vector<std::string>{"x_overlap", "diagonal"}));
  // The arm's own collision (link2 through beside_arm) is not the object's.
  EXPECT_TRUE(checker.check(q(0, 0, 0), data).collision);
  // Allowed pairs are left out; without a held object there is nothing to report.
  const CollisionChecker allowed(model, world, heldCube(true), {{"object", "diagonal"}});
  EXPECT_EQ(allowed.attachedContacts(q(0, 0, 0), data), std::vector<std::string>{"x_overlap"});
  EXPECT_TRUE(CollisionChecker(model, world).attachedContacts(q(0, 0, 0), data).empty());
  // Against random boxes, the interval test on each axis (at q = 0 the cube is axis aligned,
  // as the boxes are).
  Rng rng(11);
  std::vector<CollisionObject> random;
  std::vector<std::string> expected;
  for (int i = 0; i < 60; ++i) {
    const Vec3 c(1.02 + rng.uniform(-0.15, 0.15), 0.4 + rng.uniform(-0.15, 0.15),
                 0.8 + rng.uniform(-0.15, 0.15));
    const Vec3 d = (c - Vec3(1.02, 0.4, 0.8)).cwiseAbs();
    if (d.maxCoeff() > 0.099 && d.maxCoeff() < 0.101) continue;  // touching: FCL's call
    random.push_back(box("b" + std::to_string(i), c));
    if (d.maxCoeff() < 0.1) expected.push_back(random.back().id);
  }
  const CollisionChecker many(model, random, heldCube(true));
  EXPECT_EQ(many.attachedContacts(q(0, 0, 0), data), expected);
  EXPECT_FALSE(expected.empty());
}

TEST_F(CollisionCheckerTest, TouchLinksAreRespected) {
  const CollisionChecker with_touch(model, {}, heldCube(true));
  EXPECT_FALSE(with_touch.check(q(0.5, 0.3, 0.2), data).collision);
  const CollisionChecker without(model, {}, heldCube(false));
  const auto r = without.check(q(0.5, 0.3, 0.2), data);
  EXPECT_TRUE(r.collision);
  EXPECT_EQ(r.pair, "object|link3");
}

TEST_F(CollisionCheckerTest, AllowedPairsAreSkipped) {
  const std::vector<CollisionObject> world{box("target", Vec3(1.1, 0.4, 0.8))};
  const CollisionChecker allowed(model, world, heldCube(true), {{"target", "object"}});
  EXPECT_FALSE(allowed.check(q(0, 0, 0), data).collision);
  const CollisionChecker self_allowed(model, {}, std::nullopt, {{"link3", "torso"}});
  EXPECT_FALSE(self_allowed.check(q(0, -(M_PI / 2 + 0.6), 0), data).collision);
  // Allowing one pair leaves the others checked.
  const CollisionChecker other(model, {}, std::nullopt, {{"link2", "torso"}});
  EXPECT_TRUE(other.check(q(0, -(M_PI / 2 + 0.6), 0), data).collision);
}

// A large world (small boxes, spheres and cylinders around the arm, one allowed with the
// held cube): the collision-only check visits only the world bodies a grid finds near each
// robot body. Its verdict and its first colliding pair must be those of the distance check,
// which visits every pair in the same order.
TEST_F(CollisionCheckerTest, LargeWorldsGiveTheVerdictOfThePlainPairLoop) {
  Rng rng(17);
  std::vector<CollisionObject> world;
  for (int i = 0; i < 300; ++i) {
    const Iso3 pose =
        makePose(rng.uniform(-1.1, 1.1), rng.uniform(-0.7, 1.5), rng.uniform(0.5, 1.1),
                 rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3));
    const double a = rng.uniform(0.01, 0.05);
    // Clear of the static torso and other arm, which would collide in every configuration.
    if (std::abs(pose.translation().x()) < 0.3 && std::abs(pose.translation().y()) < 0.6) continue;
    world.push_back({"o" + std::to_string(i),
                     {i % 3 == 0   ? Shape::box(Vec3(a, 2 * a, a), pose)
                      : i % 3 == 1 ? Shape::sphere(a, pose)
                                   : Shape::cylinder(a, 4 * a, pose)}});
  }
  const CollisionChecker checker(model, world, heldCube(true), {{"o7", "object"}});
  int collisions = 0, world_hits = 0, self_hits = 0;
  for (int n = 0; n < 400; ++n) {
    const VecX qr = q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const CollisionReport fast = checker.check(qr, data, false);
    const CollisionReport full = checker.check(qr, data, true);
    ASSERT_EQ(fast.collision, full.collision) << qr.transpose();
    if (!fast.collision) continue;
    ++collisions;
    EXPECT_EQ(fast.pair, full.pair) << qr.transpose();
    EXPECT_EQ(fast.self, full.self) << qr.transpose();
    (fast.self ? self_hits : world_hits) += 1;
  }
  EXPECT_GT(world_hits, 50);
  EXPECT_GT(self_hits, 5);
  EXPECT_LT(collisions, 395) << "some configurations must be free";
}

TEST_F(CollisionCheckerTest, AMeshCubeGivesTheVerdictsAndClearancesOfABoxOfItsSize) {
  // A large block (the arm's boxes fit inside it) and a small one, both yawed; the mesh
  // checker must find the arm wholly inside the large closed mesh too.
  const Vec3 big(0.5, 0.4, 0.3), small(0.08, 0.12, 0.1);
  const Iso3 pose_big = makePose(0.7, 0.5, 0.8, 0, 0, 0.4);
  const Iso3 pose_small = makePose(-0.5, 0.9, 0.75, 0.3, 0, -0.7);
  const CollisionChecker boxes(
      model, {{"big", {Shape::box(big, pose_big)}}, {"small", {Shape::box(small, pose_small)}}});
  const CollisionChecker meshes(
      model, {{"big", {Shape::fromMesh(test_meshes::cube(big), pose_big)}},
              {"small", {Shape::fromMesh(test_meshes::cube(small), pose_small)}}});
  Rng rng(23);
  int hits = 0, compared = 0;
  for (int n = 0; n < 400; ++n) {
    const VecX qr = q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const CollisionReport b = boxes.check(qr, data, true);
    const CollisionReport m = meshes.check(qr, data, true);
    ASSERT_EQ(b.collision, m.collision) << qr.transpose() << " " << b.pair << " " << m.pair;
    EXPECT_EQ(b.pair, m.pair) << qr.transpose();
    if (b.collision) {
      ++hits;
    } else {
      // FCL measures a box against the arm's boxes by GJK (libccd), converged to about 1e-5 m
      // here; a mesh triangle by triangle, exactly.
      EXPECT_NEAR(b.min_clearance_m, m.min_clearance_m, 5e-5) << qr.transpose();
      ++compared;
    }
    EXPECT_EQ(boxes.check(qr, data).collision, meshes.check(qr, data).collision);
  }
  EXPECT_GT(hits, 20);
  EXPECT_GT(compared, 20);
  // The static other_arm block wholly inside a closed mesh, touching none of its triangles:
  // a collision, as it is for a box (FCL's boxes are solids, its meshes surfaces).
  const Iso3 around = makePose(0, -0.4, 0.8);
  const CollisionChecker solid(model, {{"block", {Shape::box(Vec3::Constant(0.3), around)}}});
  const CollisionChecker shell(
      model, {{"block", {Shape::fromMesh(test_meshes::cube(Vec3::Constant(0.3)), around)}}});
  for (const CollisionChecker* c : {&solid, &shell}) {
    const CollisionReport r = c->check(q(0, 0, 0), data);
    EXPECT_TRUE(r.collision);
    EXPECT_EQ(r.pair, "other_arm|block");
    EXPECT_TRUE(c->checkFixedLinks().collision);
  }
}

TEST_F(CollisionCheckerTest, TrajectoryCollisionBetweenFreeWaypoints) {
  const CollisionChecker checker(model, {box("box", Vec3(0.6, 0.4, 0.8))});
  MatX path(3, 3);
  path << 0.6, 0, 0,  //
      0.6, 0.1, 0,    // segment 0 is free
      -0.6, 0.1, 0;   // segment 1 sweeps link2 through the box
  for (int r = 0; r < 3; ++r)
    ASSERT_FALSE(checker.check(path.row(r).transpose(), data).collision) << r;
  int segment = -7;
  const auto rep = checker.checkTrajectory(path, data, 0.04, &segment);
  EXPECT_TRUE(rep.collision);
  EXPECT_EQ(segment, 1);
  EXPECT_EQ(rep.pair, "link2|box");
  // The waypoints alone miss it: a step larger than the motion checks only them.
  EXPECT_FALSE(checker.checkTrajectory(path, data, 10.0, &segment).collision);
  EXPECT_EQ(segment, -1);
  EXPECT_THROW(checker.checkTrajectory(path, data, 0.0), InputError);
}

TEST_F(CollisionCheckerTest, RejectsBadInput) {
  const CollisionChecker checker(model, {});
  EXPECT_THROW(checker.check(VecX::Zero(2), data), std::invalid_argument);
  AttachedObject bad = heldCube(true);
  bad.link = 99;
  EXPECT_THROW(CollisionChecker(model, {}, bad), InputError);
}

TEST_F(CollisionCheckerTest, ThreadsShareOneChecker) {
  const CollisionChecker checker(model, {box("box", Vec3(0.6, 0.4, 0.8))}, heldCube(true));
  std::vector<VecX> qs;
  Rng rng(9);
  for (int i = 0; i < 400; ++i)
    qs.push_back(q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)));
  std::vector<double> serial(qs.size()), parallel(qs.size());
  for (size_t i = 0; i < qs.size(); ++i)
    serial[i] = checker.check(qs[i], data, true).min_clearance_m;
  auto work = [&](size_t start) {
    KinematicsData local(model);
    for (size_t i = start; i < qs.size(); i += 2)
      parallel[i] = checker.check(qs[i], local, true).min_clearance_m;
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace pgb
