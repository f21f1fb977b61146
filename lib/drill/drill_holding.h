// Holding the drill where it rests on the table: the static joint torques of the arm that
// grasps it at a pose of the plane surface, over the arm's redundancy (several IK solutions),
// and the pose of least torque found by brute force over the table (paper §VI-B: "the pose
// and weight of the drill make it impossible to find a valid grasp due to joint torque
// limits").
//
// Torques are liftTorques (drill/drill_cost.h): the arm's links plus the drill, static, at
// g = 9.81 m/s^2. The ratio of a configuration is max_j |tau_j| / effort_j over the joints
// with an effort limit; above 1 the arm cannot hold the drill there. u_f is the paper's torque
// cost of the drill's weight alone (F^T J J^T F).
#pragma once

#include <limits>
#include <vector>

#include "drill/drill_cost.h"
#include "tasks/context.h"
#include "tasks/surface.h"

namespace pgb {

/// The drill's cost parameters of a drill scene (weights 1): its mass, its centre of mass (the
/// object frame's origin) in the holding link's frame, the holding link and o_s = start.
DrillCostParams drillParamsOf(const TaskContext& ctx, const Pose2& start);

/// The largest |tau_j| / effort_j of holding the drill at configuration q (joints without an
/// effort limit left out); scratch is overwritten.
double holdingRatio(const RobotModel& model, KinematicsData& scratch, const VecX& q,
                    const DrillCostParams& p);

struct HoldingTorque {
  int solutions = 0;  ///< collision-free IK solutions within the limits found
  double min_ratio = std::numeric_limits<double>::infinity();  ///< least ratio over them
  double min_u_f = std::numeric_limits<double>::infinity();    ///< least u_f over them, N^2 m^2
  VecX q_min_ratio;                                            ///< the solution of least ratio
  VecX q_min_u_f;                                              ///< the solution of least u_f
  bool feasible() const { return min_ratio <= 1.0; }
};

struct HoldingOptions {
  int attempts = 16;    ///< IK problems per pose: the guesses first, then random starts
  int ik_restarts = 4;  ///< random restarts inside each IK problem
};

/// The torques of holding the drill at surface point `at`, over the collision-free grasps IK
/// finds from each of `guesses` and then from random starts (rng), `options.attempts` IK
/// problems in all.
HoldingTorque holdingTorque(const TaskContext& ctx, const DrillCostParams& p,
                            const SurfacePoint& at, const std::vector<VecX>& guesses,
                            const HoldingOptions& options, Rng& rng);

/// The brute-force minimum of u_f over a grid of the plane surface: every point of
/// surfaceGrid(step_m, yaw_step_rad) (or, with rotation_only, the grid's headings at `about`'s
/// x, y: a pure rotation about the drill's own centre), each pose's least u_f over its grasps.
struct TorqueOptimum {
  SurfacePoint point;
  Pose2 pose;             ///< world planar pose of the optimum
  HoldingTorque holding;  ///< the torques there
  int cells = 0;          ///< grid poses tried
  int graspable = 0;      ///< of those, with a collision-free grasp
};

TorqueOptimum bruteForceTorqueOptimum(const TaskContext& ctx, const DrillCostParams& p,
                                      double step_m, double yaw_step_rad,
                                      const HoldingOptions& options, std::uint64_t rng_seed,
                                      const SurfacePoint* rotation_only = nullptr);

}  // namespace pgb
