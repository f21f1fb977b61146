// RunnerOptions: every setting of `pregrasp-bench run` (configs/book.yaml maps onto it
// one-to-one): the CHOMP options, the cost weighting alpha (paper eq. 2), the scale of
// the reconfiguration cost, the algorithms and the seeds of the random draws.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chomp/chomp_options.h"
#include "push/push_options.h"
#include "records/algorithm.h"
#include "records/record.h"
#include "scene/yaml_reader.h"
#include "tasks/context.h"
#include "tasks/push_arm.h"

namespace pgb::bench {

/// Every algorithm `run` knows, by its record name: the CHOMP variants of paper §VI-A and
/// best_of (defaultAlgorithms()), then the OMPL baselines (omplBaselines()).
const std::vector<std::string>& knownAlgorithms();
/// The algorithms of paper §VI-A: reconfiguration_chomp, pregrasp_chomp, startset_chomp,
/// best_of (RunnerOptions' default list).
const std::vector<std::string>& defaultAlgorithms();
/// The OMPL baselines (lib/baselines/ompl_baselines.h): pregrasp_rrtconnect,
/// startset_rrtconnect, pregrasp_rrtstar.
const std::vector<std::string>& omplBaselines();
bool isOmplBaseline(const std::string& algorithm);

/// Settings of the OMPL baselines (`ompl:` in a config). Echoed in a record's options only
/// for the baselines, so the keys of the CHOMP runs do not depend on them.
struct OmplOptions {
  /// Iterations (calls of the termination condition) of RRT-Connect before it gives up;
  /// the planner stops at the first solution, so a success does not depend on the clock.
  int max_iterations = 20000;
  /// Iterations of RRT* (which does not stop at its first solution): a fixed count, so the
  /// result does not depend on the machine's speed.
  int rrtstar_iterations = 1500;
  /// Wall-clock backstop of one planner call, s (a run that reaches it depends on speed).
  double time_limit_s = 60.0;
  /// Start states of startset_rrtconnect: the seed's start plus start_states - 1 drawn
  /// uniformly on the constraint surface (collision-free, o_tau reachable by pushing).
  int start_states = 8;
  /// Surface draws tried per extra start state.
  int start_draws = 20;
  /// Largest extension of a tree, rad (L2 in joint space); 0 = OMPL's default (0.2 times the
  /// joint box's diagonal).
  double range_rad = 0.0;
  /// Run OMPL's PathSimplifier (simplifyMax: shortcutting, B-spline smoothing, vertex
  /// reduction) on the solution.
  bool simplify = true;
  /// The fields above, as the config's `ompl` map names them (core/option_table.h).
  static const OptionTable<OmplOptions>& fields();
  /// Throws InputError naming the first field that breaks its rule.
  void validate() const;
};

/// A weighting of the drill's start cost u_R* = beta_f u_f + beta_d u_d (paper §VI-B).
struct DrillWeights {
  double beta_f = 0.0;  ///< per N^2 m^2
  double beta_d = 0.0;  ///< per m
};

/// The CHOMP options of the drill runs by default: the book's without the start cap
/// (max_start_step_m = 0). The cap keeps a step of the start within one cell of the book's
/// interpolated start-cost map, where that cost is linear; the drill's start cost (u_f of the
/// configuration, u_d of the pose) is analytic and has no cell. With the cap, the start's part
/// of the step is cut to 1 cm at every other iteration and the start zig-zags along the
/// surface: 6 of the main job's 48 drill runs ended at the 200-iteration cap, still falling
/// (median 77 iterations; lambda was 1000 then). Without it all 48 converge (median 40), with a
/// lower mean objective (lib/drill/README.md).
ChompOptions drillChompDefaults();

/// How the drill scenes of a batch run (the `drill` map of a config): Reconfiguration CHOMP
/// with the drill's start cost, once per weighting of beta_f x beta_d on every case. The book
/// scenes do not read it, nor does it enter their records.
struct DrillSettings {
  ChompOptions chomp = drillChompDefaults();  ///< start_cost_weight is 1 (the betas weigh)
  std::vector<double> beta_f = {0.3};         ///< weights of u_f, N^-2 m^-2
  std::vector<double> beta_d = {20.0};        ///< weights of u_d, m^-1
  std::string sweep = "default";              ///< a label of the weightings, echoed in records
  double torque_limit_fraction = 1.0;         ///< share of the URDF effort limits a lift may use
  double distance_smoothing_m = 1e-3;         ///< delta of u_d
  double fd_step_rad = 1e-4;                  ///< central-difference step of grad u_f
  /// Also Start-Set CHOMP on every case: the free start on the table plane with no start
  /// cost (the weighting beta_f = beta_d = 0, run as the problem without a start cost).
  bool start_set = false;
  /// torque_limit_fraction, distance_smoothing_m, fd_step_rad and start_set
  /// (core/option_table.h).
  static const OptionTable<DrillSettings>& fields();
  /// {0, 0} first when start_set, then beta_f x beta_d, beta_f outermost, in the order given.
  std::vector<DrillWeights> weights() const;
};

struct RunnerOptions {
  ChompOptions chomp;
  /// Weighting of reconfiguration (alpha = 1) against transport (alpha = 0) cost, eq. 2.
  double alpha = 0.5;
  /// s: cost units per metre of pushing, so that total = alpha s u_R + (1 - alpha) U_T.
  /// 100 puts s u_R (a push of 0.1-0.5 m) and U_T on the same order on the bundled book
  /// scenes (configs/book.yaml states the measurement).
  double cost_scale_per_m = 100.0;
  /// Algorithms run on every case, in this order (names from knownAlgorithms()).
  std::vector<std::string> algorithms = defaultAlgorithms();
  /// The OMPL baselines' settings.
  OmplOptions ompl;
  /// Master seed: each run draws from Rng(deriveSeed(master_seed, run key)).
  std::uint64_t master_seed = 1;
  /// Seeds per scene (the first ones of the seed file); 0 = all.
  int max_seeds = 0;
  /// Weightings of the alpha_sweep protocol (paper §VI H2, Fig. 8), each in [0, 1].
  std::vector<double> alphas = {0.0, 0.25, 0.5, 0.75, 1.0};
  /// Iteration budget of the equal_iterations protocol (early stop disabled).
  int equal_iterations = 100;
  /// IK attempts for Pre-Grasp CHOMP's start at o_tau (seeded by the seed's start first).
  int grasp_attempts = 10;
  /// Build the pushing lattice with only the sides some push arm can reach
  /// (restrictToArmReach), so that u_R* and its reachable set account for the arm's
  /// kinematic reach; false: the lattice knows nothing of the arm, which is checked only
  /// along the pushes (ArmPushPlanner re-plans around the actions it cannot follow).
  bool arm_aware_push = true;
  /// Largest joint step between the exact collision checks of a trajectory, rad.
  double check_step_rad = 0.04;
  /// Joint-limit and goal tolerances of the validation, rad.
  double joint_tolerance_rad = 1e-9;
  /// Start-constraint residual allowed by the validation.
  double constraint_tolerance = 1e-6;
  /// Wall-clock limit of one run, s; 0 = none. It counts from when the scene's shared data
  /// (lattice, cost map, the surface's arm-feasible pushes; built once per scene) are ready and
  /// covers the rest of the run: IK, CHOMP (which stops at the time left) and the validation with
  /// the push-arm planning. A run over it is recorded with status timeout. Echoed in the records
  /// only when set, so the keys of runs without a limit do not change.
  double run_time_limit_s = 0.0;
  /// The drill scenes' settings.
  DrillSettings drill;
  /// The pushing lattice, push model and start-cost map (config map `push`).
  PushOptions push;
  /// The arm following a push (config map `push_arm`; its threads are the runner's).
  PushArmOptions push_arm;
  /// The task context: body spheres, distance fields, IK (config map `context` with maps
  /// spheres, sdf, ik). The fields every run sets (experiment/scene_setup.h runContextOptions)
  /// are not in the config.
  ContextOptions context;

