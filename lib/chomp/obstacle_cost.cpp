#include "chomp/obstacle_cost.h"

#include <algorithm>

#include "chomp/penalty.h"

namespace pgb {

ObstacleCost::ObstacleCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
                           ObstacleTermConfig config, int n_points)
    : model_(model), spheres_(spheres), cfg_(std::move(config)), n_(n_points) {
  const size_t m = static_cast<size_t>(n_points) * spheres.size();
  cost_.assign(m, 0.0);
  dir_.assign(m, Vec3::Zero());
  lower_.assign(m, 0.0);
  bound_.assign(spheres.size(), 0.0);
  mid_cost_.assign(m, 0.0);
  mid_dir_.assign(m, Vec3::Zero());
  seg_.assign(m, Vec3::Zero());
  seg_len_.assign(m, 0.0);
  seg_charge_.assign(m, 0.0);
  J_.resize(3, model.dof());
  cfg_.is_object.resize(spheres.size(), 0);
  for (size_t u = cfg_.support_radius.size(); u < spheres.size(); ++u)
    cfg_.support_radius.push_back(spheres[u].radius);
}

double ObstacleCost::clearance(int u, const Vec3& x, Vec3* g) const {
  const BodySphere& s = spheres_[static_cast<size_t>(u)];
  // Beyond radius + eps the penalty and its slope are zero: no exact fallback needed
  // (the nanometre keeps d - radius >= eps through rounding).
  const double eps = cfg_.epsilon_m + 1e-9;
  if (!cfg_.is_object[static_cast<size_t>(u)] || !cfg_.sdf_without_support || !cfg_.sdf_support)
    return cfg_.sdf->distanceBelow(x, s.radius + eps, g) - s.radius;
  const double rho = cfg_.support_radius[static_cast<size_t>(u)];
  Vec3 g_support;
  const double d_other = cfg_.sdf_without_support->distanceBelow(x, s.radius + eps, g) - s.radius;
  const double d_support =
      cfg_.sdf_support->distanceBelow(x, rho + eps, g ? &g_support : nullptr) - rho;
  if (d_support < d_other) {
    if (g) *g = g_support;
    return d_support;
  }
  return d_other;
}

