// Start-Set CHOMP end to end on book_01's committed seeds.
#include "tasks/transport.h"

#include <gtest/gtest.h>

#include "book_context.h"
#include "chomp/chomp_workspace.h"
#include "chomp/optimizer.h"
#include "scene/loader.h"
#include "tasks/scoring_workspaces.h"
#include "tasks/seeds.h"

namespace pgb {
namespace {

// End to end on a bundled scene: CHOMP from each committed seed keeps the start on the
// edge constraint and lowers the cost. How many runs end free of collision by the exact
// checker with 100 iterations (half the runs' budget, collision recovery included) is a
// regression guard against a recorded figure, not a property of the mathematics: 6 of 14,
// recorded with the collision recovery of lib/chomp/README.md (also 6 before it; a third
// of the seeds was the guard before that).
TEST(Transport, StartSetChompOnTheBookSeedsStaysOnTheSurface) {
  const TaskContext& ctx = testing::bookContext();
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
    // The result's objective (with the options' weights, whatever recovery did).
    EXPECT_LT(r.costs.total(), r.cost_history.front()) << "seed " << seed.id;
    EXPECT_TRUE(ctx.model().withinLimits(r.trajectory.row(0).transpose(), 1e-9));
    // The optimiser's verdict is the exact checker's on the trajectory it returns (its
    // collision recovery keeps the best collision-free iterate: lib/chomp/README.md).
    const bool collides = ctx.checker().checkTrajectory(r.trajectory, data).collision;
    EXPECT_EQ(r.status == ChompStatus::Collision, collides) << "seed " << seed.id;
    free += !collides;
    seed_collides += ctx.checker().checkTrajectory(xi0, data).collision;
  }
  // The straight seeds drive the book into the table: the optimizer had work to do.
  EXPECT_EQ(seed_collides, static_cast<int>(set.seeds.size()));
  EXPECT_GE(free, 6) << free << " collision-free: below the recorded figure";
}

// transportCosts() scores on workspaces the context keeps for reuse: every score equals the
// one a workspace built for it alone (with the full options) gives, bit for bit, after the kept
// workspace scored other trajectories; a workspace is kept per length and weighting, so the
// nine scores below use three.
TEST(Transport, ScoresOnKeptWorkspacesEqualScoresOnFreshOnes) {
  const Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml");
  TaskContext ctx(scene, ContextOptions{});  // its own: no other test's kept workspaces
  const SeedSet set = loadSeeds(std::string(PGB_SOURCE_DIR) + "/scenes/seeds/book_01.yaml", ctx);
  ASSERT_GE(set.seeds.size(), 3u);
  ChompOptions a, b;
  b.obstacle_weight = 50.0;
  b.self_epsilon_m = 0.06;
  a.max_iterations = 7;  // not read by a score: the same kept workspace as the defaults'
  struct Case {
    const ChompOptions* options;
    int seed, points;
  };
  const Case cases[] = {{&a, 0, 101}, {&a, 1, 101}, {&b, 1, 101}, {&a, 2, 31}, {&a, 0, 101},
                        {&b, 2, 101}, {&a, 1, 31},  {&b, 0, 101}, {&a, 2, 101}};
  for (const Case& c : cases) {
    const Seed& seed = set.seeds.at(static_cast<size_t>(c.seed));
    const MatX xi = straightLine(seed.start, set.goal, c.points);
    ChompOptions o = *c.options;
    o.n_points = c.points;
    ChompWorkspace fresh(transportProblem(ctx, -1, nullptr), o);
    const ChompCosts want = fresh.evaluate(xi, nullptr);
    const ChompCosts got = transportCosts(ctx, *c.options, xi);
    EXPECT_EQ(got.smoothness, want.smoothness) << "seed " << c.seed << ", " << c.points;
    EXPECT_EQ(got.obstacle, want.obstacle) << "seed " << c.seed << ", " << c.points;
    EXPECT_EQ(got.self, want.self) << "seed " << c.seed << ", " << c.points;
    EXPECT_EQ(got.start, 0.0);
    EXPECT_GT(got.obstacle, 0.0);  // the straight seeds drive the book into the table
  }
  EXPECT_EQ(ctx.scoringWorkspaces().kept(), 3u);
  // Released fields: nothing is kept, and a score is an error, not a read of freed fields.
  ctx.releaseDistanceFields();
  EXPECT_EQ(ctx.scoringWorkspaces().kept(), 0u);
  const MatX xi = straightLine(set.seeds[0].start, set.goal, 101);
  EXPECT_THROW(transportCosts(ctx, a, xi), std::logic_error);
}

// What the reuse rests on: one workspace's evaluation of a trajectory does not depend on what it
// evaluated before (values and gradients, bit for bit).
TEST(Transport, AWorkspaceEvaluatesATrajectoryAsAFreshOneDoes) {
  const TaskContext& ctx = testing::bookContext();
  const SeedSet set = loadSeeds(std::string(PGB_SOURCE_DIR) + "/scenes/seeds/book_01.yaml", ctx);
  ASSERT_GE(set.seeds.size(), 2u);
  const ChompOptions o;
  const ChompProblem p = transportProblem(ctx, set.seeds[1].point.surface, nullptr);
  const MatX x1 = straightLine(set.seeds[0].start, set.goal, o.n_points);
  const MatX x2 = straightLine(set.seeds[1].start, set.goal, o.n_points);
  ChompWorkspace used(p, o), fresh(p, o);
  MatX g_used(o.n_points, ctx.model().dof()), g_fresh = g_used;
  used.evaluate(x1, &g_used);
  const ChompCosts u = used.evaluate(x2, &g_used);
  const ChompCosts f = fresh.evaluate(x2, &g_fresh);
  EXPECT_EQ(u.total(), f.total());
  EXPECT_EQ(u.obstacle, f.obstacle);
  EXPECT_EQ(u.self, f.self);
  EXPECT_TRUE(g_used == g_fresh);
  EXPECT_EQ(used.evaluate(x1, nullptr).total(), fresh.evaluate(x1, nullptr).total());
}

}  // namespace
}  // namespace pgb
