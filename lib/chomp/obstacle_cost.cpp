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
}

double ObstacleCost::evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad) {
  const int S = static_cast<int>(spheres_.size());
  const double dt = 1.0 / (n_ - 1), eps = cfg_.epsilon_m;
  const int last = n_ - 2;  // last charged waypoint
  double f = 0.0;
  // Pass 1: clearance, penalty and velocity of every charged (t, u).
  for (int t = first_free; t <= last; ++t)
    for (int u = 0; u < S; ++u) {
      const size_t k = static_cast<size_t>(t * S + u);
      const BodySphere& s = spheres_[static_cast<size_t>(u)];
      cost_[k] = 0.0;
      dir_[k].setZero();
      if (s.frame == 0) continue;  // static spheres never move: constant cost
      const DistanceField* field = cfg_.sdf;
      if (cfg_.is_object[static_cast<size_t>(u)] && t < cfg_.support_release_waypoints) {
        // The object rests on its support here; only the other obstacles count.
        field = cfg_.sdf_without_support;
        if (!field) continue;
      }
      Vec3 g;
      // Beyond radius + eps the penalty and its slope are zero: no exact fallback needed
      // (the nanometre keeps d - radius >= eps through rounding).
      const double d = field->distanceBelow(kin.center(t, u), s.radius + eps + 1e-9, &g) - s.radius;
      double slope = 0.0;
      const double c = chompPenalty(d, eps, &slope);
      vel_[k] = t == 0 ? (kin.center(1, u) - kin.center(0, u)) / dt
                       : (kin.center(t + 1, u) - kin.center(t - 1, u)) / (2.0 * dt);
      if (c == 0.0 && slope == 0.0) continue;
      cost_[k] = c;
      dir_[k] = slope * g;
      f += c * vel_[k].norm() * dt;
    }
  if (!grad) return cfg_.weight * f;
  // Pass 2: gradient at every free waypoint s (rows of grad) from the terms that depend on x_s.
  for (int t = first_free; t <= last; ++t) {
    const KinematicsData& data = kin.data[static_cast<size_t>(t)];
    for (int u = 0; u < S; ++u) {
      const BodySphere& sp = spheres_[static_cast<size_t>(u)];
      if (sp.frame == 0) continue;
      const size_t k = static_cast<size_t>(t * S + u);
      auto at = [&](int tt) { return static_cast<size_t>(tt * S + u); };
      // Exact derivative of sum_tau c_tau |v_tau| dt with respect to x_t:
      // dt |v_t| grad c_t + sum_tau c_tau vhat_tau (dv_tau/dx_t) dt.
      auto unit = [&](size_t kk) -> Vec3 {
        const double n = vel_[kk].norm();
        return n > 1e-12 ? Vec3(vel_[kk] / n) : Vec3::Zero();
      };
      Vec3 gx = Vec3::Zero();
      const bool functional = cfg_.gradient == ObstacleGradient::Functional && t > 0;
      if (functional) {
        // Euler-Lagrange form: |v| [(I - vhat vhat^T) grad c - c kappa],
        // kappa = |v|^-2 (I - vhat vhat^T) a, a by central second differences.
        if (cost_[k] == 0.0 && dir_[k].isZero()) continue;
        const double vn = vel_[k].norm();
        if (vn < 1e-9) continue;  // |v| = 0: the cost and its gradient vanish with |v|
        const Vec3 vh = vel_[k] / vn;
        const Vec3 acc =
            (kin.center(t + 1, u) - 2.0 * kin.center(t, u) + kin.center(t - 1, u)) / (dt * dt);
        const Vec3 gperp = dir_[k] - vh * vh.dot(dir_[k]);
        const Vec3 kappa = (acc - vh * vh.dot(acc)) / (vn * vn);
        gx = dt * vn * (gperp - cost_[k] * kappa);
      } else {
        gx = dt * vel_[k].norm() * dir_[k];
        if (t == 0) {  // forward difference v_0 = (x_1 - x_0)/dt
          gx -= cost_[k] * unit(k);
          if (1 <= last) gx -= 0.5 * cost_[at(1)] * unit(at(1));
        } else {
          if (t - 1 >= first_free) {
            const double w = (t - 1 == 0) ? 1.0 : 0.5;
            gx += w * cost_[at(t - 1)] * unit(at(t - 1));
          }
          if (t + 1 <= last) gx -= 0.5 * cost_[at(t + 1)] * unit(at(t + 1));
        }
        if (gx.isZero()) continue;
      }
      pointJacobian(model_, data, sp.frame, kin.center(t, u), J_);
      addJacobianTranspose(J_, cfg_.weight * gx, *grad, t);
    }
  }
  return cfg_.weight * f;
}

}  // namespace pgb
