#include "experiment/drill_torque_report.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "drill/drill_holding.h"

namespace pgb::bench {

namespace {

std::string r3(double v) { return formatNumber(std::round(v * 1000.0) / 1000.0); }

std::string poseText(const Pose2& p) {
  return "(" + r3(p.x) + ", " + r3(p.y) + ", " + r3(p.theta) + ")";
}

std::string holdingText(const HoldingTorque& h) {
  if (h.solutions == 0) return "no collision-free grasp";
  return "least u_f " + formatNumber(std::round(h.min_u_f * 10.0) / 10.0) +
         " N^2 m^2 and least ratio " + r3(h.min_ratio) + " over " + std::to_string(h.solutions) +
         " grasps";
}

void reportOptimum(std::ostream& out, const SceneSetup& setup, const DrillTorqueReportOptions& o) {
  const TaskContext& ctx = setup.context();
  const Seed& seed = setup.seeds().seeds.front();
  const DrillCostParams p = drillParamsOf(ctx, seed.object);
  HoldingOptions h;
  h.attempts = 4;
  const TorqueOptimum all =
      bruteForceTorqueOptimum(ctx, p, o.step_m, o.yaw_step_rad, h, o.rng_seed);
  const TorqueOptimum turn =
      bruteForceTorqueOptimum(ctx, p, o.step_m, o.yaw_step_rad, h, o.rng_seed, &seed.point);
  Rng rng(deriveSeed(o.rng_seed, "torque-optimum/o_s"));
  h.attempts = 16;
  const HoldingTorque at_start = holdingTorque(ctx, p, seed.point, {seed.start}, h, rng);
  out << "  torque optimum (seed 0, grid " << formatNumber(o.step_m) << " m and "
      << r3(o.yaw_step_rad) << " rad, " << all.graspable << " of " << all.cells
      << " poses graspable): o_s " << poseText(seed.object) << " " << holdingText(at_start)
      << "; least u_f at " << poseText(all.pose) << ", "
      << r3(std::hypot(all.pose.x - seed.object.x, all.pose.y - seed.object.y)) << " m from o_s, "
      << holdingText(all.holding) << "; best pure rotation about o_s: " << poseText(turn.pose)
      << " " << holdingText(turn.holding) << "\n";
}

}  // namespace

int reportDrillTorques(std::ostream& out, const SceneSetup& setup,
                       const DrillTorqueReportOptions& options) {
  const TaskContext& ctx = setup.context();
  const SeedSet& seeds = setup.seeds();
  KinematicsData data(ctx.model());
  const DrillCostParams p0 = drillParamsOf(ctx, Pose2{});
  // An unreachable goal has no configuration to hold the tool in.
  const bool has_goal = ctx.goal().reachable && ctx.goal().q.size() == ctx.model().dof();
  const std::string goal =
      has_goal ? r3(holdingRatio(ctx.model(), data, ctx.goal().q, p0)) : "- (goal unreachable)";
  int over = 0, over_any = 0;
  HoldingOptions h;
  for (const Seed& s : seeds.seeds) {
    const DrillCostParams p = drillParamsOf(ctx, s.object);
    over += holdingRatio(ctx.model(), data, s.start, p) > 1.0;
    Rng rng(deriveSeed(options.rng_seed, "holding/" + std::to_string(s.id)));
    over_any += !holdingTorque(ctx, p, s.point, {s.start}, h, rng).feasible();
  }
  out << "  torque: " << formatNumber(ctx.scene().object.mass_kg)
      << " kg held; largest |tau| / effort at the goal " << goal
      << "; the seeds' grasps at o_s above the limits: " << over << " of " << seeds.seeds.size()
      << "; o_s where none of " << h.attempts
      << " IK problems finds a grasp within them: " << over_any << "\n";
  if (options.optimum && !seeds.seeds.empty()) reportOptimum(out, setup, options);
  return over;
}

}  // namespace pgb::bench
