// Start cost u(x, y, theta) on the constraint surface (the reconfiguration cost u_R* of
// eq. 4) and its lifting into joint space (eq. 12) by workspace projection: the object
// pose o = FK_tip(q_0) T_g is projected to its world (x, y, heading) - the constrained
// components are dropped - and u's gradient is pulled back with the exact chain rule
// J^T grad u, J the rows (vx, vy, theta rate) of the object frame Jacobian.
//
// Why J^T and not the pseudo-inverse J^+ grad u: J^T grad u is the gradient of the composite
// q -> u(proj(FK(q) T_g)), so it adds consistently to the other terms' gradients and the
// covariant step A^-1 (.) stays a descent direction of the total cost; J^+ grad u is the
// least-norm joint motion that moves the object along grad u, which has different units
// (it scales with 1/|J|^2 rather than |J|), is not the gradient of anything and blows up
// near singular arm configurations.
#pragma once

#include "robot/kinematics.h"

namespace pgb {

/// u(x, y, theta): world position (m) and heading (rad) of the object on its surface.
class StartCost {
 public:
  virtual ~StartCost() = default;
  /// Value; d/d(x, y, theta) in *grad when non-null. Must be safe to call concurrently.
  virtual double value(const Pose2& o, Eigen::Vector3d* grad) const = 0;
  /// The cost as CHOMP charges it at the start waypoint q_0 (data after forwardKinematics
  /// at q_0; the object at linkPose(tip_link) * grasp), with its gradient w.r.t. q_0 (dof)
  /// into *grad when non-null. The default is the lifted planar cost liftedStartCost(). A
  /// cost that depends on the arm's configuration and not only on the object's planar pose
  /// (the drill's joint-torque cost, drill/drill_cost.h) overrides it; `scratch` is a
  /// kinematics workspace of the same model it may overwrite (e.g. for finite differences).
  virtual double valueAtStart(const RobotModel& model, const KinematicsData& data,
                              KinematicsData& scratch, int tip_link, const Iso3& grasp,
                              VecX* grad) const;
};

/// A quadratic bowl 1/2 [(x-x0)^2 + (y-y0)^2] * k_xy + 1/2 wrap(theta-theta0)^2 * k_theta.
class QuadraticStartCost : public StartCost {
 public:
  QuadraticStartCost(const Pose2& minimum, double k_xy, double k_theta)
      : min_(minimum), k_xy_(k_xy), k_th_(k_theta) {}
  double value(const Pose2& o, Eigen::Vector3d* grad) const override;

 private:
  Pose2 min_;
  double k_xy_, k_th_;
};

/// World (x, y, heading) of an object pose, heading = yaw of R = Rz(yaw) Ry(pitch) Rx(roll).
Pose2 planarProjection(const Iso3& object);

/// Lifted start cost at data (after forwardKinematics at q_0): u(proj(FK_tip(q_0) T_g));
/// its joint-space gradient (dof) into *grad when non-null (eq. 12).
double liftedStartCost(const RobotModel& model, const KinematicsData& data, int tip_link,
                       const Iso3& grasp, const StartCost& cost, VecX* grad);

}  // namespace pgb
