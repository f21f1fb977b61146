// The drill task's reconfiguration cost (paper §VI-B, eq. 16) and its lift feasibility.
//
//   u_R*(o_tau) = beta_f u_f + beta_d u_d
//
// * u_d, the reconfiguration length: the translational distance of o_tau (the drill's pose at
//   the trajectory's start, FK(q_0) T_g) from its initial pose o_s, in the table plane (on the
//   constraint surface the heights agree). It is written sqrt(d^2 + delta^2) - delta with a
//   small delta (default 1 mm): the distance itself has a kink at d = 0, where the seeds start,
//   and its gradient would flip direction at every step across o_s; the smoothed form differs
//   from d by less than delta. Its joint-space gradient is J_xy^T grad u_d, J_xy the (x, y) rows
//   of the object frame's point Jacobian: the exact gradient of q_0 -> u_d(FK(q_0) T_g), which is
//   what the CHOMP start-cost interface expects (a Euclidean gradient w.r.t. q_0 that is added
//   to the other terms' and passed through A^-1). The paper passes the vector o_tau - o_s
//   through the pseudo-inverse instead; J^+ v is the least-norm joint motion that moves the
//   drill by v, not a gradient: it has other units, does not combine with the other terms'
//   gradients and blows up near singular configurations (start_cost.h says the same of the
//   pushing cost).
// * u_f, the joint-torque cost: the drill's weight F = (0, 0, -m g) held at its centre of mass
//   needs the joint torques tau = J^T F (J the 3 x dof translational Jacobian of that point),
//   and u_f = sum_i tau_i^2 = F^T J J^T F (N^2 m^2). The paper prints eq. 17 as F^T J^T J F,
//   which is not defined for a 3 x dof J and a 3-vector F (J^T J is dof x dof); read with
//   tau = J^T F, as the paper's own text defines the torque, the sum of squared torques is
//   F^T J J^T F. u_f depends on the configuration q_tau = q_0 itself, not only on o_tau (a
//   7-DOF arm holds the drill at one pose in many ways), so DrillStartCost overrides the
//   start-cost interface's joint-space entry; its gradient is a central difference in each
//   joint of q_0, as the paper computes it (the exact one needs the kinematic Hessian).
//
// Feasibility of a lift: the static gravity torques of the arm's own links (URDF masses) plus
// the drill as a point mass at its centre of mass, at every waypoint, within the URDF's effort
// limits (optionally a fraction of them). Quasi-static: velocities and accelerations of the
// lift are not counted, as in u_f.
#pragma once

#include "chomp/start_cost.h"
#include "robot/kinematics.h"

namespace pgb {

/// What the drill cost needs of the task: the drill's mass and centre of mass, the holding
/// link and the initial pose o_s.
struct DrillCostParams {
  double beta_f = 1.0;                 ///< weight of u_f, per N^2 m^2
  double beta_d = 1.0;                 ///< weight of u_d, per m
  double mass_kg = 1.8;                ///< drill mass
  Vec3 com_in_tip = Vec3::Zero();      ///< drill's centre of mass in the holding link's frame, m
  int tip_link = -1;                   ///< holding link; -1 = the model's tip
  Pose2 start;                         ///< o_s (world x, y, heading)
  double gravity = 9.81;               ///< m/s^2
  double distance_smoothing_m = 1e-3;  ///< delta of u_d
  double fd_step_rad = 1e-4;           ///< central-difference step of grad u_f
  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// The two parts at one configuration, unweighted, and the weighted total.
struct DrillCostParts {
  double u_f = 0.0;  ///< N^2 m^2
  double u_d = 0.0;  ///< m
  double total = 0.0;
};

/// u_d of a planar pose, with d/d(x, y) into *grad_xy when non-null.
double drillDistanceCost(const Pose2& o, const Pose2& start, double smoothing_m,
                         Eigen::Vector2d* grad_xy);

/// u_f = F^T J J^T F at data (after forwardKinematics); J at the drill's centre of mass.
double drillTorqueCost(const RobotModel& model, const KinematicsData& data,
                       const DrillCostParams& p);

/// Central-difference gradient of u_f w.r.t. q (step h per joint); scratch is overwritten.
VecX drillTorqueCostGradient(const RobotModel& model, KinematicsData& scratch, const VecX& q,
                             const DrillCostParams& p, double h);

/// u_R* of eq. 16 as CHOMP's start cost. value(Pose2) is the part that is a function of the
/// planar pose (beta_d u_d); valueAtStart adds beta_f u_f of the configuration.
class DrillStartCost : public StartCost {
 public:
  explicit DrillStartCost(const DrillCostParams& params);
  double value(const Pose2& o, Eigen::Vector3d* grad) const override;
  double valueAtStart(const RobotModel& model, const KinematicsData& data, KinematicsData& scratch,
                      int tip_link, const Iso3& grasp, VecX* grad) const override;
  /// Both parts at data (after forwardKinematics at q_0); grasp = T_g.
  DrillCostParts parts(const RobotModel& model, const KinematicsData& data,
                       const Iso3& grasp) const;
  const DrillCostParams& params() const { return p_; }

 private:
  DrillCostParams p_;
};

/// Gravity torques at one configuration: the links' weights plus the drill's (mass at
/// com_in_tip of the holding link) — gravityTorques() with the drill as payload.
VecX liftTorques(const RobotModel& model, const KinematicsData& data, const DrillCostParams& p);

struct TorqueCheck {
  bool feasible = true;
  double max_ratio = 0.0;  ///< max over waypoints and joints of |tau| / (fraction * effort)
  int waypoint = -1;       ///< where max_ratio is reached
  int joint = -1;
  double torque = 0.0;  ///< tau there, N m
  double limit = 0.0;   ///< the allowed |tau| there, N m
};

/// Checks liftTorques at every waypoint (rows of traj) against limit_fraction * effort;
/// a joint without an effort limit (0) is not checked. scratch is overwritten.
TorqueCheck checkLiftTorques(const RobotModel& model, KinematicsData& scratch, const MatX& traj,
                             const DrillCostParams& p, double limit_fraction = 1.0);

}  // namespace pgb
