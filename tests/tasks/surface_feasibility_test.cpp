// The surface's arm feasibility and its start cost (tasks/surface_feasibility.h) and the push
// planner behind them (tasks/arm_push_planner.h), on bundled scenes with obstacles, the
// lattice restricted to the sides the arm can push as the runs build it.
#include "tasks/surface_feasibility.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/push_check.h"
#include "scene/loader.h"

namespace pgb {
namespace {

struct Fixture {
  explicit Fixture(const std::string& scene)
      : ctx(loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/" + scene + ".yaml"),
            ContextOptions{}),
        rec(ctx, PushOptions{}, &arm_options()) {}
  static const PushArmOptions& arm_options() {
    static const PushArmOptions o = [] {
      PushArmOptions a;
      a.threads = 2;
      return a;
    }();
    return o;
  }
  TaskContext ctx;
  Reconfiguration rec;
};

Fixture& book05() {
  static Fixture f("book_05");
  return f;
}

const SurfaceFeasibility& book05Surface() {
  static const SurfaceFeasibility s =
      computeSurfaceFeasibility(book05().ctx, book05().rec, Fixture::arm_options(), 5);
  return s;
}

TEST(SurfaceFeasibility, AFeasibleCellsCostIsThePushTheArmFollows) {
  const TaskContext& ctx = book05().ctx;
  const Reconfiguration& rec = book05().rec;
  const PushProblem& pb = rec.problem();
  const SurfaceFeasibility& f = book05Surface();
  ASSERT_FALSE(f.cells.empty());
  const ArmFeasibleStartCost u(ctx.scene(), f, rec.costMap(),
                               pb.options().unreachable_penalty_per_m);
  int graspable = 0, feasible_graspable = 0, checked = 0;
  for (size_t i = 0; i < f.cells.size(); ++i) {
    const SurfaceCell& c = f.cells[i];
    graspable += c.graspable;
    feasible_graspable += c.graspable && c.arm_feasible;
    if (!c.arm_feasible) {
      EXPECT_FALSE(c.message.empty());
      EXPECT_EQ(c.feasible_cost_m, std::numeric_limits<double>::infinity());
      continue;
    }
    EXPECT_TRUE(c.reachable);
    // The cost is the length of the push found, segment by segment, from a start of the
    // search to the cell's lattice state; removing actions never shortens a push.
    const StateId goal = pb.nearestState(c.pose);
    double length = 0.0;
    for (const PathSegment& s : c.path.segments) length += s.length_m;
    EXPECT_NEAR(c.feasible_cost_m, length, 1e-9);
    EXPECT_EQ(c.feasible_cost_m, c.path.length_m);
    EXPECT_GE(c.feasible_cost_m, c.lattice_cost_m - 1e-9);
    // The start cost reads it there.
    EXPECT_NEAR(u.value(c.pose, nullptr), c.feasible_cost_m, 1e-9) << "cell " << i;
    if (c.path.segments.empty()) continue;
    EXPECT_EQ(c.path.segments.back().to, goal);
    EXPECT_EQ(rec.costToCome().cost[static_cast<size_t>(c.path.segments.front().from)], 0.0);
    for (size_t k = 1; k < c.path.segments.size(); ++k)
      EXPECT_EQ(c.path.segments[k].from, c.path.segments[k - 1].to);
    // Every third cell's arm path, checked independently of the planner.
    if (i % 3 == 0) {
      test::expectFollowedPush(ctx, pb, c.samples, c.arm, c.arm_index, Fixture::arm_options(),
                               goal);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_NEAR(f.graspable_length_m, f.step_m * graspable, 1e-12);
  EXPECT_NEAR(f.feasible_length_m, f.step_m * feasible_graspable, 1e-12);
  // Pre-Grasp CHOMP's o*, planned by planPushArm with a planner of its own (no removals shared
  // with the surface's, another seed): a followed push of the map's length.
  const SurfaceCell* best = leastCostFeasibleCell(f);
  ASSERT_NE(best, nullptr);
  const StateId goal = pb.nearestState(best->pose);
  const PushArmResult r = planPushArm(ctx, pb, rec.costToCome(), goal, Fixture::arm_options(), 7);
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.path.length_m, u.value(best->pose, nullptr), 1e-9);
  test::expectFollowedPush(ctx, pb, r.samples, r.arm, r.arm_index, Fixture::arm_options(), goal);
}

// A planner of its own, asked for one cell at a time in reverse order and with another seed,
// finds pushes of the same lengths: the verdicts belong to the actions, not to the order of
// the questions or to the IK's draws.
TEST(SurfaceFeasibility, PushLengthsDoNotDependOnTheOrderOrTheSeed) {
  const TaskContext& ctx = book05().ctx;
  const Reconfiguration& rec = book05().rec;
  const PushProblem& pb = rec.problem();
  const SurfaceFeasibility& f = book05Surface();
  ArmPushPlanner other(ctx, pb, rec.costToCome(), Fixture::arm_options(), 99);
  int compared = 0;
  for (size_t n = f.cells.size(); n-- > 0;) {
    const SurfaceCell& c = f.cells[n];
    if (!c.reachable || n % 2) continue;
    const PushArmResult r = other.plan(pb.nearestState(c.pose));
    ASSERT_EQ(r.feasible, c.arm_feasible) << "cell " << n << ": " << r.message;
    if (r.feasible) {
      EXPECT_NEAR(r.path.length_m, c.feasible_cost_m, 1e-9) << "cell " << n;
    }
    ++compared;
  }
  EXPECT_GT(compared, 5);
}

// The interpolant's gradient is its derivative (central differences along the piece and in
// yaw), and at a cell no followed push reaches, descending it moves towards the nearest cell
// one does reach. book_03's lattice reaches a third of the surface.
TEST(SurfaceFeasibility, TheStartCostsGradientLeadsBackToFeasibility) {
  Fixture fx("book_03");
  const PushProblem& pb = fx.rec.problem();
  const SurfaceFeasibility f = computeSurfaceFeasibility(fx.ctx, fx.rec, Fixture::arm_options(), 5);
  const ArmFeasibleStartCost u(fx.ctx.scene(), f, fx.rec.costMap(),
                               pb.options().unreachable_penalty_per_m);
  int infeasible = 0, feasible = 0;
  for (const SurfaceCell& c : f.cells) (c.arm_feasible ? feasible : infeasible) += 1;
  ASSERT_GT(infeasible, 0);
  ASSERT_GT(feasible, 0);
  int checked = 0;
  for (size_t i = 0; i + 1 < f.cells.size(); ++i) {
    const SurfaceCell& c = f.cells[i];
    // Halfway to the next cell: the interpolant is smooth there.
    const SurfaceCell& d = f.cells[i + 1];
    if (c.point.surface != d.point.surface) continue;
    const Pose2 mid{0.5 * (c.pose.x + d.pose.x), 0.5 * (c.pose.y + d.pose.y), c.pose.theta};
    Eigen::Vector3d g;
    u.value(mid, &g);
    const double h = 1e-5;
    const Eigen::Vector2d along(d.pose.x - c.pose.x, d.pose.y - c.pose.y);
    const Eigen::Vector2d e = along.normalized();
    const double fd = (u.value({mid.x + h * e.x(), mid.y + h * e.y(), mid.theta}, nullptr) -
                       u.value({mid.x - h * e.x(), mid.y - h * e.y(), mid.theta}, nullptr)) /
                      (2 * h);
    EXPECT_NEAR(g.head<2>().dot(e), fd, 1e-6 * (1 + std::abs(fd))) << "cell " << i;
    if (c.arm_feasible) continue;
    // The nearest feasible cell along the piece.
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d towards = Eigen::Vector2d::Zero();
    for (const SurfaceCell& o : f.cells) {
      if (!o.arm_feasible || o.point.surface != c.point.surface) continue;
      const Eigen::Vector2d r(o.pose.x - c.pose.x, o.pose.y - c.pose.y);
      if (r.norm() < best) best = r.norm(), towards = r;
    }
    // At the cell (the side of it towards the feasible one): -grad points there.
    const Eigen::Vector2d t = towards.normalized();
    const Pose2 near{c.pose.x + 0.25 * f.step_m * t.x(), c.pose.y + 0.25 * f.step_m * t.y(),
                     c.pose.theta};
    u.value(near, &g);
    EXPECT_GT(-g.head<2>().dot(t), 0.0) << "cell " << i;
    EXPECT_GT(u.value(c.pose, nullptr), u.value(near, nullptr));
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace pgb
