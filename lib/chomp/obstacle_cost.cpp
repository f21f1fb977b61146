#include "chomp/obstacle_cost.h"

#include "chomp/penalty.h"

namespace pgb {

ObstacleCost::ObstacleCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
                           ObstacleTermConfig config, int n_points)
    : model_(model), spheres_(spheres), cfg_(std::move(config)), n_(n_points) {
  const size_t m = static_cast<size_t>(n_points) * spheres.size();
  cost_.assign(m, 0.0);
  dir_.assign(m, Vec3::Zero());
  vel_.assign(m, Vec3::Zero());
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
  const int last = n_ - 2;  // last charged waypoint
  double f = 0.0;
  // Pass 1: clearance, penalty and velocity of every charged (t, u).
  for (int t = 0; t <= last; ++t)
    for (int u = 0; u < S; ++u) {
      const size_t k = static_cast<size_t>(t * S + u);
      const BodySphere& s = spheres_[static_cast<size_t>(u)];
      cost_[k] = 0.0;
      dir_[k].setZero();
      if (s.frame == 0) continue;  // static spheres never move: constant cost
      Vec3 g;
      const double d = clearance(u, kin.center(t, u), &g);
      double slope = 0.0;
      const double c = chompPenalty(d, eps, &slope);
      vel_[k] = t == 0 ? (kin.center(1, u) - kin.center(0, u)) / dt
                       : (kin.center(t + 1, u) - kin.center(t - 1, u)) / (2.0 * dt);
      if (c == 0.0 && slope == 0.0) continue;
      cost_[k] = c;
      dir_[k] = slope * g;
      f += c * vel_[k].norm() * dt;
    }
  if (!grad && !functional_grad) return cfg_.weight * f;
  // Pass 2: gradient at every free waypoint s (rows of grad) from the terms that depend on x_s.
  const bool want_exact = grad && cfg_.gradient == ObstacleGradient::Discrete;
  MatX* exact_out = want_exact ? grad : nullptr;
  MatX* functional_out = !want_exact && grad ? grad : functional_grad;
  for (int t = first_free; t <= last; ++t) {
    const KinematicsData& data = kin.data[static_cast<size_t>(t)];
    for (int u = 0; u < S; ++u) {
      const BodySphere& sp = spheres_[static_cast<size_t>(u)];
      if (sp.frame == 0) continue;
      const size_t k = static_cast<size_t>(t * S + u);
      auto at = [&](int tt) { return static_cast<size_t>(tt * S + u); };
      auto unit = [&](size_t kk) -> Vec3 {
        const double n = vel_[kk].norm();
        return n > 1e-12 ? Vec3(vel_[kk] / n) : Vec3::Zero();
      };
      // Exact derivative of sum_tau c_tau |v_tau| dt with respect to x_t:
      // dt |v_t| grad c_t + sum_tau c_tau vhat_tau (dv_tau/dx_t) dt.
      Vec3 exact = Vec3::Zero(), functional = Vec3::Zero();
      if (exact_out || (functional_out && t == 0)) {
        exact = dt * vel_[k].norm() * dir_[k];
        if (t == 0) {  // forward difference v_0 = (x_1 - x_0)/dt
          exact -= cost_[k] * unit(k);
          if (1 <= last) exact -= 0.5 * cost_[at(1)] * unit(at(1));
        } else {
          const double w = (t - 1 == 0) ? 1.0 : 0.5;
          exact += w * cost_[at(t - 1)] * unit(at(t - 1));
          if (t + 1 <= last) exact -= 0.5 * cost_[at(t + 1)] * unit(at(t + 1));
        }
      }
      if (functional_out) {
        if (t == 0) {
          functional = exact;  // no second difference at the free start: the exact form
        } else if (cost_[k] != 0.0 || !dir_[k].isZero()) {
          // Euler-Lagrange form: |v| [(I - vhat vhat^T) grad c - c kappa],
          // kappa = |v|^-2 (I - vhat vhat^T) a, a by central second differences.
          const double vn = vel_[k].norm();
          if (vn >= 1e-9) {  // |v| = 0: the cost and its gradient vanish with |v|
            const Vec3 vh = vel_[k] / vn;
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
