// The transport problem of a scene for CHOMP (eq. 5): the robot holding the object,
// the start constrained to one piece of the constraint surface, and optionally the
// reconfiguration cost as the start cost (eq. 12).
#pragma once

#include "chomp/chomp_options.h"
#include "chomp/chomp_problem.h"
#include "chomp/start_cost.h"
#include "push/start_cost_map.h"
#include "tasks/context.h"

namespace pgb {

/// u_R* from the pushing cost map, as CHOMP's start cost (m of object travel).
class PushStartCost : public StartCost {
 public:
  explicit PushStartCost(const StartCostMap& map) : map_(map) {}
  double value(const Pose2& o, Eigen::Vector3d* grad) const override { return map_.value(o, grad); }

 private:
  const StartCostMap& map_;
};

/// The ChompProblem of a scene. surface < 0: plain CHOMP (fixed start, no start cost);
/// otherwise the start is constrained to scene.constraint[surface], with start_cost
/// (may be null) on it.
ChompProblem transportProblem(const TaskContext& ctx, int surface, const StartCost* start_cost);

/// The transport cost U_T of a trajectory (N x dof, N >= 3): CHOMP's smoothness, obstacle and
/// self-collision terms with the weights of `options` (n_points is taken from the
/// trajectory) over every waypoint but the fixed goal, the start term 0. It is what every
/// CHOMP variant minimises besides its start term, and what every result, CHOMP's or a
/// baseline's, is scored with.
ChompCosts transportCosts(const TaskContext& ctx, const ChompOptions& options, const MatX& xi);

/// StartConstraint of one piece of the scene's constraint surface.
StartConstraint startConstraint(const TaskContext& ctx, int surface);

/// StartConstraint that holds the object at `object_pose` (all six components): the start
/// may move only where the arm keeps grasping the object there (the redundant arm's
/// self-motion), the start of Pre-Grasp CHOMP at o*.
StartConstraint objectPoseConstraint(const TaskContext& ctx, const Iso3& object_pose);

}  // namespace pgb
