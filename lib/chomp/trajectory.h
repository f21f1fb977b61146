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
  /// Allocates for n_points waypoints and n_spheres spheres; nothing allocates afterwards
  /// unless a longer trajectory is given to updateKinematics().
  TrajectoryKinematics(const RobotModel& model, int n_points, int n_spheres);
  std::vector<KinematicsData> data;  ///< per waypoint (data.size() is the capacity)
  std::vector<Vec3> centers;         ///< world centre of sphere u at waypoint t: [t * S + u]
  int spheres = 0;
  int points = 0;  ///< waypoints in use: the rows of the last updateKinematics()
  const Vec3& center(int t, int u) const { return centers[static_cast<size_t>(t * spheres + u)]; }
};

/// Forward kinematics of every waypoint of xi and the world centres of spheres; kin.points
/// becomes xi.rows() (growing kin when needed).
void updateKinematics(const RobotModel& model, const MatX& xi,
                      const std::vector<BodySphere>& spheres, TrajectoryKinematics& kin);

/// The joint-space refinement of a trajectory for its collision terms. Segment [t, t+1] of
/// xi whose largest joint motion L_t exceeds max_step_rad is cut into m_t = ceil(L_t /
/// max_step_rad) equal parts on the straight joint-space line between its ends (what an
/// exact checker interpolates), so that no part moves a joint by more than max_step_rad.
/// Point p of the refined trajectory is (1 - s_p) xi_{t_p} + s_p xi_{t_p + 1}.
struct RefinedTrajectory {
  MatX points;                 ///< the refined waypoints, xi's among them (rows)
  std::vector<int> segment;    ///< t_p
  std::vector<double> offset;  ///< s_p in [0, 1)
};

/// Fills out and returns true when some segment of xi is longer than max_step_rad; returns
/// false (out untouched) when none is: xi is then its own refinement.
bool refineTrajectory(const MatX& xi, double max_step_rad, RefinedTrajectory& out);

/// grad.row(t) += sum over the refined points p of d(point p)/d(xi_t) fine_grad.row(p), for
/// the rows t in [first_row, last_row]: the chain rule from the refined points to xi's.
void foldRefinedGradient(const RefinedTrajectory& refined, const MatX& fine_grad, int first_row,
                         int last_row, MatX& grad);

}  // namespace pgb
