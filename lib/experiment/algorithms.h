// The algorithms of paper §VI-A on one case (scene, seed), and the validation that decides
// a run's status; what a scene's runs share is its SceneSetup (experiment/scene_setup.h).
//
// Costs (paper eq. 2): total = alpha s u_R(o_tau) + max(1 - alpha, 1e-3) U_T, with u_R the
// length of the least-cost push to o_tau that the push arm follows (m; SceneSetup::startCost,
// tasks/surface_feasibility.h), s = RunnerOptions::cost_scale_per_m and U_T the transport cost of
// transportCosts() (smoothness + obstacle + self over every waypoint but the goal, weights
// applied), the same function for every algorithm. Records hold cost.reconfiguration = s u_R
// and cost.transport = U_T. The floor on U_T's share keeps a transport in the objective at
// alpha = 1, where the paper's total is s u_R alone: without it any trajectory, however
// close to the obstacles, would score the same.
//
// Reconfiguration CHOMP minimises U_T + w u_R with w = alpha s / max(1 - alpha, 1e-3): the
// total divided by the transport's share, so its optimiser's objective and the score differ
// by a constant factor only. Pre-Grasp and Start-Set CHOMP minimise U_T (their start term is
// constant or absent) and are scored by the same total.
#pragma once

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "chomp/chomp_options.h"
#include "experiment/scene_setup.h"
#include "records/record.h"
#include "records/runner_options.h"
#include "tasks/reconfiguration.h"
#include "tasks/seeds.h"
#include "tasks/surface_feasibility.h"

namespace pgb::bench {

/// The base of a record: key, case, algorithm, protocol, alpha and the options echoed.
RunRecord newRecord(const SceneSetup& setup, int seed, const std::string& algorithm,
                    Protocol protocol, const RunnerOptions& options);

/// One run of `algorithm` (not best_of) on seed `seed` of the scene. Never throws for a
/// failed run: exceptions become status error with their message.
RunRecord runAlgorithm(SceneSetup& setup, int seed, const std::string& algorithm, Protocol protocol,
                       const RunnerOptions& options);

/// The time-matched protocol (paper §VI-A1, H1) for one algorithm on one case: `first` is its
/// first run (runAlgorithm with Protocol::TimeMatched); while the time used is below budget_s
/// (the slowest algorithm's first run on the case), restarts from a new start drawn uniformly
/// on the constraint surface (Rng(deriveSeed(master_seed, "<key>/restarts"))), Pre-Grasp
/// CHOMP from a new IK solution at o*, the cost map reused. Keeps the best run (a success
/// before a failure, then the lower total cost); time_s and iterations are summed over all
/// runs, restarts counts the restarts. The number of restarts depends on the machine's speed.
RunRecord runTimeMatched(SceneSetup& setup, int seed, const std::string& algorithm,
                         const RunnerOptions& options, const RunRecord& first, double budget_s);
/// a is a better run than b: a success before a failure, then the lower total cost.
bool betterRun(const RunRecord& a, const RunRecord& b);

/// best_of from the records of pregrasp_chomp and startset_chomp on the same case: the
/// success of lower total cost (ties: pregrasp); time_s and iterations are their sums.
RunRecord bestOf(const SceneSetup& setup, int seed, Protocol protocol, const RunnerOptions& options,
                 const RunRecord& pregrasp, const RunRecord& startset);

/// Marks r failed with status s and the message.
void failRun(RunRecord& r, RunStatus s, const std::string& message);
/// The end of a run: time_s = cost_map_s + prepare_s (what came before the optimiser or
/// planner) + optimize_s + validate_s, non-finite parts counted as 0. A run whose own wall
/// time since t_run is over limit_s (> 0) times out, whatever it found, unless it already
/// failed numerically (which says more) or timed out.
void finishRun(RunRecord& r, double prepare_s, std::chrono::steady_clock::time_point t_run,
               double limit_s);

/// Share of U_T in the total: max(1 - alpha, 1e-3) (header comment).
double transportShare(double alpha);
/// Start-cost weight of Reconfiguration CHOMP for alpha and s (header comment).
double startCostWeight(double alpha, double scale);
/// The score of a result (header comment): alpha * reconfiguration + share * transport.
double totalCost(double alpha, double reconfiguration, double transport);
/// The record's optimizer field from a CHOMP result.
OptimizerTrace traceOf(const ChompResult& res);

}  // namespace pgb::bench
