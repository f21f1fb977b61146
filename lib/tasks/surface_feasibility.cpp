#include "tasks/surface_feasibility.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace pgb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An edge piece's cells each stand for step_m of it; a plane piece has no length.
double lengthOf(const SurfaceFeasibility& f, bool feasible_only, const Scene& scene) {
  double sum = 0.0;
  for (const SurfaceCell& c : f.cells) {
    const ConstraintSurface& piece = scene.constraint[static_cast<size_t>(c.point.surface)];
    const int free_axes = (piece.select[0] ? 0 : 1) + (piece.select[1] ? 0 : 1);
    if (free_axes != 1 || !c.graspable || (feasible_only && !c.arm_feasible)) continue;
    sum += f.step_m;
  }
  return sum;
}

}  // namespace

SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             const PushArmOptions& options, std::uint64_t seed,
                                             double step_m) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const Scene& scene = ctx.scene();
  const PushProblem& pb = rec.problem();
  SurfaceFeasibility out;
  out.step_m = step_m;
  KinematicsData data(ctx.model());
  const VecX home = scene.robot.home ? *scene.robot.home : VecX::Zero(ctx.model().dof());
  PushArmOptions exhaustive = options;
  exhaustive.max_replans = std::numeric_limits<int>::max();
  const std::vector<SurfacePoint> grid = surfaceGrid(scene, step_m, 2 * M_PI / pb.numHeadings());
  for (size_t n = 0; n < grid.size(); ++n) {
    const std::string key = scene.name + "/" + std::to_string(n);
    SurfaceCell c;
    c.point = grid[n];
    const Iso3 pose = surfacePose(scene, c.point);
    c.pose = planarOf(pose);
    Rng grasp_rng(deriveSeed(seed, "surface_grasp/" + key));
    c.graspable = ctx.solveGrasp(pose, home, grasp_rng, data, 4).collision_free;
    const StateId goal = pb.nearestState(c.pose);
    c.reachable = rec.reachable(pose);
    c.lattice_cost_m = c.reachable ? rec.costToCome().cost[static_cast<size_t>(goal)] : kInf;
    c.feasible_cost_m = kInf;
    if (!c.graspable || !c.reachable) {
      c.message = !c.graspable ? "no collision-free grasp" : "not reachable by pushing";
      out.cells.push_back(std::move(c));
      continue;
    }
    Rng rng(deriveSeed(seed, "surface/" + key));
    PushArmResult push = planPushArm(ctx, pb, rec.costToCome(), goal, exhaustive, rng);
    out.searches += push.replans;
    c.arm_feasible = push.feasible;
    c.message = push.message;
    if (push.feasible) {
      c.feasible_cost_m = push.path.length_m;
      c.path = std::move(push.path);
      c.samples = std::move(push.samples);
      c.arm = std::move(push.arm);
      c.arm_index = std::move(push.arm_index);
    }
    out.cells.push_back(std::move(c));
  }
  out.graspable_length_m = lengthOf(out, false, scene);
  out.feasible_length_m = lengthOf(out, true, scene);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace pgb
