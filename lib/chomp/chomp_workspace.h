// ChompWorkspace: every buffer one optimization needs, allocated once from a problem and
// options; the iterations then run without allocating per waypoint. One per thread.
#pragma once

#include <memory>

#include "chomp/chomp_options.h"
#include "chomp/chomp_problem.h"
#include "chomp/obstacle_cost.h"
#include "chomp/self_collision_cost.h"

namespace pgb {

class ChompWorkspace {
 public:
  /// Throws InputError for a malformed problem (missing model or spheres, wrong goal size).
  ChompWorkspace(const ChompProblem& problem, const ChompOptions& options);

  /// Costs at xi by term (weights applied); the total gradient (N x dof, fixed rows 0)
  /// into grad when non-null. Updates the cached kinematics.
  ChompCosts evaluate(const MatX& xi, MatX* grad);
  ChompWorkspace(const ChompWorkspace&) = delete;  // the cost terms point into it
  ChompWorkspace& operator=(const ChompWorkspace&) = delete;

  const ChompProblem& problem;
  const ChompOptions& options;
  const RobotModel& model;
  SmoothnessMetric metric;
  std::vector<BodySphere> spheres;  ///< body spheres, then the object's
  std::vector<char> is_object;
  TrajectoryKinematics kin;
  std::unique_ptr<ObstacleCost> obstacle;   ///< null without an SDF
  std::unique_ptr<SelfCollisionCost> self;  ///< null when self_weight is 0
  VecX g0;                                  ///< A_s^-1 e_0 (start free only)
  MatX grad, step, smooth_grad, column;     ///< scratch
  VecX start_grad;
  KinematicsData scratch;
  int start_link = -1;  ///< link and grasp used by the start cost
  Iso3 start_grasp = Iso3::Identity();
};

}  // namespace pgb