  /// The scalar fields above (alpha ... run_time_limit_s), as the config's top level names
  /// them (core/option_table.h); the maps and lists are read by their own rules.
  static const OptionTable<RunnerOptions>& fields();
  /// Throws InputError naming the first field that breaks its rule.
  void validate() const;
  /// The CHOMP options a protocol runs with: equal_iterations fixes max_iterations to
  /// equal_iterations and disables the early stop (relative_tolerance 0, no time limit).
  ChompOptions chompFor(Protocol protocol) const;
};

/// Reads a config map (keys of configs/book.yaml); unknown keys and bad values are
/// InputErrors naming file:line:col and the key.
RunnerOptions runnerOptionsFromYaml(const YamlNode& root);
/// The same, starting from `base` instead of the defaults: the keys present override it.
RunnerOptions runnerOptionsFromYaml(const YamlNode& root, const RunnerOptions& base);
/// The keys of a config map, of its `chomp` map, of its `drill` map (whose `chomp` map has
/// the keys of the top-level one) and of its `ompl` map.
const std::vector<std::string>& runnerOptionKeys();
const std::vector<std::string>& chompOptionKeys();
const std::vector<std::string>& drillOptionKeys();
const std::vector<std::string>& omplOptionKeys();
RunnerOptions loadRunnerOptions(const std::string& path);

/// Every field, as the records echo it.
nlohmann::json toJson(const ChompOptions& o);
nlohmann::json toJson(const OmplOptions& o);
/// The `ompl` field only when o.algorithms names a baseline.
nlohmann::json toJson(const RunnerOptions& o);
nlohmann::json toJson(const DrillSettings& o);

}  // namespace pgb::bench
