// Forward kinematics and Jacobians as free functions over (model, data).
// KinematicsData is the per-thread workspace: one per thread, never shared.
//
// Jacobian convention: 6 x dof, world frame; rows 0-2 the linear velocity of the
// point, rows 3-5 the angular velocity of the body. Columns of joints that do
// not move the frame are zero.
#pragma once

#include <vector>

#include "robot/robot_model.h"

namespace pgb {

struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);
  VecX q;
  std::vector<Iso3> frames;         ///< world pose of frame k (0..dof), after forwardKinematics
  std::vector<Vec3> axes_world;     ///< world axis of joint k (0..dof-1)
  std::vector<Vec3> origins_world;  ///< world position of joint k's frame
};

/// Computes every frame's world pose at configuration q (size dof).
void forwardKinematics(const RobotModel& model, KinematicsData& data, const VecX& q);

/// World pose of a link; requires forwardKinematics first.
Iso3 linkPose(const RobotModel& model, const KinematicsData& data, int link);

/// 6-D Jacobian of the frame (link pose * offset), at the frame's origin.
Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const RobotModel& model,
                                                       const KinematicsData& data, int link,
                                                       const Iso3& offset = Iso3::Identity());
/// The same into J (resized as needed), without allocating when J has the right size.
void frameJacobian(const RobotModel& model, const KinematicsData& data, int link,
                   const Iso3& offset, Eigen::Matrix<double, 6, Eigen::Dynamic>& J);

/// 3 x dof Jacobian of a world point rigidly attached to frame `frame` (0..dof).
/// Writes into J (resized as needed) without allocating when J has the right size.
void pointJacobian(const RobotModel& model, const KinematicsData& data, int frame,
                   const Vec3& point_world, Eigen::Matrix3Xd& J);

/// Gravity joint torques tau = sum_links J_com^T (m g) (plus an optional payload
/// of mass payload_kg at payload_point_world attached to the tip frame), i.e. the
/// torques needed to hold the arm static. g = (0, 0, -gravity) in the world.
VecX gravityTorques(const RobotModel& model, const KinematicsData& data, double payload_kg = 0.0,
                    const Vec3& payload_point_world = Vec3::Zero(), double gravity = 9.81);

}  // namespace pgb