double ObstacleCost::evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad,
                              MatX* functional_grad) {
  const int S = static_cast<int>(spheres_.size());
  const double dt = 1.0 / (n_ - 1), eps = cfg_.epsilon_m;
  const int last = n_ - 2;  // last free waypoint; segments [t, t+1] for t in [0, last]
  // A clearance changes by at most sqrt(3) times the distance moved, plus twice the
  // interpolation error (sqrt(3)/2 voxels) when the path leaves or enters the grid: inside,
  // the field is the trilinear interpolant of samples of a distance (sqrt(3)-Lipschitz);
  // outside, the exact distance (1-Lipschitz) or a lower bound of it. So a sphere whose
  // clearance at one point exceeds eps + slack by more than sqrt(3) times its path to the
  // next point has a zero penalty and slope there, and that point is not looked up. The sum
  // is unchanged (ObstacleCost.ValueIsTheTrapezoidRuleOverEverySegment).
  constexpr double kLipschitz = 1.7320508075688772;
  const double slack = kLipschitz * cfg_.sdf->resolution();
  const double skip_above = eps + slack;
  auto penalty = [&](int u, const Vec3& x, Vec3* dir, double* d) {
    Vec3 g;
    double slope = 0.0;
    *d = clearance(u, x, &g);
    const double c = chompPenalty(*d, eps, &slope);
    *dir = slope * g;
    return c;
  };
  double f = 0.0;
  // Pass 1: the penalty at every waypoint (the goal's too: it ends the last segment) and at
  // every segment's midpoint, and each segment's charge. bound_[u]: a lower bound of sphere
  // u's clearance at the last waypoint.
  for (int t = 0; t <= last + 1; ++t)
    for (int u = 0; u < S; ++u) {
      if (spheres_[static_cast<size_t>(u)].frame == 0) continue;  // static: constant cost
      const size_t k = static_cast<size_t>(t * S + u);
      double& bound = bound_[static_cast<size_t>(u)];
      if (t == 0) bound = -1.0;
      else bound -= kLipschitz * (kin.center(t, u) - kin.center(t - 1, u)).norm();
      if (bound > skip_above) {
        cost_[k] = 0.0;
        dir_[k].setZero();
        lower_[k] = bound;
      } else {
        cost_[k] = penalty(u, kin.center(t, u), &dir_[k], &lower_[k]);
        bound = lower_[k];
      }
    }
  for (int t = 0; t <= last; ++t)
    for (int u = 0; u < S; ++u) {
      if (spheres_[static_cast<size_t>(u)].frame == 0) continue;
      const size_t k = static_cast<size_t>(t * S + u);
      const size_t k1 = k + static_cast<size_t>(S);
      const Vec3& a = kin.center(t, u);
      const Vec3& b = kin.center(t + 1, u);
      seg_[k] = b - a;
      seg_len_[k] = seg_[k].norm();
      double d_mid = 0.0;
      if (std::max(lower_[k], lower_[k1]) - 0.5 * kLipschitz * seg_len_[k] > skip_above) {
        mid_cost_[k] = 0.0;
        mid_dir_[k].setZero();
      } else {
        mid_cost_[k] = penalty(u, 0.5 * (a + b), &mid_dir_[k], &d_mid);
      }
      seg_charge_[k] = 0.25 * cost_[k] + 0.5 * mid_cost_[k] + 0.25 * cost_[k1];
      f += seg_charge_[k] * seg_len_[k];
    }
  if (!grad && !functional_grad) return cfg_.weight * f;
  // Pass 2: gradient at every free waypoint t (rows of grad) from the segments it ends.
  const bool want_exact = grad && cfg_.gradient == ObstacleGradient::Discrete;
  MatX* exact_out = want_exact ? grad : nullptr;
  MatX* functional_out = !want_exact && grad ? grad : functional_grad;
  for (int t = first_free; t <= last; ++t) {
    const KinematicsData& data = kin.data[static_cast<size_t>(t)];
    for (int u = 0; u < S; ++u) {
      const BodySphere& sp = spheres_[static_cast<size_t>(u)];
      if (sp.frame == 0) continue;
      const size_t k = static_cast<size_t>(t * S + u);
      // d/dx_t of L (c_a/4 + c_m/2 + c_b/4), L = |b - a|, m = (a + b)/2, for the segment
      // [t-1, t] (x_t = b) and [t, t+1] (x_t = a).
      const size_t before = t >= 1 ? k - static_cast<size_t>(S) : k;
      if (seg_charge_[k] == 0.0 && seg_charge_[before] == 0.0 && dir_[k].isZero() &&
          mid_dir_[k].isZero() && mid_dir_[before].isZero())
        continue;  // nothing near: no term of x_t has a slope
      Vec3 exact = Vec3::Zero(), functional = Vec3::Zero();
      auto segment = [&](size_t j, double sign) {
        const double len = seg_len_[j];
        exact += 0.25 * len * (dir_[k] + mid_dir_[j]);
        if (len > 1e-12) exact += sign * seg_charge_[j] / len * seg_[j];
      };
      if (exact_out || (functional_out && t == 0)) {
        if (t >= 1) segment(static_cast<size_t>((t - 1) * S + u), 1.0);
        segment(k, -1.0);
      }
      if (functional_out) {
        if (t == 0) {
          functional = exact;  // no second difference at the free start: the exact form
        } else if (cost_[k] != 0.0 || !dir_[k].isZero()) {
          // Euler-Lagrange form: |v| [(I - vhat vhat^T) grad c - c kappa],
          // kappa = |v|^-2 (I - vhat vhat^T) a, v and a by central differences.
          const Vec3 vel = (kin.center(t + 1, u) - kin.center(t - 1, u)) / (2.0 * dt);
          const double vn = vel.norm();
          if (vn >= 1e-9) {  // |v| = 0: the cost and its gradient vanish with |v|
            const Vec3 vh = vel / vn;
            const Vec3 acc =
                (kin.center(t + 1, u) - 2.0 * kin.center(t, u) + kin.center(t - 1, u)) /
                (dt * dt);
            const Vec3 gperp = dir_[k] - vh * vh.dot(dir_[k]);
            const Vec3 kappa = (acc - vh * vh.dot(acc)) / (vn * vn);
            functional = dt * vn * (gperp - cost_[k] * kappa);
          }
        }
      }
      if (exact.isZero() && functional.isZero()) continue;
      pointJacobian(model_, data, sp.frame, kin.center(t, u), J_);
      if (exact_out && !exact.isZero()) addJacobianTranspose(J_, cfg_.weight * exact, *exact_out, t);
      if (functional_out && !functional.isZero())
        addJacobianTranspose(J_, cfg_.weight * functional, *functional_out, t);
    }
  }
  return cfg_.weight * f;
}

}  // namespace pgb
