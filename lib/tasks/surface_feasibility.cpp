#include "tasks/surface_feasibility.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace pgb {

namespace {

// One free coordinate among x and y: an edge piece (a plane piece has no length).
bool isEdge(const ConstraintSurface& piece) {
  return (piece.select[0] ? 0 : 1) + (piece.select[1] ? 0 : 1) == 1;
}

// An edge piece's cells each stand for step_m of it.
double lengthOf(const SurfaceFeasibility& f, bool feasible_only, const Scene& scene) {
  double sum = 0.0;
  for (const SurfaceCell& c : f.cells) {
    if (!isEdge(scene.constraint[static_cast<size_t>(c.point.surface)])) continue;
    if (!c.graspable || (feasible_only && !c.arm_feasible)) continue;
    sum += f.step_m;
  }
  return sum;
}

}  // namespace

SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             ArmPushPlanner& planner, std::uint64_t seed,
                                             double step_m) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene& scene = ctx.scene();
  const PushProblem& pb = rec.problem();
  SurfaceFeasibility out;
  out.step_m = step_m;
  KinematicsData data(ctx.model());
  const VecX home = scene.robot.home ? *scene.robot.home : VecX::Zero(ctx.model().dof());
  const std::vector<SurfacePoint> grid = surfaceGrid(scene, step_m, 2 * M_PI / pb.numHeadings());
  std::vector<StateId> goals;
  std::vector<size_t> asked;
  const int searches_before = planner.searches();
  for (size_t n = 0; n < grid.size(); ++n) {
    // Only edge pieces have cells here: a plane piece (the drill's table) is the lattice's.
    if (!isEdge(scene.constraint[static_cast<size_t>(grid[n].surface)])) continue;
    SurfaceCell c;
    c.point = grid[n];
    const Iso3 pose = surfacePose(scene, c.point);
    c.pose = planarOf(pose);
    // On a computed surface, the grasp that made the cell part of it.
    const SideSample* sample =
        ctx.computedSurface().sampleAt(static_cast<size_t>(c.point.surface), c.point.free.x());
    if (sample) {
      c.graspable = sample->graspable();  // an occupied sample of a reachable surface is not
      c.grasp = sample->q;
    } else {
      Rng grasp_rng(deriveSeed(seed, "surface_grasp/" + scene.name + "/" + std::to_string(n)));
      const GoalSolution g = ctx.solveGrasp(pose, home, grasp_rng, data, 4);
      c.graspable = g.collision_free;
      if (c.graspable) c.grasp = g.q;
    }
    const StateId goal = pb.nearestState(c.pose);
    c.reachable = rec.reachable(pose);
    c.lattice_cost_m = c.reachable ? rec.costToCome().cost[static_cast<size_t>(goal)] : kInf;
    c.feasible_cost_m = kInf;
    if (c.reachable) {
      goals.push_back(goal);
      asked.push_back(n);
    } else {
      c.message = "the pose is not reachable by pushing";
    }
    out.cells.push_back(std::move(c));
  }
  std::vector<PushArmResult> pushes = planner.plan(goals, true);
  for (size_t i = 0; i < asked.size(); ++i) {
    SurfaceCell& c = out.cells[asked[i]];
    PushArmResult& push = pushes[i];
    c.arm_feasible = push.feasible;
    c.message = push.message;
    if (!push.feasible) continue;
    c.feasible_cost_m = push.path.length_m;
    c.path = std::move(push.path);
    c.samples = std::move(push.samples);
    c.arm = std::move(push.arm);
    c.arm_index = std::move(push.arm_index);
    c.placements = push.placements;
    c.same_side_placements = push.same_side_placements;
  }
  out.searches = planner.searches() - searches_before;
  out.actions = planner.actionsChecked();
  out.graspable_length_m = lengthOf(out, false, scene);
  out.feasible_length_m = lengthOf(out, true, scene);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             const PushArmOptions& options, std::uint64_t seed,
                                             double step_m) {
  ArmPushPlanner planner(ctx, rec.problem(), rec.costToCome(), options,
                         deriveSeed(seed, "push_arm/" + ctx.scene().name));
  return computeSurfaceFeasibility(ctx, rec, planner, seed, step_m);
}

