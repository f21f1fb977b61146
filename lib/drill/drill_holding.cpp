#include "drill/drill_holding.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tasks/push_arm.h"

namespace pgb {

DrillCostParams drillParamsOf(const TaskContext& ctx, const Pose2& start) {
  DrillCostParams p;
  p.mass_kg = ctx.scene().object.mass_kg;
  // The drill's centre of mass is its box centre, the object frame's origin: T_g * 0.
  p.com_in_tip = ctx.grasp().translation();
  p.tip_link = ctx.tipLink();
  p.start = start;
  return p;
}

double holdingRatio(const RobotModel& model, KinematicsData& scratch, const VecX& q,
                    const DrillCostParams& p) {
  return checkLiftTorques(model, scratch, q.transpose(), p).max_ratio;
}

namespace {

// One grasp: its ratio and u_f enter `out` when they are the least so far.
void consider(const TaskContext& ctx, const DrillCostParams& p, const VecX& q, KinematicsData& data,
              HoldingTorque& out) {
  ++out.solutions;
  const double ratio = holdingRatio(ctx.model(), data, q, p);
  forwardKinematics(ctx.model(), data, q);
  const double u_f = drillTorqueCost(ctx.model(), data, p);
  if (ratio < out.min_ratio) {
    out.min_ratio = ratio;
    out.q_min_ratio = q;
  }
  if (u_f < out.min_u_f) {
    out.min_u_f = u_f;
    out.q_min_u_f = q;
  }
}

// The headings of `about`'s piece at its x, y, every yaw_step_rad over the piece's yaw range
// (both bounds included), as surfaceGrid divides it.
std::vector<SurfacePoint> headingsAt(const Scene& scene, const SurfacePoint& about,
                                     double yaw_step_rad) {
  const ConstraintSurface& c = scene.constraint.at(static_cast<size_t>(about.surface));
  const double lo = c.free_min.z(), hi = c.free_max.z();
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / yaw_step_rad - 1e-9)));
  std::vector<SurfacePoint> out;
  for (int k = 0; k <= n; ++k) {
    SurfacePoint at = about;
    at.free.z() = lo + (hi - lo) * k / n;
    out.push_back(at);
  }
  return out;
}

}  // namespace

HoldingTorque holdingTorque(const TaskContext& ctx, const DrillCostParams& p,
                            const SurfacePoint& at, const std::vector<VecX>& guesses,
                            const HoldingOptions& options, Rng& rng) {
  const RobotModel& model = ctx.model();
  KinematicsData data(model);
  IkOptions ik = ctx.options().ik;
  ik.restarts = options.ik_restarts;
  const Iso3 target = surfacePose(ctx.scene(), at) * ctx.grasp().inverse();
  HoldingTorque out;
  for (int a = 0; a < options.attempts; ++a) {
    const VecX seed =
        a < static_cast<int>(guesses.size()) ? guesses[static_cast<size_t>(a)] : VecX();
    const IkResult r =
        solveIk(model, data, model.tipLink(), Iso3::Identity(), target, seed, ik, rng);
    if (!r.success || ctx.checker().check(r.q, data).collision) continue;
    consider(ctx, p, r.q, data, out);
  }
  return out;
}

TorqueOptimum bruteForceTorqueOptimum(const TaskContext& ctx, const DrillCostParams& p,
                                      double step_m, double yaw_step_rad,
                                      const HoldingOptions& options, std::uint64_t rng_seed,
                                      const SurfacePoint* rotation_only) {
  const RobotModel& model = ctx.model();
  const VecX home = ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(model.dof());
  KinematicsData data(model);
  forwardKinematics(model, data, home);
  const Vec3 base = data.origins_world[0];
  const double reach = armReachBound(model, home);
  const Iso3 grasp_inv = ctx.grasp().inverse();
  TorqueOptimum best;
  best.holding.min_u_f = std::numeric_limits<double>::infinity();
  VecX previous;  // the last graspable cell's best grasp: the next cell's first guess
  const std::vector<SurfacePoint> grid = rotation_only
                                             ? headingsAt(ctx.scene(), *rotation_only, yaw_step_rad)
                                             : surfaceGrid(ctx.scene(), step_m, yaw_step_rad);
  for (size_t i = 0; i < grid.size(); ++i) {
    const SurfacePoint& at = grid[i];
    ++best.cells;
    const Iso3 pose = surfacePose(ctx.scene(), at);
    if (((pose * grasp_inv).translation() - base).norm() > reach) continue;
    Rng rng(deriveSeed(rng_seed, "torque-optimum/" + std::to_string(i)));
    std::vector<VecX> guesses;
    if (previous.size() > 0) guesses.push_back(previous);
    guesses.push_back(home);
    const HoldingTorque h = holdingTorque(ctx, p, at, guesses, options, rng);
    if (h.solutions == 0) continue;
    ++best.graspable;
    previous = h.q_min_u_f;
    if (h.min_u_f < best.holding.min_u_f) {
      best.point = at;
      best.pose = planarOf(pose);
      best.holding = h;
    }
  }
  return best;
}

}  // namespace pgb
