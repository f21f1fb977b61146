// The push arm's reach map (thread count, 64 headings) and a followed push on book_01.
#include "tasks/push_arm.h"

#include <gtest/gtest.h>

#include <cmath>

#include "book_context.h"
#include "common/push_check.h"
#include "tasks/reconfiguration.h"
#include "tasks/surface.h"

namespace pgb {
namespace {

// The reach map is built one heading at a time, each from its own generator: the same map
// from one thread as from three. (A coarse map keeps the test short.)
TEST(PushArm, ReachMapDoesNotDependOnTheThreadCount) {
  const TaskContext& ctx = testing::bookContext();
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
  const TaskContext& ctx = testing::bookContext();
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
  const TaskContext& ctx = testing::bookContext();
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
