// The OMPL baselines' transport planning (issue "Peer baselines"): RRT-Connect or RRT* in the
// arm's joint space (bounds: the model's joint limits), the project's exact collision checker
// (CollisionChecker::check, the held object included) as the state validity checker, OMPL's
// path simplification, and the path resampled to the waypoint count of CHOMP. The runner
// (algorithms.cpp) picks the start states, scores the result with the shared cost function
// and validates it as it does CHOMP's.
//
// Determinism: every random draw comes from the project's Rng seeded by `seed` (the run
// key): the state samplers (a custom allocator: the i-th sampler of a call draws from
// Rng(deriveSeed(seed, "sampler/<i>"))), the planner's and the simplifier's own ompl::RNG
// (setLocalSeed), and the trees use NearestNeighborsLinear (no random pivots). The planner
// ends on its first solution (RRT-Connect) or after a fixed number of iterations (RRT*,
// counted by the termination condition), so the result does not depend on the clock unless
// the wall-clock backstop OmplOptions::time_limit_s is reached.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "records/runner_options.h"
#include "tasks/context.h"

namespace pgb::bench {

enum class OmplPlanner { RrtConnect, RrtStar };

struct OmplPlanResult {
  bool found = false;          ///< an exact solution, simplified and resampled
  bool timeout = false;        ///< not found: the wall-clock backstop was reached
  bool invalid_start = false;  ///< not found: OMPL judged every start state invalid
  std::string message;         ///< why not found
  MatX trajectory;             ///< n_points x dof, row 0 one of the starts, last row the goal
  int start_index = -1;        ///< which of the starts the path leaves from
  int iterations = 0;          ///< calls of the termination condition (about one per iteration)
  int raw_states = 0;          ///< states of the planner's path
  int simplified_states = 0;   ///< states after simplification, before resampling
  double plan_s = 0.0, simplify_s = 0.0;
};

/// Plans from any of `starts` (each of size dof, within limits and collision-free) to `goal`.
/// n_points >= 2: the waypoints of the result (PathGeometric::interpolate keeps the path's
/// vertices, so the resampled path is the simplified one; a simplified path with more states
/// than n_points is resampled by arc length and the new segments re-checked).
/// check_step_rad: the validation's step; the motion validator checks states at most a
/// quarter of it apart (L2, so no joint moves more than that between checks).
/// time_limit_s: wall-clock backstop (the smaller of the options' and this).
/// Thread-safe: everything OMPL allocates is local to the call.
OmplPlanResult planOmpl(const TaskContext& ctx, const std::vector<VecX>& starts, const VecX& goal,
                        OmplPlanner planner, const OmplOptions& options, int n_points,
                        double check_step_rad, double time_limit_s, std::uint64_t seed);

}  // namespace pgb::bench
