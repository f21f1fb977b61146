#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chomp/start_constraint.h"
#include "core/error.h"
#include "robot/kinematics.h"
#include "scene/loader.h"
#include "tasks/push_arm.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"

namespace pgb {
namespace {

const std::string kScene = std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml";

const TaskContext& context() {
  static const TaskContext ctx(loadScene(kScene), ContextOptions{});
  return ctx;
}

// Sampled surface points satisfy the start constraint h = 0 (eqs. 13-14) and lie in bounds.
TEST(Surface, SamplesLieOnTheConstraintSurface) {
  // The loader's test scene has two edges of different lengths.
  const Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/tests/scene/good/book.yaml");
  ASSERT_EQ(scene.constraint.size(), 2u);
  Rng rng(3);
  int counts[2] = {0, 0};
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const SurfacePoint p = sampleSurface(scene, rng);
    ++counts[p.surface];
    const ConstraintSurface& c = scene.constraint[static_cast<size_t>(p.surface)];
    const Vec6 e = pose6(c.frame.inverse() * surfacePose(scene, p));
    for (int k = 0; k < 6; ++k) {
      if (c.select[static_cast<size_t>(k)]) {
        EXPECT_NEAR(e[k], 0.0, 1e-12);
      }
    }
    EXPECT_GE(p.free.x(), c.free_min.x());
    EXPECT_LE(p.free.x(), c.free_max.x());
  }
  // Pieces are drawn in proportion to the length of their free range (binomial, 4 sigma).
  const double l0 = scene.constraint[0].free_max.x() - scene.constraint[0].free_min.x();
  const double l1 = scene.constraint[1].free_max.x() - scene.constraint[1].free_min.x();
  const double p0 = l0 / (l0 + l1);
  EXPECT_NEAR(counts[0] / double(n), p0, 4 * std::sqrt(p0 * (1 - p0) / n));
}

TEST(Surface, PlanarProjectionOfAFlatPose) {
  const Pose2 p = planarOf(makePose(0.3, -0.2, 0.9, 0, 0, 2.5));
  EXPECT_DOUBLE_EQ(p.x, 0.3);
  EXPECT_DOUBLE_EQ(p.y, -0.2);
  EXPECT_NEAR(p.theta, 2.5, 1e-12);
}

// Seeds start on the surface holding the object there, collision-free, and reload exactly.
TEST(Seeds, SampledStartsHoldTheObjectOnTheSurfaceAndRoundTrip) {
  const TaskContext& ctx = context();
  const SeedSet set = sampleSeeds(ctx, 3, 5);
  ASSERT_EQ(set.seeds.size(), 3u);
  KinematicsData data(ctx.model());
  for (const Seed& s : set.seeds) {
    const Iso3 o = ctx.objectPose(s.start, data);
    const Iso3 want = surfacePose(ctx.scene(), s.point);
    EXPECT_LT((o.translation() - want.translation()).norm(), 1e-3);
    EXPECT_FALSE(ctx.checker().check(s.start, data).collision);
    EXPECT_TRUE(ctx.model().withinLimits(s.start));
  }
  const std::string path = std::string(PGB_BINARY_DIR) + "/seeds_roundtrip.yaml";
  writeSeeds(set, path);
  const SeedSet back = loadSeeds(path, ctx);
  ASSERT_EQ(back.seeds.size(), set.seeds.size());
  for (size_t i = 0; i < set.seeds.size(); ++i) {
    EXPECT_EQ(back.seeds[i].start, set.seeds[i].start);
    EXPECT_EQ(back.seeds[i].point.free, set.seeds[i].point.free);
  }
  EXPECT_EQ(back.goal, set.goal);
  // Same master seed, same seeds.
  EXPECT_EQ(sampleSeeds(ctx, 3, 5).seeds[2].start, set.seeds[2].start);
  std::remove(path.c_str());
}

TEST(Seeds, MalformedSeedFileIsNamed) {
  const TaskContext& ctx = context();
  const std::string path = std::string(PGB_BINARY_DIR) + "/seeds_bad.yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("scene: book_01\ngoal: [0, 0, 0]\nseeds: []\n", f);
    std::fclose(f);
  }
  try {
    loadSeeds(path, ctx);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path +
                                         ":2:7: goal: expected a list of 7 numbers, got [0, 0, 0]"),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(Seeds, StraightLine) {
  VecX a(2), b(2);
  a << 0, 1;
  b << 2, -1;
  const MatX xi = straightLine(a, b, 5);
  ASSERT_EQ(xi.rows(), 5);
  EXPECT_DOUBLE_EQ(xi(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(xi(2, 1), 0.0);
  EXPECT_EQ(VecX(xi.row(4).transpose()), b);
}

// The pushing tool pose: fingertips (tool_offset along the approach) on the pushed face's
// centre, the approach pitched down by tilt_rad from the push direction.
TEST(PushArm, ToolPoseTouchesThePushedFace) {
  PushArmOptions o;
  const Vec3 contact(0.7, 0.1, 0.755), d(std::cos(0.3), std::sin(0.3), 0);
  const Iso3 T = pushToolPoseAt(contact, d, o);
  const Vec3 approach = T.linear().col(2);
  EXPECT_NEAR((T.translation() + o.tool_offset_m * approach - contact).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::asin(-approach.z()), o.tilt_rad, 1e-12);
  EXPECT_NEAR(approach.head<2>().normalized().dot(d.head<2>()), 1.0, 1e-12);
  EXPECT_NEAR((T.linear().transpose() * T.linear() - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

// The reach bound holds at every sampled configuration of each push arm, and is not loose:
// straightening the arm comes within a few percent of it.
TEST(PushArm, ReachBoundHoldsAtRandomConfigurations) {
  Rng rng(7);
  for (const TaskContext::PushArm& arm : context().pushArms()) {
    const RobotModel& m = arm.model;
    const double bound = armReachBound(m, arm.home);
    ASSERT_TRUE(std::isfinite(bound));
    // The same from any configuration: the distances are constant.
    EXPECT_NEAR(armReachBound(m, VecX::Zero(m.dof()).cwiseMax(m.lowerLimits())), bound, 1e-9);
    KinematicsData data(m);
    double farthest = 0.0;
    for (int i = 0; i < 20000; ++i) {
      VecX q(m.dof());
      for (int k = 0; k < m.dof(); ++k) q[k] = rng.uniform(m.lowerLimits()[k], m.upperLimits()[k]);
      forwardKinematics(m, data, q);
      const double r =
          (linkPose(m, data, m.tipLink()).translation() - data.origins_world[0]).norm();
      ASSERT_LE(r, bound + 1e-9) << arm.tip_link;
      farthest = std::max(farthest, r);
    }
    EXPECT_GT(farthest, 0.85 * bound) << arm.tip_link;
  }
}

TEST(Transport, ProblemFreesTheStartOnlyWithASurface) {
  const TaskContext& ctx = context();
  EXPECT_FALSE(transportProblem(ctx, -1, nullptr).startFree());
  const ChompProblem p = transportProblem(ctx, 0, nullptr);
  ASSERT_TRUE(p.startFree());
  EXPECT_EQ(p.goal, ctx.goal().q);
  EXPECT_EQ(p.constraint->frame.matrix(), ctx.scene().constraint[0].frame.matrix());
}

}  // namespace
}  // namespace pgb

#include "chomp/optimizer.h"

namespace pgb {
namespace {

// End to end on a bundled scene: CHOMP from each committed seed keeps the start on the
// edge constraint and lowers the cost; with 100 iterations (half the runs') some
// runs end free of collision by the exact checker (6 of 14 when written: a regression
// guard on the experiment, not a property of the mathematics).
TEST(Transport, StartSetChompOnTheBookSeedsStaysOnTheSurface) {
  const TaskContext& ctx = context();
  const SeedSet set = loadSeeds(std::string(PGB_SOURCE_DIR) + "/scenes/seeds/book_01.yaml", ctx);
  KinematicsData data(ctx.model());
  int free = 0, seed_collides = 0;
  for (const Seed& seed : set.seeds) {
    const ChompProblem p = transportProblem(ctx, seed.point.surface, nullptr);
    ChompOptions o;
    o.max_iterations = 100;
    const MatX xi0 = straightLine(seed.start, set.goal, o.n_points);
    const ChompResult r = optimizeTrajectory(p, o, xi0);
    EXPECT_LE(r.constraint_residual, 1e-6) << "seed " << seed.id;
    EXPECT_LT(r.cost_history.back(), r.cost_history.front()) << "seed " << seed.id;
    EXPECT_TRUE(ctx.model().withinLimits(r.trajectory.row(0).transpose(), 1e-9));
    free += !ctx.checker().checkTrajectory(r.trajectory, data).collision;
    seed_collides += ctx.checker().checkTrajectory(xi0, data).collision;
  }
  // The straight seeds drive the book into the table: the optimizer had work to do.
  EXPECT_EQ(seed_collides, static_cast<int>(set.seeds.size()));
  EXPECT_GE(free, static_cast<int>(set.seeds.size()) / 3) << free << " collision-free";
}

}  // namespace
}  // namespace pgb

#include "common/push_check.h"
#include "tasks/reconfiguration.h"
#include "tasks/surface.h"

namespace pgb {
namespace {

// The reach map is built one heading at a time, each from its own generator: the same map
// from one thread as from three. (A coarse map keeps the test short.)
TEST(PushArm, ReachMapDoesNotDependOnTheThreadCount) {
  const TaskContext& ctx = context();
  const Reconfiguration rec(ctx, PushOptions{});
  PushArmOptions one, three;
  three.threads = 3;
  const auto a = buildReachMapBits(ctx, rec.problem(), one, 0.1);
  const auto b = buildReachMapBits(ctx, rec.problem(), three, 0.1);
  ASSERT_EQ(a, b);
  size_t reached = 0;
  for (std::uint64_t bits : a) reached += bits != 0;
  EXPECT_GT(reached, 0u);
  EXPECT_LT(reached, a.size());  // the table is wider than the arms reach
  PushArmOptions bad;
  bad.threads = 0;
  EXPECT_THROW(buildReachMapBits(ctx, rec.problem(), bad, 0.1), InputError);
}

// PushOptions allows up to 64 headings: the map keeps a bit for each of them.
TEST(PushArm, ReachMapHasABitForEachOf64Headings) {
  const TaskContext& ctx = context();
  PushOptions po;
  po.num_headings = 64;
  const Reconfiguration rec(ctx, po);
  PushArmOptions options;
  options.threads = 2;
  const auto bits = buildReachMapBits(ctx, rec.problem(), options, 0.2);
  std::uint64_t any = 0;
  for (std::uint64_t b : bits) any |= b;
  EXPECT_NE(any >> 32, 0u) << "no cell reached at any heading beyond the 32nd";
}

// The arm's path along a push on a bundled scene, checked independently of the planner
// (tests/common/push_check.h).
TEST(PushArm, FollowsThePushOnABookScene) {
  const TaskContext& ctx = context();
  ASSERT_EQ(ctx.pushArms().size(), 2u);
  const Reconfiguration rec(ctx, PushOptions{});
  const PushArmOptions options;
  // The middle of the surface, planned by two planners of their own seeds: the least-cost
  // followed push has one length, and the arm's path is checked independently.
  const std::vector<SurfacePoint> grid = surfaceGrid(ctx.scene(), 0.01, 2 * M_PI / 16);
  ASSERT_FALSE(grid.empty());
  const Pose2 target = planarOf(surfacePose(ctx.scene(), grid[grid.size() / 2]));
  const StateId goal = rec.problem().nearestState(target);
  ASSERT_TRUE(rec.costToCome().reached(goal));
  const PushArmResult r = planPushArm(ctx, rec.problem(), rec.costToCome(), goal, options, 7);
  ASSERT_TRUE(r.feasible) << r.message;
  const PushArmResult again = planPushArm(ctx, rec.problem(), rec.costToCome(), goal, options, 8);
  ASSERT_TRUE(again.feasible) << again.message;
  EXPECT_NEAR(r.path.length_m, again.path.length_m, 1e-9);
  EXPECT_GE(r.path.length_m, rec.costToCome().cost[static_cast<size_t>(goal)] - 1e-9);
  EXPECT_GE(r.placements, 1);
  test::expectFollowedPush(ctx, rec.problem(), r.samples, r.arm, r.arm_index, options, goal);
}

}  // namespace
}  // namespace pgb

namespace pgb {
namespace {

// The insertion of a book scene: starts at the transport's goal, ends with the book at
// goal.object_pose, and every waypoint holds the book on the straight approach line, with
// small joint steps; an approach blocked by an obstacle is reported infeasible.
TEST(Insertion, FollowsTheStraightApproachIntoTheSlot) {
  const TaskContext& ctx = context();
  const Scene& s = ctx.scene();
  ASSERT_TRUE(s.goal.approach.has_value());
  const InsertionPlan& ins = ctx.insertion();
  ASSERT_TRUE(ins.feasible) << ins.message;
  const MatX& w = ins.waypoints;
  ASSERT_GE(w.rows(), 2);
  EXPECT_EQ((w.row(0).transpose() - ctx.goal().q).norm(), 0.0);
  KinematicsData data(ctx.model());
  const Vec3 end = s.goal.object_pose.translation();
  const Vec3 dir = s.goal.approach->direction;
  for (int k = 0; k < w.rows(); ++k) {
    const Iso3 o = ctx.objectPose(w.row(k).transpose(), data);
    const Vec3 off = o.translation() - end;
    // Distance from the line through the goal along the approach.
    EXPECT_LT((off - off.dot(dir) * dir).norm(), 2e-4) << "waypoint " << k;
    EXPECT_LT(rotationLog(o.linear() * s.goal.object_pose.linear().transpose()).norm(), 2e-3);
    if (k > 0) {
      EXPECT_LE((w.row(k) - w.row(k - 1)).cwiseAbs().maxCoeff(),
                TaskContext::kInsertionJointStepRad);
    }
  }
  EXPECT_NEAR((ctx.objectPose(w.row(0).transpose(), data).translation() - end).norm(),
              s.goal.approach->distance_m, 2e-4);
  EXPECT_NEAR((ctx.objectPose(w.row(w.rows() - 1).transpose(), data).translation() - end).norm(),
              0.0, 2e-4);
  EXPECT_FALSE(ctx.checker().checkTrajectory(w, data).collision);

  // A box across the approach, between the pre-insertion pose and the slot.
  Scene blocked = loadScene(kScene);
  Iso3 at = Iso3::Identity();
  at.translation() = end + 0.5 * s.goal.approach->distance_m * dir;
  CollisionObject wall;
  wall.id = "wall";
  wall.shapes.push_back(Shape::box(Vec3(0.3, 0.01, 0.3), at));
  blocked.world.push_back(wall);
  const TaskContext bad(blocked, ContextOptions{});
  EXPECT_FALSE(bad.insertion().feasible);
  EXPECT_FALSE(bad.insertion().message.empty());
}

}  // namespace
}  // namespace pgb
