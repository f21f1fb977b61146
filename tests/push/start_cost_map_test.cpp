#include "push/start_cost_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "fixtures.h"
#include "push/push_summary.h"

namespace pgb {
namespace {

struct Built {
  PushProblem pb;
  CostToCome ctc;
  StartCostMap map;
  explicit Built(const Scene& s)
      : pb(fromScene(s, PushOptions())), ctc(computeCostToCome(pb)), map(pb, ctc) {}
};

TEST(StartCostMap, LatticeNodesReproduceTheCostToCome) {
  const Built b(test::bookScene());
  for (StateId v = 0; v < b.pb.numStates(); v += 101) {
    if (!b.ctc.reached(v)) continue;
    EXPECT_NEAR(b.map.value(b.pb.pose(v)), b.ctc.cost[v], 1e-5);
    EXPECT_TRUE(b.map.reachable(b.pb.pose(v)));
  }
}

TEST(StartCostMap, GradientMatchesCentralDifferences) {
  const Built b(test::bookScene());
  Rng rng(3);
  const GridFrame& g = b.pb.states();
  const double h = g.resolution_m, e = 1e-7;
  int tested = 0;
  for (int i = 0; i < 2000; ++i) {
    // Random points inside cells (away from cell and heading boundaries, where the
    // piecewise-linear interpolant has kinks), including points off the lattice.
    Pose2 p;
    p.x = g.origin_x + (std::floor(rng.uniform(-5, g.nx + 4)) + rng.uniform(0.05, 0.95)) * h;
    p.y = g.origin_y + (std::floor(rng.uniform(-5, g.ny + 4)) + rng.uniform(0.05, 0.95)) * h;
    const int k = static_cast<int>(rng.below(16));
    const double a0 = b.pb.lattice().angle(k),
                 a1 = k == 15 ? 2 * M_PI : b.pb.lattice().angle(k + 1);
    p.theta = a0 + rng.uniform(0.05, 0.95) * (a1 - a0);
    Eigen::Vector3d grad;
    b.map.value(p, &grad);
    const auto at = [&](double dx, double dy, double dt) {
      return b.map.value({p.x + dx, p.y + dy, p.theta + dt});
    };
    const Eigen::Vector3d fd((at(e, 0, 0) - at(-e, 0, 0)) / (2 * e),
                             (at(0, e, 0) - at(0, -e, 0)) / (2 * e),
                             (at(0, 0, e) - at(0, 0, -e)) / (2 * e));
    ASSERT_LT((grad - fd).norm(), 1e-5 * std::max(1.0, fd.norm()))
        << grad.transpose() << " vs " << fd.transpose();
    ++tested;
  }
  EXPECT_EQ(tested, 2000);
}

TEST(StartCostMap, HeadingWrapsAroundContinuously) {
  const Built b(test::bookScene());
  for (double x : {0.3, 0.52, 0.71})
    for (double y : {-0.3, 0.1, 0.43}) {
      const double below = b.map.value({x, y, 2 * M_PI - 1e-9});
      const double above = b.map.value({x, y, 1e-9});
      EXPECT_NEAR(below, above, 1e-6);
      EXPECT_NEAR(b.map.value({x, y, -0.1}), b.map.value({x, y, 2 * M_PI - 0.1}), 1e-9);
      EXPECT_NEAR(b.map.value({x, y, 0.3}), b.map.value({x, y, 0.3 + 4 * M_PI}), 1e-9);
    }
}

TEST(StartCostMap, UnreachableStatesPointTowardsTheReachableSet) {
  Scene s = test::tableScene({0.5, -0.5, 0.0});
  test::addBox(s, "n", 0.5, 0.6, 0.5, 0.04);
  test::addBox(s, "s", 0.5, 0.0, 0.5, 0.04);
  test::addBox(s, "e", 0.75, 0.3, 0.04, 0.64);
  test::addBox(s, "w", 0.25, 0.3, 0.04, 0.64);
  const Built b(s);
  const Pose2 inside{0.455, 0.305, 0.1};
  EXPECT_FALSE(b.map.reachable(inside));
  EXPECT_GT(b.map.value(inside), b.map.maxReachableCost());
  // A small step against the gradient lowers the cost.
  Eigen::Vector3d g;
  const double u0 = b.map.value(inside, &g);
  ASSERT_GT(g.head<2>().norm(), 1.0);
  const Eigen::Vector3d step = -0.003 * g / g.norm();
  EXPECT_LT(b.map.value({inside.x + step.x(), inside.y + step.y(), inside.theta + step.z()}), u0);
  // Off the table: cost grows with the distance outside, gradient points back.
  const double far = b.map.value({1.5, 0.0, 0.0}, &g);
  const GridFrame& grid = b.pb.states();
  const double edge_x = grid.origin_x + (grid.nx - 1) * grid.resolution_m;
  EXPECT_NEAR(far, b.map.value({edge_x, 0.0, 0.0}) + 10.0 * (1.5 - edge_x), 1e-6);
  EXPECT_GT(g.x(), 0.0);
}

TEST(StartCostMap, SymmetryTwoGivesEqualCostsHalfATurnApart) {
  Scene s = test::bookScene();
  s.object.symmetry = 2;
  const Built b(s);
  for (double x : {0.2, 0.5, 0.83})
    for (double t : {0.0, 0.4, 1.9})
      EXPECT_NEAR(b.map.value({x, -0.1, t}), b.map.value({x, -0.1, t + M_PI}), 1e-9);
}

TEST(PushSummary, ReportsThePathWithSides) {
  const Built b(test::bookScene());
  const StateId goal = b.pb.nearestState({0.5, 0.7, 0.0});
  const PushSummary sum = summarize(b.pb, b.ctc, goal);
  EXPECT_EQ(sum.status, "ok");
  EXPECT_EQ(sum.reachable, b.ctc.reachable);
  ASSERT_TRUE(sum.path_found);
  EXPECT_EQ(sum.path_length_m, b.ctc.cost[goal]);
  ASSERT_GE(sum.path.size(), 2u);
  EXPECT_NEAR(sum.path.back().y, 0.7, 0.006);
  for (std::size_t i = 1; i < sum.path.size(); ++i) EXPECT_FALSE(sum.path[i].side.empty());
}

}  // namespace
}  // namespace pgb
