// ChompWorkspace: every buffer one optimization needs, allocated once from a problem and
// options; the iterations then run without allocating per waypoint. One per thread.
#pragma once

#include <memory>

#include "chomp/chomp_options.h"
#include "chomp/chomp_problem.h"
#include "chomp/obstacle_cost.h"
#include "chomp/self_collision_cost.h"
#include "chomp/start_constraint.h"

namespace pgb {

class ChompWorkspace {
 public:
  /// Throws InputError for a malformed problem (missing model or spheres, wrong goal size).
  ChompWorkspace(const ChompProblem& problem, const ChompOptions& options);

  /// Costs at xi by term (weights applied): the objective U = costs.total(). The total
  /// gradient (N x dof, fixed rows 0) into grad when non-null, and the start term's part of
  /// its row 0 (dof) into start_grad when non-null. Updates the cached kinematics.
  ChompCosts evaluate(const MatX& xi, MatX* grad, VecX* start_grad = nullptr);
  /// Multiplies the obstacle and the self-collision weights of the options by these factors
  /// (1: the options' own) for the evaluations that follow: the collision recovery's
  /// continuation.
  void setCollisionScales(double obstacle_scale, double self_scale);
  double obstacleScale() const { return obstacle_scale_; }
  double selfScale() const { return self_scale_; }
  ChompWorkspace(const ChompWorkspace&) = delete;  // the cost terms point into it
  ChompWorkspace& operator=(const ChompWorkspace&) = delete;

  // Copies (a few pointers and small vectors): a workspace made from temporaries stays valid.
  const ChompProblem problem;
  const ChompOptions options;
  const RobotModel& model;
  SmoothnessMetric metric;
  /// The metric with the start held, when the start is free: the fallback direction.
  std::unique_ptr<SmoothnessMetric> fixed_metric;
  std::vector<BodySphere> spheres;  ///< body spheres, then the object's
  std::vector<char> is_object;
  TrajectoryKinematics kin;
  /// The collision terms' refinement of a trajectory with a segment longer than
  /// collision_step_rad (refineTrajectory()), its kinematics and gradient rows.
  RefinedTrajectory refined;
  TrajectoryKinematics fine_kin;
  MatX fine_grad;
  /// Twice the checker's step (ChompProblem::check_step_rad): the longest joint motion of a
  /// segment the collision terms charge as it is.
  double collision_step_rad = 0.08;
  std::unique_ptr<ObstacleCost> obstacle;   ///< null without an SDF
  std::unique_ptr<SelfCollisionCost> self;  ///< null when self_weight is 0
  VecX g0;                                  ///< A_s^-1 e_0 (start free only)
  MatX grad, step, smooth_grad, column;     ///< scratch
  VecX start_grad;                          ///< the start term's gradient at xi (weighted)
  // The line search's trial point and the two parts of the step (transport, start cost).
  MatX trial, trial_grad, step_start;
  VecX trial_start_grad, start_term;
  Mat6X start_jacobian;
  double step_fraction = 1.0;       ///< the line search's last accepted step, a fraction of D
  double held_step_fraction = 1.0;  ///< the same for the step with the start held
  /// Conjugate directions (optimizer.cpp): the last accepted iteration's direction, the
  /// gradient there and <g, M g> of its covariant step (M: D = -M g); empty after a reset.
  MatX cg_direction, cg_gradient;
  double cg_gm = 0.0;
  bool cg_valid = false;
  double start_reach_m = 0.0;  ///< half the object's diagonal in the surface plane (0: none)
  KinematicsData scratch;
  int start_link = -1;  ///< link and grasp used by the start cost
  Iso3 start_grasp = Iso3::Identity();

 private:
  double obstacle_scale_ = 1.0, self_scale_ = 1.0;
};

}  // namespace pgb
