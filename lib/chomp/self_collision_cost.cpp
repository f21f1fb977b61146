#include "chomp/self_collision_cost.h"

#include <algorithm>
#include <cmath>

#include "chomp/penalty.h"

namespace pgb {

std::vector<std::pair<int, int>> selfCollisionPairs(const RobotModel& model,
                                                    const std::vector<BodySphere>& spheres,
                                                    const std::vector<char>& is_object,
                                                    const std::vector<int>& object_touch_links) {
  std::vector<std::pair<int, int>> pairs;
  const int S = static_cast<int>(spheres.size());
  auto object = [&](int u) {
    return static_cast<size_t>(u) < is_object.size() && is_object[static_cast<size_t>(u)];
  };
  auto touches = [&](int link) {
    return std::find(object_touch_links.begin(), object_touch_links.end(), link) !=
           object_touch_links.end();
  };
  for (int i = 0; i < S; ++i)
    for (int j = i + 1; j < S; ++j) {
      const BodySphere &a = spheres[static_cast<size_t>(i)], &b = spheres[static_cast<size_t>(j)];
      // Spheres on one frame keep their distance: a constant cost with no gradient.
      if (a.frame == b.frame) continue;
      const bool oa = object(i), ob = object(j);
      if (oa && ob) continue;
      if (oa || ob) {
        if (touches(oa ? b.link : a.link)) continue;
      } else if (a.link == b.link || model.adjacent(a.link, b.link)) {
        continue;
      }
      pairs.emplace_back(i, j);
    }
  return pairs;
}

SelfCollisionCost::SelfCollisionCost(const RobotModel& model,
                                     const std::vector<BodySphere>& spheres,
                                     std::vector<std::pair<int, int>> pairs, double epsilon_m,
                                     double weight)
    : model_(model), spheres_(spheres), pairs_(std::move(pairs)), eps_(epsilon_m),
      weight_(weight) {
  J_.resize(3, model.dof());
}

double SelfCollisionCost::evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad) {
  const int last = static_cast<int>(kin.data.size()) - 2;
  const double dt = 1.0 / (static_cast<double>(kin.data.size()) - 1.0);
  double f = 0.0;
  for (int t = first_free; t <= last; ++t) {
    const KinematicsData& data = kin.data[static_cast<size_t>(t)];
    for (const auto& [i, j] : pairs_) {
      const BodySphere &a = spheres_[static_cast<size_t>(i)], &b = spheres_[static_cast<size_t>(j)];
      const Vec3 diff = kin.center(t, i) - kin.center(t, j);
      const double reach = a.radius + b.radius + eps_;
      const double sq = diff.squaredNorm();
      if (sq >= reach * reach) continue;  // cheap rejection: most pairs are far apart
      const double dist = std::sqrt(sq);
      double slope = 0.0;
      f += chompPenalty(dist - a.radius - b.radius, eps_, &slope) * dt;
      if (!grad || dist < 1e-12) continue;
      // d(dist)/dx_i = n, d(dist)/dx_j = -n.
      const Vec3 g = (weight_ * slope * dt / dist) * diff;
      pointJacobian(model_, data, a.frame, kin.center(t, i), J_);
      grad->row(t).noalias() += (J_.transpose() * g).transpose();
      pointJacobian(model_, data, b.frame, kin.center(t, j), J_);
      grad->row(t).noalias() -= (J_.transpose() * g).transpose();
    }
  }
  return weight_ * f;
}

}  // namespace pgb
