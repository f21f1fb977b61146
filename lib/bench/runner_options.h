// RunnerOptions: every setting of `pregrasp-bench run` (configs/book.yaml maps onto it
// one-to-one): the CHOMP options, the cost weighting alpha (paper eq. 2), the scale of
// the reconfiguration cost, the algorithms and the seeds of the random draws.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/record.h"
#include "chomp/chomp_options.h"
#include "scene/yaml_reader.h"

namespace pgb::bench {

/// The algorithms of paper §VI-A, by their record names.
const std::vector<std::string>& knownAlgorithms();

/// A weighting of the drill's start cost u_R* = beta_f u_f + beta_d u_d (paper §VI-B).
struct DrillWeights {
  double beta_f = 0.0;  ///< per N^2 m^2
  double beta_d = 0.0;  ///< per m
};

/// The CHOMP options of the drill runs by default: the book's but lambda = 1000. The drill's
/// start costs are stiff (u_d's gradient has magnitude beta_d right up to o_s); at 100 the
/// start overshoots and o_tau wanders by up to 0.15 m between iterations. The free start
/// still reaches its optimum within about 60 iterations.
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
  /// beta_f x beta_d, beta_f outermost, in the order given.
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
  /// Algorithms run on every case, in this order (knownAlgorithms()).
  std::vector<std::string> algorithms = knownAlgorithms();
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
  /// along the final push (planPushArm re-plans around what it cannot follow, at most
  /// PushArmOptions::max_replans times).
  bool arm_aware_push = true;
  /// Largest joint step between the exact collision checks of a trajectory, rad.
  double check_step_rad = 0.04;
  /// Joint-limit and goal tolerances of the validation, rad.
  double joint_tolerance_rad = 1e-9;
  /// Start-constraint residual allowed by the validation.
  double constraint_tolerance = 1e-6;
  /// Wall-clock limit of one run, s; 0 = none. It counts from when the scene's shared data
  /// (lattice, cost map, argmin; built once per scene) are ready and covers the rest of the
  /// run: IK, CHOMP (which stops at the time left) and the validation with the push-arm
  /// planning. A run over it is recorded with status timeout. Echoed in the records only
  /// when set, so the keys of runs without a limit do not change.
  double run_time_limit_s = 0.0;
  /// The drill scenes' settings.
  DrillSettings drill;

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
/// The keys of a config map, of its `chomp` map and of its `drill` map (whose `chomp` map
/// has the keys of the top-level one).
const std::vector<std::string>& runnerOptionKeys();
const std::vector<std::string>& chompOptionKeys();
const std::vector<std::string>& drillOptionKeys();
RunnerOptions loadRunnerOptions(const std::string& path);

/// Every field, as the records echo it.
nlohmann::json toJson(const ChompOptions& o);
nlohmann::json toJson(const RunnerOptions& o);
nlohmann::json toJson(const DrillSettings& o);

}  // namespace pgb::bench
