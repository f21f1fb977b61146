// A trajectory is an N x dof matrix xi of waypoints on t in [0, 1], dt = 1/(N-1):
// row 0 the start (a variable when the start is constrained, fixed for plain CHOMP),
// row N-1 the fixed goal. TrajectoryKinematics caches, per waypoint, the forward
// kinematics and the world centres of the cost spheres, once per iteration.
#pragma once

#include <vector>

#include "robot/spheres.h"

namespace pgb {

/// N waypoints evenly spaced on the straight joint-space line from start to goal.
MatX straightLineTrajectory(const VecX& start, const VecX& goal, int n_points);

/// grad.row(t) += (J^T f)^T column by column: no temporary for the strided row.
inline void addJacobianTranspose(const Eigen::Matrix3Xd& J, const Vec3& f, MatX& grad, int t) {
  for (int k = 0; k < J.cols(); ++k) grad(t, k) += J.col(k).dot(f);
}

/// True when every entry is finite.
bool allFinite(const MatX& m);

struct TrajectoryKinematics {
  /// Allocates for n_points waypoints and n_spheres spheres; nothing allocates afterwards.
  TrajectoryKinematics(const RobotModel& model, int n_points, int n_spheres);
  std::vector<KinematicsData> data;  ///< per waypoint
  std::vector<Vec3> centers;         ///< world centre of sphere u at waypoint t: [t * S + u]
  int spheres = 0;
  const Vec3& center(int t, int u) const { return centers[static_cast<size_t>(t * spheres + u)]; }
};

/// Forward kinematics of every waypoint of xi and the world centres of spheres.
void updateKinematics(const RobotModel& model, const MatX& xi,
                      const std::vector<BodySphere>& spheres, TrajectoryKinematics& kin);

}  // namespace pgb
