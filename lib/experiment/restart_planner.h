// The collision recovery's last resort for every CHOMP run (book and drill alike,
// lib/chomp/README.md "Collision recovery"): ChompProblem::restart_path planned by RRT-Connect,
// the planner of the pregrasp_rrtconnect baseline (baselines/ompl_baselines.h). Internal to
// lib/experiment.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "core/clock.h"
#include "records/runner_options.h"
#include "tasks/context.h"

namespace pgb::bench {

/// A planner from a start to `goal` in ctx's world (the held object included), n_points
/// waypoints, drawn from `seed` (the case's, so every algorithm of a case draws alike), within
/// what is left of the run's time (run_limit_s from run_start; 0 = the planner's own backstop).
std::function<std::optional<MatX>(const VecX&)> restartPlanner(
    const TaskContext& ctx, const VecX& goal, const RunnerOptions& options, int n_points,
    std::uint64_t seed, Clock::time_point run_start, double run_limit_s);

}  // namespace pgb::bench
