#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cmath>

#include "fixtures.h"
#include "search_helpers.h"

namespace pgb {
namespace {

using test::addBox;
using test::tableScene;

// Checks lattice cost >= the OMPL car length (radius R) for every 29th reached state
// farther than min_dist; returns (max, mean) of lattice / car over the goals whose car
// path stays over the support (the lattice must, the unconstrained car need not).
template <class Space>
std::pair<double, double> compareWithCar(const PushProblem& pb, const CostToCome& ctc, double R,
                                         double min_dist) {
  auto space = std::make_shared<Space>(R);
  ompl::base::ScopedState<> a(space), b(space);
  const Pose2 s = pb.pose(pb.startStates().front());
  a[0] = s.x, a[1] = s.y, a[2] = s.theta;
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (StateId v = 0; v < pb.numStates(); v += 29) {
    if (!ctc.reached(v)) continue;
    const Pose2 p = pb.pose(v);
    if (std::hypot(p.x - s.x, p.y - s.y) < min_dist) continue;
    b[0] = p.x, b[1] = p.y, b[2] = p.theta;
    const double car = space->distance(a.get(), b.get());
    EXPECT_GE(ctc.cost[v], car - 1e-9) << "state " << v;
    bool inside = true;
    ompl::base::ScopedState<> m(space);
    const GridFrame& g = pb.states();
    for (int i = 1; i < 50 && inside; ++i) {
      space->interpolate(a.get(), b.get(), i / 50.0, m.get());
      inside = m[0] >= g.origin_x && m[1] >= g.origin_y &&
               m[0] <= g.origin_x + (g.nx - 1) * g.resolution_m &&
               m[1] <= g.origin_y + (g.ny - 1) * g.resolution_m;
    }
    if (!inside) continue;
    if (ctc.cost[v] / car > worst && getenv("PGB_DEBUG"))
      std::printf("worst so far: (%.2f %.2f %.3f) lattice %.4f car %.4f\n", p.x, p.y, p.theta,
                  ctc.cost[v], car);
    worst = std::max(worst, ctc.cost[v] / car), sum += ctc.cost[v] / car, ++n;
  }
  EXPECT_GT(n, 50);
  return {worst, sum / n};
}

TEST(CostToCome, FreeSpaceCostAtLeastEuclidean) {
  const PushProblem pb = fromScene(tableScene(), PushOptions());
  const CostToCome ctc = computeCostToCome(pb);
  ASSERT_EQ(ctc.status, CostToCome::Status::Ok);
  EXPECT_GT(ctc.reachable, pb.numStates() / 2u);
  const Pose2 s = pb.start();
  for (StateId v = 0; v < pb.numStates(); ++v)
    if (ctc.reached(v)) {
      const Pose2 p = pb.pose(v);
      ASSERT_GE(ctc.cost[v], std::hypot(p.x - s.x, p.y - s.y) - 1e-12);
    }
}

TEST(CostToCome, OneSideIsADubinsCar) {
  PushOptions o;
  o.sides = {true, false, false, false};  // +x only: the car moves along the heading
  o.turning_radius_m = 0.25;              // smaller than derived: more of the table reached
  const PushProblem pb = fromScene(tableScene(), o);
  const CostToCome ctc = computeCostToCome(pb);
  const auto [worst, mean] =
      compareWithCar<ompl::base::DubinsStateSpace>(pb, ctc, pb.radius(0), 0.3);
  std::printf("lattice / Dubins (R %.4f): max %.3f, mean %.3f\n", pb.radius(0), worst, mean);
  // Measured 1.23 mean, 6.4 max (README): a 1 cm sideways offset at equal headings needs
  // a loop on a 16-heading lattice, where Dubins takes a tiny S-curve.
  EXPECT_LT(mean, 1.35);
  EXPECT_LT(worst, 8.0);
}

TEST(CostToCome, OppositeSidesAreAReedsSheppCar) {
  PushOptions o;
  o.sides = {true, false, true, false};  // +x and -x: forwards and backwards
  o.turning_radius_m = 0.25;
  const PushProblem pb = fromScene(tableScene(), o);
  const CostToCome ctc = computeCostToCome(pb);
  const auto [worst, mean] =
      compareWithCar<ompl::base::ReedsSheppStateSpace>(pb, ctc, pb.radius(0), 0.3);
  std::printf("lattice / Reeds-Shepp (R %.4f): max %.3f, mean %.3f\n", pb.radius(0), worst, mean);
  // Measured 1.08 mean, 1.71 max (README).
  EXPECT_LT(mean, 1.15);
  EXPECT_LT(worst, 2.0);
}

// u(a -> b) = u(b -> a): every edge reversed is the opposite side's reversed primitive
// over the same object poses. Exact when the hand cannot matter (free space, or the hand
// check off); with obstacles the hand sits on the other face and may differ.
void expectReversible(Scene scene, const PushOptions& o, const Pose2& a, const Pose2& b) {
  scene.object.start = a;
  const PushProblem pa = fromScene(scene, o);
  scene.object.start = b;
  const PushProblem pbm = fromScene(scene, o);
  const CostToCome ca = computeCostToCome(pa), cb = computeCostToCome(pbm);
  const StateId sa = pa.startStates().front(), sb = pbm.startStates().front();
  ASSERT_TRUE(ca.reached(sb));
  EXPECT_NEAR(ca.cost[sb], cb.cost[sa], 1e-9);
}

TEST(CostToCome, ReversibleInFreeSpace) {
  expectReversible(tableScene(), PushOptions(), {0.5, 0.0, 0.0}, {0.3, 0.5, 2.0});
  expectReversible(tableScene(), PushOptions(), {0.2, -0.6, 1.0}, {0.8, 0.6, 4.0});
}

TEST(CostToCome, ReversibleAmongObstaclesWithoutHand) {
  Scene s = tableScene();
  addBox(s, "b1", 0.5, 0.25, 0.3, 0.08);
  addBox(s, "b2", 0.3, -0.3, 0.1, 0.1, 0.5);
  PushOptions o;
  o.hand_depth_m = o.hand_width_m = 0.0;
  expectReversible(s, o, {0.5, 0.0, 0.0}, {0.5, 0.5, 1.5});
}

TEST(CostToCome, BellmanOnEveryEdgeAndPathsSumToCost) {
  Scene s = test::bookScene();
  const PushProblem pb = fromScene(s, PushOptions());
  const CostToCome ctc = computeCostToCome(pb);
  std::size_t edges = 0;
  test::forEachReachedEdge(pb, ctc, [&](StateId u, int, PrimitiveKind, StateId v, double len) {
    ++edges;
    ASSERT_TRUE(ctc.reached(v));
    ASSERT_LE(ctc.cost[v], ctc.cost[u] + len + 1e-12);
  });
  EXPECT_GT(edges, ctc.reachable);
  for (StateId v = 0; v < pb.numStates(); ++v) {
    if (!ctc.reached(v) || ctc.parent[v] < 0) continue;
    const int side = ctc.parent_edge[v] / kNumPrimitives;
    const auto kind = static_cast<PrimitiveKind>(ctc.parent_edge[v] % kNumPrimitives);
    StateId w;
    ASSERT_TRUE(pb.edgeValid(ctc.parent[v], side, kind, &w));
    ASSERT_EQ(w, v);
  }
  for (StateId v = 0; v < pb.numStates(); v += 97) {
    if (!ctc.reached(v)) continue;
    const PushPath path = extractPath(pb, ctc, v);
    ASSERT_TRUE(path.found);
    ASSERT_EQ(path.length_m, ctc.cost[v]);  // same summation order: exact
    double sum = 0.0;
    for (const auto& seg : path.segments) sum += seg.length_m;
    EXPECT_EQ(sum, ctc.cost[v]);
    if (!path.segments.empty()) {
      EXPECT_EQ(path.segments.back().to, v);
    }
  }
}

TEST(CostToCome, EnclosedPoseIsUnreachable) {
  Scene s = tableScene({0.5, -0.5, 0.0});
  // A closed ring of walls around (0.5, 0.3).
  addBox(s, "n", 0.5, 0.6, 0.5, 0.04);
  addBox(s, "s", 0.5, 0.0, 0.5, 0.04);
  addBox(s, "e", 0.75, 0.3, 0.04, 0.64);
  addBox(s, "w", 0.25, 0.3, 0.04, 0.64);
  const PushProblem pb = fromScene(s, PushOptions());
  const CostToCome ctc = computeCostToCome(pb);
  EXPECT_GT(ctc.reachable, 1000u);
  for (int k = 0; k < pb.numHeadings(); ++k)
    EXPECT_FALSE(ctc.reached(pb.nearestState({0.5, 0.3, pb.lattice().angle(k)})));
  EXPECT_FALSE(extractPath(pb, ctc, pb.nearestState({0.5, 0.3, 0.0})).found);
}

TEST(CostToCome, BlockedEdgesAreAvoidedOnReplanning) {
  const PushProblem pb = fromScene(test::bookScene(), PushOptions());
  const CostToCome first = computeCostToCome(pb);
  const StateId goal = pb.nearestState({0.5, 0.7, 0.0});
  const PushPath p1 = extractPath(pb, first, goal);
  ASSERT_TRUE(p1.found);
  BlockedEdges blocked;
  blockSegment(blocked, p1.segments[p1.segments.size() / 2]);
  const CostToCome second = computeCostToCome(pb, blocked);
  const PushPath p2 = extractPath(pb, second, goal);
  ASSERT_TRUE(p2.found);
  EXPECT_GE(p2.length_m, p1.length_m);
  for (const auto& seg : p2.segments)
    EXPECT_EQ(blocked.count(edgeKey(seg.from, static_cast<int>(seg.side), seg.primitive)), 0u);
}

TEST(CostToCome, SymmetricObjectStartsAtBothHeadings) {
  Scene s = tableScene();
  s.object.symmetry = 2;
  const PushProblem pb = fromScene(s, PushOptions());
  const CostToCome ctc = computeCostToCome(pb);
  for (StateId v = 0; v < pb.numStates(); v += 13) {
    int ix, iy, k;
    pb.coords(v, ix, iy, k);
    const StateId w = pb.state(ix, iy, k + 8);
    if (ctc.reached(v)) {
      EXPECT_NEAR(ctc.cost[v], ctc.cost[w], 1e-9);
    }
  }
}

TEST(CostToCome, StartOffTheSupportIsReported) {
  const PushProblem pb = fromScene(tableScene({2.0, 0.0, 0.0}), PushOptions());
  const CostToCome ctc = computeCostToCome(pb);
  EXPECT_EQ(ctc.status, CostToCome::Status::StartOffSupport);
  EXPECT_EQ(ctc.reachable, 0u);
}

}  // namespace
}  // namespace pgb
