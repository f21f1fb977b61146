#include "experiment/restart_planner.h"

#include "baselines/ompl_baselines.h"

namespace pgb::bench {

std::function<std::optional<MatX>(const VecX&)> restartPlanner(
    const TaskContext& ctx, const VecX& goal, const RunnerOptions& options, int n_points,
    std::uint64_t seed, Clock::time_point run_start, double run_limit_s) {
  return [&ctx, goal, ompl = options.ompl, step = options.check_step_rad, n_points, seed, run_start,
          run_limit_s](const VecX& from) -> std::optional<MatX> {
    const double left = run_limit_s > 0 ? run_limit_s - since(run_start) : ompl.time_limit_s;
    if (!(left > 0)) return std::nullopt;
    OmplPlanResult plan =
        planOmpl(ctx, {from}, goal, OmplPlanner::RrtConnect, ompl, n_points, step, left, seed);
    if (!plan.found) return std::nullopt;
    return std::move(plan.trajectory);
  };
}

}  // namespace pgb::bench
