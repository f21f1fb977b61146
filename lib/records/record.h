// One run of one algorithm on one case: the line format of runs.jsonl (schema 1,
// lib/records/README.md "Run record"). Records are written by toJson() and read back
// by recordFromJson(), which checks every field and names the one that is wrong.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.h"
#include "scene/scene.h"

namespace pgb::bench {

/// Version of the record format written in every line's "schema" field.
inline constexpr int kSchemaVersion = 1;

/// How a run was set up (paper §VI): one run, restarts within a time budget, a sweep of the
/// cost weighting alpha, or the same iteration count for every algorithm.
enum class Protocol { Single, TimeMatched, AlphaSweep, EqualIterations };

/// Outcome of a run. Ok is the only status of a successful run.
enum class RunStatus {
  Ok,
  Collision,
  JointLimits,
  Constraint,
  Goal,
  Unreachable,
  PushArm,
  Torque,  ///< drill lift: a joint's gravity torque above its effort limit
  Numerical,
  Timeout,
  Error,
};

const char* toString(Protocol p);
const char* toString(RunStatus s);
/// Exact (case-sensitive) names as written in records; std::nullopt when unknown.
std::optional<Protocol> protocolFromString(std::string_view s);
std::optional<RunStatus> statusFromString(std::string_view s);
std::optional<TaskType> taskFromString(std::string_view s);

/// Cost of the result (paper eq. 2: total = alpha * reconfiguration + (1 - alpha) *
/// transport). NaN when not defined (a failed run); written as null.
struct RunCost {
  double total = std::numeric_limits<double>::quiet_NaN();
  double transport = std::numeric_limits<double>::quiet_NaN();
  double reconfiguration = std::numeric_limits<double>::quiet_NaN();
};

/// Parts of time_s, s. NaN when a part was not measured; written as null.
struct RunTiming {
  double optimize_s = std::numeric_limits<double>::quiet_NaN();
  double cost_map_s = std::numeric_limits<double>::quiet_NaN();
  double validate_s = std::numeric_limits<double>::quiet_NaN();
};

/// What the optimiser did (CHOMP runs; written as the optional field `optimizer`): its own
/// objective (lib/chomp/README.md) at the seed, at the result and at its least iterate, how
/// often the objective it descended rose between iterations (0 for a descent method; a
/// collision recovery's raised weights are a new objective, not a rise), the line search's
/// halvings, and the collision recoveries used.
struct OptimizerTrace {
  bool converged = false;  ///< the convergence test was met
  double objective_seed = 0.0;
  double objective = 0.0;      ///< U of the result, with the options' weights
  double objective_min = 0.0;  ///< least U before the first recovery (all of them without one)
  int rises = 0;
  int backtracks = 0;
  int recoveries = 0;
  int restarts =
      0;  ///< descents restarted from the planner's path (ChompOptions::planner_restarts)
};

struct RunRecord {
  std::string key;    ///< runKey() of the run's parameters
  std::string scene;  ///< scene name
  TaskType task = TaskType::Book;
  int seed = 0;           ///< seed index of the case
  std::string algorithm;  ///< e.g. "reconfiguration_chomp"
  Protocol protocol = Protocol::Single;
  double alpha = 0.5;  ///< cost weighting, in [0, 1]
  bool success = false;
  RunStatus status = RunStatus::Error;
  std::string message;  ///< why the run failed; empty on success
  RunCost cost;
  Pose2 grasp_pose;              ///< object pose at the grasp, world frame (m, rad)
  MatX trajectory;               ///< waypoints x joints, rad; 0 x 0 when there is none
  std::vector<Pose2> push_path;  ///< object poses along the push (m, rad)
  int iterations = 0;            ///< optimiser iterations (summed over restarts)
  double time_s = 0.0;           ///< planning time of the run, s
  int restarts = 0;              ///< random restarts made (time_matched), else 0
  RunTiming time;
  nlohmann::json options = nlohmann::json::object();  ///< options the run used, as given
  /// Drill runs only: the run's trace (experiment/drill.h, DrillTrace: o_s, o_tau after every
  /// iteration, cost parts, torques), written as the optional field `drill`; null otherwise.
  nlohmann::json drill = nullptr;
  /// CHOMP runs only (a time-matched or best_of record: the chosen run's); std::nullopt
  /// otherwise.
  std::optional<OptimizerTrace> optimizer;
};

/// The record as one JSON object (schema 1). Non-finite numbers become null.
nlohmann::json toJson(const RunRecord& r);

/// Reads and checks one record. Errors are InputError "<file>:<line>: <field>: expected ...,
/// got ..."; `file` and `line` only go into messages (line 0: unknown). Every field is
/// required but `drill` (a JSON object when present), and no other field is allowed.
RunRecord recordFromJson(const nlohmann::json& j, const std::string& file = "", int line = 0);

/// 16 lower-case hex digits of a 64-bit value.
std::string hex64(std::uint64_t v);

/// Stable run key: hex of stableHash over the fields joined with a separator (alpha in its
/// shortest round-trip decimal form). Independent of order, threads and platform.
/// `scene_hash` (Scene::contentHash(): the scene file's and its URDF's bytes) is appended
/// when not empty, so that an edited scene gives other keys.
std::string runKey(const std::string& scene, int seed, const std::string& algorithm,
                   Protocol protocol, double alpha, const std::string& config_hash,
                   const std::string& scene_hash = "");

/// Hash of a configuration: hex of stableHash over its compact dump (keys sorted).
std::string configHash(const nlohmann::json& config);

}  // namespace pgb::bench
