// The drill experiment of paper §VI-B on one case: Reconfiguration CHOMP with the start on
// the table plane (z, roll, pitch fixed) and the drill's start cost u_R* = beta_f u_f +
// beta_d u_d (drill/drill_cost.h) from a seed that grasps the drill where it lies (o_s), and
// the validation of the lift.
//
// A case is (scene, seed): the seed file's start poses are the drill's initial poses o_s
// (uniform on the table among those the hand can grasp without collision). The batch runner
// (batch/batch.h) runs every weighting of the config's `drill` map (RunnerOptions::drill) on
// every case of a drill scene. A run returns a RunRecord (schema 1) and a DrillTrace with what
// the record's other fields do not hold: o_s, o_tau after every iteration (the optimizer's
// steps, Fig. 9), the cost parts and the torque check; the record carries it as its `drill`
// field.
//
// Record fields of a drill run (lib/records/README.md "Drill runs"): algorithm
// "reconfiguration_chomp/beta_f=<x>/beta_d=<y>", protocol single or equal_iterations, alpha
// 0.5 (not used);
// cost.reconfiguration = u_R*(o_tau), cost.transport = U_T (smoothness + obstacle + self),
// cost.total = U_T + u_R*, the objective CHOMP minimises; grasp_pose = o_tau; push_path =
// [o_s, o_tau] (the slide u_d measures).
//
// Status, first failure found: numerical, timeout, collision (exact FCL check of the whole
// trajectory, as the book runs), joint_limits, constraint, goal, torque (a joint's static
// gravity torque, arm plus drill, above torque_limit_fraction of its URDF effort limit at some
// waypoint), error (an exception).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "drill/drill_cost.h"
#include "experiment/algorithms.h"
#include "records/record.h"
#include "records/runner_options.h"

namespace pgb::bench {

/// alpha of the drill runs' records (alpha weighs the book's pushing cost; not used here).
inline constexpr double kDrillRecordAlpha = 0.5;

/// The drill's parameters of a scene for one weighting and initial pose o_s.
DrillCostParams drillCostParams(const TaskContext& ctx, const DrillWeights& w, const Pose2& start,
                                const DrillSettings& settings);

/// What a drill run's record has no field for.
struct DrillTrace {
  std::string key;  ///< the record's key
  std::string scene;
  std::string robot;  ///< the robot model's name (the platform the sweep tables group by)
  int seed = 0;
  DrillWeights weights;
  Pose2 start;                ///< o_s
  Pose2 grasp;                ///< o_tau of the result
  std::vector<Pose2> steps;   ///< o_tau after each iteration; [0] the projected seed
  DrillCostParts seed_parts;  ///< u_f, u_d at the projected seed
  DrillCostParts parts;       ///< at the result
  TorqueCheck torque;         ///< of the result's trajectory
  /// max_j |tau_j| / effort_j at the lift (waypoint 0) of the seed (o_s) and of the result
  /// (o_tau), full URDF limits.
  double seed_lift_ratio = 0.0;
  double lift_ratio = 0.0;
  Vec3 arm_base = Vec3::Zero();  ///< world position of the holding arm's first joint
  bool success = false;
  std::string status;
};
nlohmann::json toJson(const DrillTrace& t);

struct DrillRun {
  RunRecord record;
  DrillTrace trace;
};

/// Algorithm name of a weighting in the records: startset_chomp for beta_f = beta_d = 0 (no
/// start cost), else reconfiguration_chomp/beta_f=F/beta_d=D.
std::string drillAlgorithm(const DrillWeights& w);

/// The base of a drill run's record: key, case, algorithm and the options echoed (the CHOMP
/// options of options.drill for the protocol, the drill settings, the validation tolerances
/// and the master seed).
RunRecord newDrillRecord(const SceneSetup& setup, int seed, const DrillWeights& w,
                         const RunnerOptions& options, Protocol protocol = Protocol::Single);

/// The algorithm names of a drill scene's runs, one per weighting of options.drill.
std::vector<std::string> drillAlgorithms(const RunnerOptions& options);

/// One run on seed `seed` of the scene, with options.drill's CHOMP options (max_iterations
/// fixed and the early stop disabled under equal_iterations, as for the book). The record's
/// `drill` field holds the trace. Never throws for a failed run: an exception becomes status
/// error with its message, but a std::logic_error (a bug, e.g. a seed index out of range) is
/// thrown on and stops the batch.
DrillRun runDrill(SceneSetup& setup, int seed, const DrillWeights& w, const RunnerOptions& options,
                  Protocol protocol = Protocol::Single);

}  // namespace pgb::bench
