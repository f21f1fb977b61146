// Everything a scene's runs share (the task context, the seeds, the pushing lattice and its
// cost map, the arm-feasible pushes to the constraint surface and the start cost made of them,
// its argmin, the push-arm paths) lives in a SceneSetup, built once and computed lazily. A
// SceneSetup may be shared by any number of threads: each lazy part is computed once
// (std::call_once; the push-arm path once per lattice state) and read-only afterwards, and
// every random draw comes from a generator seeded by the run key, the scene or the lattice
// state, so results do not depend on which thread computes what, or in what order.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "records/runner_options.h"
#include "tasks/reconfiguration.h"
#include "tasks/seeds.h"
#include "tasks/surface_feasibility.h"

namespace pgb::bench {

/// The context options of every run, the same for the book and the drill: CHOMP sees the
/// spheres of the links fixed to the chain's base (the other arm, held where the scene holds
/// it: the book's near-edge grasps and the drill's lift swing the elbow past it), but not those
/// of the base links below the shoulders (HERB's `herb_base` with its torso, the iiwa's
/// pedestal `iiwa_base`), which are left to the exact check.
ContextOptions runContextOptions();

class SceneSetup {
 public:
  /// Loads the scene and its seed file (default: seeds/<scene name>.yaml beside the scene
  /// file); bad input is an InputError. `context` configures the task context (body spheres,
  /// distance field, IK); default: runContextOptions().
  SceneSetup(const std::string& scene_file, const RunnerOptions& options,
             const std::string& seeds_file = "",
             const std::optional<ContextOptions>& context = std::nullopt);
  struct NoSeeds {};
  /// The same without a seed file (seeds() is empty), for what needs only the scene's
  /// lattice, surface and pushes (`geometry`).
  SceneSetup(const std::string& scene_file, const RunnerOptions& options, NoSeeds);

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

  /// Frees what the runs computed (the lattice and cost map, the push planner, the surface's
  /// feasibility and start cost, the followed pushes) and the context's distance fields, for a
  /// batch once the scene's last case has run; the rest of the context and the seeds stay. Asking
  /// for any of them afterwards throws std::logic_error. Not to be called while another thread uses
  /// them.
  void releaseComputed();

 private:
  void requireNotReleased(const char* what) const;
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
  bool released_ = false;
  ArmPushPlanner& planner();
  std::mutex push_arm_mutex_;  // guards the map, not the entries
  std::map<StateId, std::unique_ptr<PushArmEntry>> push_arm_;
};

}  // namespace pgb::bench
