// The surface's arm feasibility (tasks/surface_feasibility.h) on a bundled scene with
// obstacles, the lattice restricted to the sides the arm can push as the runs build it.
#include "tasks/surface_feasibility.h"

#include <gtest/gtest.h>

#include "common/push_check.h"
#include "scene/loader.h"

namespace pgb {
namespace {

TEST(SurfaceFeasibility, AFeasibleCellsCostIsThePushTheArmFollows) {
  const TaskContext ctx(loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_07.yaml"),
                        ContextOptions{});
  PushArmOptions options;
  options.threads = 2;
  const Reconfiguration rec(ctx, PushOptions{}, &options);
  const PushProblem& pb = rec.problem();
  const double step = 0.03;
  const SurfaceFeasibility f = computeSurfaceFeasibility(ctx, rec, options, 5, step);
  ASSERT_FALSE(f.cells.empty());
  int graspable = 0, feasible = 0;
  for (const SurfaceCell& c : f.cells) {
    graspable += c.graspable;
    feasible += c.arm_feasible;
    if (!c.arm_feasible) {
      EXPECT_FALSE(c.message.empty());
      EXPECT_EQ(c.feasible_cost_m, std::numeric_limits<double>::infinity());
      continue;
    }
    EXPECT_TRUE(c.graspable && c.reachable);
    // The cost is the length of the push found, segment by segment, from a start of the
    // search to the cell's lattice state; removing edges never shortens a push.
    const StateId goal = pb.nearestState(c.pose);
    double length = 0.0;
    for (const PathSegment& s : c.path.segments) length += s.length_m;
    EXPECT_NEAR(c.feasible_cost_m, length, 1e-9);
    EXPECT_EQ(c.feasible_cost_m, c.path.length_m);
    EXPECT_GE(c.feasible_cost_m, c.lattice_cost_m - 1e-9);
    if (!c.path.segments.empty()) {
      EXPECT_EQ(c.path.segments.back().to, goal);
      EXPECT_EQ(rec.costToCome().cost[static_cast<size_t>(c.path.segments.front().from)], 0.0);
      for (size_t i = 1; i < c.path.segments.size(); ++i)
        EXPECT_EQ(c.path.segments[i].from, c.path.segments[i - 1].to);
      test::expectFollowedPush(ctx, pb, c.samples, c.arm, c.arm_index, options, goal);
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_NEAR(f.graspable_length_m, step * graspable, 1e-12);
  EXPECT_NEAR(f.feasible_length_m, step * feasible, 1e-12);
}

}  // namespace
}  // namespace pgb