FeasibilityStability checkStability(const TaskContext& ctx, const Reconfiguration& rec,
                                    const PushArmOptions& options, std::uint64_t seed,
                                    int effort_factor) {
  const std::uint64_t planner_seed = deriveSeed(seed, "push_arm/" + ctx.scene().name);
  ArmPushPlanner base(ctx, rec.problem(), rec.costToCome(), options, planner_seed);
  const SurfaceFeasibility f = computeSurfaceFeasibility(ctx, rec, base, seed);
  PushArmOptions more = options;
  more.ik_attempts *= effort_factor;
  ArmPushPlanner strong(ctx, rec.problem(), rec.costToCome(), more, planner_seed);
  const SurfaceFeasibility g = computeSurfaceFeasibility(ctx, rec, strong, seed);
  ArmPushPlanner other(ctx, rec.problem(), rec.costToCome(), options,
                       deriveSeed(planner_seed, "other"));
  FeasibilityStability out;
  for (size_t i = 0; i < f.cells.size(); ++i) {
    if (!f.cells[i].reachable || f.cells[i].arm_feasible) continue;
    ++out.infeasible_cells;
    out.cells_followed_with_effort += g.cells[i].arm_feasible;
  }
  for (const auto& [key, v] : base.actions()) {
    if (v.ok) continue;
    ++out.infeasible_actions;
    out.actions_followed_with_effort += strong.action(v.segment).ok;
    out.actions_followed_with_other_seed += other.action(v.segment).ok;
  }
  return out;
}

const SurfaceCell* leastCostFeasibleCell(const SurfaceFeasibility& f) {
  const SurfaceCell* best = nullptr;
  for (const SurfaceCell& c : f.cells)
    if (c.graspable && c.arm_feasible && (!best || c.feasible_cost_m < best->feasible_cost_m))
      best = &c;
  return best;
}

ArmFeasibleStartCost::ArmFeasibleStartCost(const Scene& scene, const SurfaceFeasibility& f,
                                           const StartCostMap& lattice, double penalty_per_m)
    : lattice_(lattice), penalty_(penalty_per_m) {
  double worst = -kInf;  // the largest feasible cost
  for (const SurfaceCell& c : f.cells)
    if (c.arm_feasible) worst = std::max(worst, c.feasible_cost_m);
  // Pieces in the grid's order (piece, then x, then y, then yaw): cells of one piece are
  // contiguous, yaw fastest.
  std::vector<int> piece_of(scene.constraint.size(), -1);
  std::vector<std::vector<size_t>> members;
  for (size_t i = 0; i < f.cells.size(); ++i) {
    const int s = f.cells[i].point.surface;
    if (!isEdge(scene.constraint[static_cast<size_t>(s)])) continue;
    if (piece_of[static_cast<size_t>(s)] < 0) {
      piece_of[static_cast<size_t>(s)] = static_cast<int>(members.size());
      members.emplace_back();
    }
    members[static_cast<size_t>(piece_of[static_cast<size_t>(s)])].push_back(i);
  }
  cell_value_.assign(f.cells.size(), kInf);
  for (const std::vector<size_t>& idx : members) {
    const ConstraintSurface& c =
        scene.constraint[static_cast<size_t>(f.cells[idx[0]].point.surface)];
    const int axis = c.select[0] ? 1 : 0;  // the free one of x and y
    Piece p;
    for (size_t i : idx) {
      const Vec3& free = f.cells[i].point.free;
      if (p.s.empty() || free[axis] != p.s.back()) p.s.push_back(free[axis]);
      if (p.s.size() == 1) p.yaw.push_back(free.z());
    }
    const size_t ny = p.yaw.size();
    const Pose2 a = f.cells[idx.front()].pose;
    const Pose2 b = f.cells[idx[idx.size() - ny]].pose;  // last s, first yaw
    p.origin = Eigen::Vector2d(a.x, a.y);
    p.along = Eigen::Vector2d(b.x - a.x, b.y - a.y);
    const double span = p.along.norm();
    p.along = span > 0 ? Eigen::Vector2d(p.along / span) : Eigen::Vector2d(1, 0);
    // World heading = theta0 + yaw_sign * yaw (the piece's frame may be turned over).
    if (ny > 1) {
      const double turn = wrapAngle(f.cells[idx[1]].pose.theta - a.theta);
      p.yaw_sign = turn * (p.yaw[1] - p.yaw[0]) < 0 ? -1.0 : 1.0;
    }
    p.theta0 = a.theta - p.yaw_sign * p.yaw.front();
    // Cell positions as world distances from the first.
    const double s0 = p.s.front(), scale = p.s.size() > 1 ? span / (p.s.back() - s0) : 1.0;
    for (double& s : p.s) s = (s - s0) * scale;
    p.u.assign(idx.size(), kInf);
    for (size_t j = 0; j < idx.size(); ++j) {
      const SurfaceCell& cell = f.cells[idx[j]];
      if (cell.arm_feasible) {
        p.u[j] = cell.feasible_cost_m;
        continue;
      }
      // Nearest feasible cell along the piece at the same yaw, else at any yaw of it.
      double d_same = kInf, d_any = kInf;
      for (size_t m = 0; m < idx.size(); ++m) {
        if (!f.cells[idx[m]].arm_feasible) continue;
        const double d = std::abs(p.s[m / ny] - p.s[j / ny]);
        d_any = std::min(d_any, d);
        if (m % ny == j % ny) d_same = std::min(d_same, d);
      }
      const double d = std::isfinite(d_same) ? d_same : d_any;
      p.u[j] = std::isfinite(d) ? worst + penalty_ * d : lattice.value(cell.pose);
    }
    for (size_t j = 0; j < idx.size(); ++j) cell_value_[idx[j]] = p.u[j];
    pieces_.push_back(std::move(p));
  }
}

