// Start-Set CHOMP end to end on book_01's committed seeds.
#include "tasks/transport.h"

#include <gtest/gtest.h>

#include "book_context.h"
#include "chomp/chomp_workspace.h"
#include "chomp/optimizer.h"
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

// transportCosts() scores on workspaces it keeps for reuse: every score equals the one a
// workspace built for it alone gives, bit for bit, whatever was scored before on the kept
// workspace (other trajectories, other lengths, other weights).
TEST(Transport, ScoresOnKeptWorkspacesEqualScoresOnFreshOnes) {
  const TaskContext& ctx = testing::bookContext();
  const SeedSet set = loadSeeds(std::string(PGB_SOURCE_DIR) + "/scenes/seeds/book_01.yaml", ctx);
  ASSERT_GE(set.seeds.size(), 3u);
  ChompOptions a, b;
  b.obstacle_weight = 50.0;
  b.self_epsilon_m = 0.06;
  struct Case {
    const ChompOptions* options;
    int seed, points;
  };
  // The same options and lengths again after others: the kept workspaces are reused.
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
}

}  // namespace
}  // namespace pgb
