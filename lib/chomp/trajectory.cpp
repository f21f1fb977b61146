#include "chomp/trajectory.h"

namespace pgb {

MatX straightLineTrajectory(const VecX& start, const VecX& goal, int n_points) {
  MatX xi(n_points, start.size());
  for (int t = 0; t < n_points; ++t) {
    const double s = static_cast<double>(t) / (n_points - 1);
    xi.row(t) = ((1.0 - s) * start + s * goal).transpose();
  }
  return xi;
}

bool allFinite(const MatX& m) { return m.allFinite(); }

TrajectoryKinematics::TrajectoryKinematics(const RobotModel& model, int n_points, int n_spheres)
    : data(static_cast<size_t>(n_points), KinematicsData(model)),
      centers(static_cast<size_t>(n_points * n_spheres), Vec3::Zero()),
      spheres(n_spheres) {}

void updateKinematics(const RobotModel& model, const MatX& xi,
                      const std::vector<BodySphere>& spheres, TrajectoryKinematics& kin) {
  const int S = static_cast<int>(spheres.size());
  for (int t = 0; t < xi.rows(); ++t) {
    KinematicsData& d = kin.data[static_cast<size_t>(t)];
    d.q = xi.row(t).transpose();  // same size every time: no allocation
    forwardKinematics(model, d, d.q);
    for (int u = 0; u < S; ++u) {
      const BodySphere& s = spheres[static_cast<size_t>(u)];
      kin.centers[static_cast<size_t>(t * S + u)] =
          d.frames[static_cast<size_t>(s.frame)] * s.center;
    }
  }
}

}  // namespace pgb
