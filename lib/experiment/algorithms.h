// The algorithms of paper §VI-A on one case (scene, seed), and the validation that decides
// a run's status. Everything a scene's runs share (the task context, the seeds, the pushing
// lattice and its cost map, the arm-feasible pushes to the constraint surface and the start
// cost made of them, its argmin, the push-arm paths) lives in a SceneSetup, built once and
// computed lazily. A SceneSetup may be shared by any number of threads: each lazy part is
// computed once (std::call_once; the push-arm path once per lattice state) and read-only
// afterwards, and every random draw comes from a generator seeded by the run key, the scene
// or the lattice state, so results do not depend on which thread computes what, or in what
// order.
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
#include "records/record.h"
#include "records/runner_options.h"
#include "tasks/reconfiguration.h"
#include "tasks/seeds.h"
#include "tasks/surface_feasibility.h"

namespace pgb::bench {

/// The task context options of a task's runs: the defaults for the book; for the drill,
/// CHOMP also sees the spheres of the links fixed to the chain's base (the pedestal and the
/// other arm, held at q = 0 pointing up), which the book runs leave to the exact check:
/// lifting the drill swings the elbow past the other arm. The iiwa platform's pedestal (link
/// iiwa_base) gets no spheres (it is left to the exact check).
ContextOptions contextOptionsFor(TaskType task);

class SceneSetup {
 public:
  /// Loads the scene and its seed file (default: seeds/<scene name>.yaml beside the scene
  /// file); bad input is an InputError. `context` configures the task context (body spheres,
  /// distance field, IK); default: contextOptionsFor() the scene's task.
  SceneSetup(const std::string& scene_file, const RunnerOptions& options,
             const std::string& seeds_file = "",
             const std::optional<ContextOptions>& context = std::nullopt);

  const std::string& sceneFile() const { return scene_file_; }
  const std::string& seedsFile() const { return seeds_file_; }
  const TaskContext& context() const { return *ctx_; }
  SeedSet& seeds() { return seeds_; }
  const SeedSet& seeds() const { return seeds_; }

  /// Threads that may build the per-robot precomputation (the arm-aware lattice's reach
  /// map) when reconfiguration() needs it; results do not depend on it. Default 1.
  void setPrecomputeThreads(int threads) { precompute_threads_ = std::max(1, threads); }

  /// The pushing lattice and cost map, built on first use (once, whichever thread asks).
  const Reconfiguration& reconfiguration();
  /// The arm-feasible pushes to every cell of the constraint surface
  /// (tasks/surface_feasibility.h), computed on first use by the scene's push planner; the
  /// grasps are tried with generators seeded by master_seed.
  const SurfaceFeasibility& surface();
  /// Time to compute surface(), s (0 before it returned).
  double surfaceTime() const { return surface_time_s_; }
  /// u_R on the surface: the cost of the least-cost push the arm follows
  /// (ArmFeasibleStartCost). Reconfiguration CHOMP's start cost and every algorithm's score.
  const StartCost& startCost();
  /// The least-cost graspable pose of the surface that a followed push reaches (Pre-Grasp
  /// CHOMP's o_tau); nullopt when there is none.
  const std::optional<Reconfiguration::Best>& argmin();
  /// The arm following the push to lattice state `goal`, planned once per state by the
  /// scene's ArmPushPlanner (seeded deriveSeed(master_seed, "push_arm/<scene>"), whose
  /// verdicts belong to the lattice's actions, so that no result depends on which states
  /// were asked for first). Thread-safe: one thread plans a state's path, others wait.
  const PushArmResult& pushArm(StateId goal);

 private:
  struct PushArmEntry {
    std::once_flag once;
    PushArmResult result;
  };
  std::string scene_file_, seeds_file_;
  std::uint64_t master_seed_;
  bool arm_aware_ = false;
  PushOptions push_;
  PushArmOptions push_arm_options_;
  int precompute_threads_ = 1;
  std::unique_ptr<TaskContext> ctx_;
  SeedSet seeds_;
  std::once_flag rec_once_, planner_once_, surface_once_;
  std::unique_ptr<Reconfiguration> rec_;
  std::unique_ptr<ArmPushPlanner> planner_;
  SurfaceFeasibility surface_;
  std::unique_ptr<ArmFeasibleStartCost> start_cost_;
  std::optional<Reconfiguration::Best> argmin_;
  double surface_time_s_ = 0.0;
  ArmPushPlanner& planner();
  std::mutex push_arm_mutex_;  // guards the map, not the entries
  std::map<StateId, std::unique_ptr<PushArmEntry>> push_arm_;
};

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
