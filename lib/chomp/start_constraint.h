// Start constraint of the transport trajectory (eqs. 13-15): the carried object at the
// first waypoint, o = FK_tip(q_0) T_g, lies on a surface given in the frame T_c:
//   h(q_0) = S pose6(T_c^-1 FK_tip(q_0) T_g) = 0,
// pose6 = (x, y, z, roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll). On the surface the
// selected angles are 0, where this chart is smooth (it is singular only at pitch = +-pi/2).
// Its free coordinates (x, y, yaw) may be bounded: a bound that is crossed becomes one more
// equality row pulling the coordinate back onto it (an active-set correction).
#pragma once

#include <array>
#include <cmath>

#include "robot/kinematics.h"

namespace pgb {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct StartConstraint {
  Iso3 frame = Iso3::Identity();  ///< T_c
  std::array<bool, 6> select{};   ///< constrained components of (x, y, z, roll, pitch, yaw)
  Iso3 grasp = Iso3::Identity();  ///< T_g: object pose in the tip link frame
  int tip_link = -1;              ///< link holding the object; -1 = the model's tip
  /// Bounds of the free (x, y, yaw) in the frame; a coordinate is bounded when min < max
  /// and it is not selected.
  Vec3 free_min = Vec3::Zero();
  Vec3 free_max = Vec3::Zero();
};

/// (x, y, z, roll, pitch, yaw) of T, R = Rz(yaw) Ry(pitch) Rx(roll).
Vec6 pose6(const Iso3& T);

/// E^-1: maps an angular velocity (in the frame the angles are measured in) to
/// (roll, pitch, yaw) rates; valid for |pitch| < pi/2.
Mat3 angleRateMap(const Vec3& rpy);

/// pose6 of the object in the constraint frame and its 6 x dof Jacobian (eq. 15),
/// analytic through frameJacobian and the angle-rate map; data after forwardKinematics.
Vec6 constraintPose(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                    Mat6X* jacobian);

/// Active rows at the current pose: the selected components (target 0) then crossed
/// bounds of free coordinates (target the bound). Returns the row count m <= 6 and fills
/// h (m) and C (m x dof) in their first m rows.
int constraintRows(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                   Vec6& h, Mat6X& C);

/// Norm of the first m entries of v (a plain loop: GCC 12 misreads Eigen's fixed-size head).
inline double headNorm(const Vec6& v, int m) {
  double s = 0.0;
  for (int i = 0; i < m; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

/// |h| of the selected components plus the distance outside the free bounds.
double constraintResidual(const RobotModel& model, const KinematicsData& data,
                          const StartConstraint& c);

}  // namespace pgb