double ArmFeasibleStartCost::value(const Pose2& o, Eigen::Vector3d* grad) const {
  // The nearest piece: by the distance off its line, then beyond its ends.
  const Piece* best = nullptr;
  double best_d = kInf, best_t = 0.0;
  for (const Piece& p : pieces_) {
    const Eigen::Vector2d r = Eigen::Vector2d(o.x, o.y) - p.origin;
    const double t = r.dot(p.along);
    const double off = std::abs(r.x() * p.along.y() - r.y() * p.along.x());
    const double beyond = std::max({0.0, -t, t - p.s.back()});
    const double d = std::hypot(off, beyond);
    if (d < best_d) best = &p, best_d = d, best_t = t;
  }
  if (!best) return lattice_.value(o, grad);
  const Piece& p = *best;
  const size_t ns = p.s.size(), ny = p.yaw.size();
  const double t = std::clamp(best_t, 0.0, p.s.back());
  size_t i = 0;
  while (i + 2 < ns && p.s[i + 1] <= t) ++i;
  const size_t i1 = std::min(i + 1, ns - 1);
  const double ds = p.s[i1] - p.s[i];
  const double ts = ds > 0 ? (t - p.s[i]) / ds : 0.0;
  const double yaw =
      std::clamp(p.yaw_sign * wrapAngle(o.theta - p.theta0), p.yaw.front(), p.yaw.back());
  size_t k = 0;
  while (k + 2 < ny && p.yaw[k + 1] <= yaw) ++k;
  const size_t k1 = std::min(k + 1, ny - 1);
  const double dy = p.yaw[k1] - p.yaw[k];
  const double ty = dy > 0 ? (yaw - p.yaw[k]) / dy : 0.0;
  const auto u = [&](size_t a, size_t b) { return p.u[a * ny + b]; };
  const double e0 = u(i, k) + ty * (u(i, k1) - u(i, k));
  const double e1 = u(i1, k) + ty * (u(i1, k1) - u(i1, k));
  const double outside = best_t < 0 ? -best_t : std::max(0.0, best_t - p.s.back());
  const double val = e0 + ts * (e1 - e0) + penalty_ * outside;
  if (grad) {
    double du_ds = ds > 0 ? (e1 - e0) / ds : 0.0;
    if (best_t < 0) du_ds = -penalty_;
    if (best_t > p.s.back()) du_ds = penalty_;
    const double f0 = u(i, k1) - u(i, k), f1 = u(i1, k1) - u(i1, k);
    const double du_dyaw = dy > 0 ? (f0 + ts * (f1 - f0)) / dy : 0.0;
    *grad = Eigen::Vector3d(du_ds * p.along.x(), du_ds * p.along.y(), p.yaw_sign * du_dyaw);
  }
  return val;
}

}  // namespace pgb
