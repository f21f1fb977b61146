// ArmPushPlanner's remove-and-re-plan loop against an independent search, on book_04 (the
// bundled scene whose lattice proposes actions the arm cannot follow, so that the loop
// removes some and searches again):
// * it removes exactly the actions it found the arm cannot follow, and nothing else;
// * each of those verdicts is the same when a fresh planner asks that action alone, and every
//   action of a push it returns as followed is followed when asked alone (verdicts belong to
//   actions, not to the order of the questions);
// * a push it calls infeasible has no alternative that avoids the removed actions, and a
//   followed push is the least-cost push that avoids them: both by Dijkstra on the lattice
//   with exactly those edges blocked (computeCostToCome), run here independently of the loop.
#include "tasks/arm_push_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "experiment/scene_setup.h"

namespace pgb::bench {
namespace {

TEST(ArmPushPlanner, RemovesExactlyWhatTheArmCannotFollowAndAgreesWithASearchAvoidingIt) {
  RunnerOptions options;  // the runs' defaults: the arm-aware lattice
  SceneSetup setup(std::string(PGB_SOURCE_DIR) + "/scenes/book_04.yaml", options);
  const TaskContext& ctx = setup.context();
  const Reconfiguration& rec = setup.reconfiguration();
  const PushProblem& pb = rec.problem();
  const std::uint64_t seed = deriveSeed(options.master_seed, "push_arm/test");
  ArmPushPlanner planner(ctx, pb, rec.costToCome(), options.push_arm, seed);

  std::vector<StateId> goals;
  for (const SurfaceCell& c : setup.surface().cells)
    if (c.graspable && c.reachable) goals.push_back(pb.nearestState(c.pose));
  ASSERT_GE(goals.size(), 20u);
  const std::vector<PushArmResult> results = planner.plan(goals, true);
  ASSERT_EQ(results.size(), goals.size());

  // Removed = the checked actions whose verdict is "cannot follow", and, where the arm cannot
  // reach an action's start at all, the side's other primitives from that state (they start
  // at the same hand pose).
  BlockedEdges expected;
  int infeasible = 0;
  for (const auto& [key, verdict] : planner.actions()) {
    if (verdict.ok) continue;
    ++infeasible;
    expected.insert(key);
    if (verdict.start_unreachable)
      for (int p = 0; p < kNumPrimitives; ++p)
        expected.insert(edgeKey(verdict.segment.from, static_cast<int>(verdict.segment.side),
                                static_cast<PrimitiveKind>(p)));
  }
  EXPECT_TRUE(planner.removed() == expected)
      << planner.removed().size() << " removed, " << expected.size() << " expected";
  for (const auto& [key, verdict] : planner.actions()) {
    if (verdict.ok) {
      EXPECT_EQ(planner.removed().count(key), 0u) << "key " << key;
    }
  }
  ASSERT_GT(infeasible, 0) << "book_04 must exercise the re-planning";
  EXPECT_GT(planner.searches(), 0);

  // The same verdicts from a fresh planner asking each action alone.
  ArmPushPlanner fresh(ctx, pb, rec.costToCome(), options.push_arm, seed);
  for (const auto& [key, verdict] : planner.actions()) {
    if (!verdict.ok) {
      EXPECT_FALSE(fresh.action(verdict.segment).ok);
    }
  }

  // An independent search with exactly the removed actions blocked.
  const CostToCome avoiding = computeCostToCome(pb, planner.removed());
  int followed = 0;
  for (size_t i = 0; i < goals.size(); ++i) {
    const PushArmResult& r = results[i];
    SCOPED_TRACE("goal state " + std::to_string(goals[i]));
    if (!avoiding.reached(goals[i])) {
      EXPECT_FALSE(r.feasible) << "a push avoiding every removed action exists: none does";
      continue;
    }
    ASSERT_TRUE(r.feasible) << r.message;
    ++followed;
    EXPECT_NEAR(r.path.length_m, avoiding.cost[static_cast<size_t>(goals[i])], 1e-9);
    for (const PathSegment& s : r.path.segments) EXPECT_TRUE(fresh.action(s).ok);
  }
  EXPECT_GT(followed, 0);
}

}  // namespace
}  // namespace pgb::bench
