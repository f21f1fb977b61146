#include "chomp/trajectory.h"

#include <algorithm>
#include <cmath>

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
      spheres(n_spheres),
      points(n_points) {}

void updateKinematics(const RobotModel& model, const MatX& xi,
                      const std::vector<BodySphere>& spheres, TrajectoryKinematics& kin) {
  const int S = static_cast<int>(spheres.size());
  const size_t rows = static_cast<size_t>(xi.rows());
  if (rows > kin.data.size()) {
    kin.data.resize(rows, KinematicsData(model));
    kin.centers.resize(rows * static_cast<size_t>(S), Vec3::Zero());
  }
  kin.points = static_cast<int>(xi.rows());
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

namespace {
// m_t of segment [t, t+1] (refineTrajectory()).
int segmentParts(const MatX& xi, int t, double max_step_rad) {
  const double L = (xi.row(t + 1) - xi.row(t)).cwiseAbs().maxCoeff();
  return L > max_step_rad ? static_cast<int>(std::ceil(L / max_step_rad)) : 1;
}
}  // namespace

bool refineTrajectory(const MatX& xi, double max_step_rad, RefinedTrajectory& out) {
  const int N = static_cast<int>(xi.rows());
  int total = 1;
  for (int t = 0; t + 1 < N; ++t) total += segmentParts(xi, t, max_step_rad);
  if (total == N) return false;
  out.points.resize(total, xi.cols());
  out.segment.resize(static_cast<size_t>(total));
  out.offset.resize(static_cast<size_t>(total));
  int p = 0;
  for (int t = 0; t + 1 < N; ++t) {
    const int m = segmentParts(xi, t, max_step_rad);
    for (int i = 0; i < m; ++i, ++p) {
      const double s = static_cast<double>(i) / m;
      if (i == 0)
        out.points.row(p) = xi.row(t);
      else
        out.points.row(p) = (1.0 - s) * xi.row(t) + s * xi.row(t + 1);
      out.segment[static_cast<size_t>(p)] = t;
      out.offset[static_cast<size_t>(p)] = s;
    }
  }
  out.points.row(p) = xi.row(N - 1);
  out.segment[static_cast<size_t>(p)] = N - 1;
  out.offset[static_cast<size_t>(p)] = 0.0;
  return true;
}

void foldRefinedGradient(const RefinedTrajectory& refined, const MatX& fine_grad, int first_row,
                         int last_row, MatX& grad) {
  for (int p = 0; p < refined.points.rows(); ++p) {
    const int t = refined.segment[static_cast<size_t>(p)];
    const double s = refined.offset[static_cast<size_t>(p)];
    if (t >= first_row && t <= last_row) grad.row(t) += (1.0 - s) * fine_grad.row(p);
    if (s > 0.0 && t + 1 >= first_row && t + 1 <= last_row) grad.row(t + 1) += s * fine_grad.row(p);
  }
}

}  // namespace pgb
