#include "chomp/self_collision_cost.h"

#include <algorithm>
#include <cmath>
#include <map>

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
    : model_(model),
      spheres_(spheres),
      pairs_(std::move(pairs)),
      eps_(epsilon_m),
      weight_(weight),
      max_eps_(epsilon_m) {
  J_.resize(3, model.dof());
  // Groups: spheres of one link. The object's spheres sit on the holding link and join its
  // group; the bounding sphere is then looser but still conservative.
  std::map<std::pair<int, int>, int> key_to_group;
  std::vector<int> group_of(spheres.size());
  std::vector<std::vector<int>> members;
  for (size_t u = 0; u < spheres.size(); ++u) {
    const std::pair<int, int> key{spheres[u].link, spheres[u].frame};
    auto it = key_to_group.find(key);
    if (it == key_to_group.end()) {
      it = key_to_group.emplace(key, static_cast<int>(members.size())).first;
      members.emplace_back();
    }
    group_of[u] = it->second;
    members[static_cast<size_t>(it->second)].push_back(static_cast<int>(u));
  }
  for (const auto& m : members) {
    Vec3 c = Vec3::Zero();
    for (int u : m) c += spheres[static_cast<size_t>(u)].center;
    c /= static_cast<double>(m.size());
    double r = 0.0;
    for (int u : m) {
      const BodySphere& s = spheres[static_cast<size_t>(u)];
      r = std::max(r, (s.center - c).norm() + s.radius);
    }
    groups_.push_back({spheres[static_cast<size_t>(m.front())].frame, c, r});
  }
  auto key = [&](const std::pair<int, int>& p) {
    const int a = group_of[static_cast<size_t>(p.first)],
              b = group_of[static_cast<size_t>(p.second)];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  std::stable_sort(pairs_.begin(), pairs_.end(),
                   [&](const auto& x, const auto& y) { return key(x) < key(y); });
  for (size_t k = 0; k < pairs_.size(); ++k) {
    const auto g = key(pairs_[k]);
    const int kk = static_cast<int>(k);
    if (blocks_.empty() || blocks_.back().ga != g.first || blocks_.back().gb != g.second) {
      const int r = static_cast<int>(runs_.size());
      const double reach = groups_[static_cast<size_t>(g.first)].radius +
                           groups_[static_cast<size_t>(g.second)].radius + eps_;
      blocks_.push_back({g.first, g.second, kk, kk, r, r, reach * reach});
    }
    Block& blk = blocks_.back();
    blk.end = kk + 1;
    const int first = pairs_[k].first;
    if (blk.run_end == blk.run_begin || runs_.back().sphere != first) {
      const int own = group_of[static_cast<size_t>(first)];
      const int other = own == blk.ga ? blk.gb : blk.ga;
      // |x_i - x_j| >= |x_i - C| - (R - r_j) for every j of the other group (centre C, radius
      // R >= |x_j - C| + r_j): beyond r_i + R + eps (and a nanometre against rounding) every
      // pair of the run is out of reach.
      const double reach = spheres_[static_cast<size_t>(first)].radius +
                           groups_[static_cast<size_t>(other)].radius + eps_ + 1e-9;
      runs_.push_back({first, other, kk, kk, reach * reach});
      blk.run_end = static_cast<int>(runs_.size());
    }
    runs_.back().end = kk + 1;
  }
  group_world_.assign(groups_.size(), Vec3::Zero());
}

double SelfCollisionCost::evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad) {
  const int N = kin.points;
  const size_t n = static_cast<size_t>(N);
  if (seg_len_.size() < n) {
    seg_len_.resize(n);
    penalty_.resize(n);
  }
  // l_t = |q_{t+1} - q_t|; waypoint t stands for half of each segment it ends: w_t.
  for (int t = 0; t + 1 < N; ++t)
    seg_len_[static_cast<size_t>(t)] =
        (kin.data[static_cast<size_t>(t + 1)].q - kin.data[static_cast<size_t>(t)].q).norm();
  auto weightAt = [&](int t) {
    return 0.5 * ((t > 0 ? seg_len_[static_cast<size_t>(t - 1)] : 0.0) +
                  (t + 1 < N ? seg_len_[static_cast<size_t>(t)] : 0.0));
  };
  double f = 0.0;
  for (int t = 0; t < N; ++t) {
    const double w = weightAt(t);
    double C = 0.0;  // sum over the pairs of c at waypoint t
    const bool with_gradient = grad && t >= first_free && t <= N - 2;
    const KinematicsData& data = kin.data[static_cast<size_t>(t)];
    for (size_t g = 0; g < groups_.size(); ++g)
      group_world_[g] = data.frames[static_cast<size_t>(groups_[g].frame)] * groups_[g].center;
    for (const Block& blk : blocks_) {
      if ((group_world_[static_cast<size_t>(blk.ga)] - group_world_[static_cast<size_t>(blk.gb)])
              .squaredNorm() >= blk.reach_sq)
        continue;
      for (int r = blk.run_begin; r < blk.run_end; ++r) {
        const Run& run = runs_[static_cast<size_t>(r)];
        if ((kin.center(t, run.sphere) - group_world_[static_cast<size_t>(run.other_group)])
                .squaredNorm() >= run.reach_sq)
          continue;
        for (int k = run.begin; k < run.end; ++k) {
          const auto [i, j] = pairs_[static_cast<size_t>(k)];
          const BodySphere &a = spheres_[static_cast<size_t>(i)],
                           &b = spheres_[static_cast<size_t>(j)];
          const Vec3 diff = kin.center(t, i) - kin.center(t, j);
          const double reach = a.radius + b.radius + eps_;
          const double sq = diff.squaredNorm();
          if (sq >= reach * reach) continue;  // cheap rejection: most pairs are far apart
          const double dist = std::sqrt(sq);
          double slope = 0.0;
          C += chompPenalty(dist - a.radius - b.radius, eps_, &slope);
          if (!with_gradient || dist < 1e-12 || w == 0.0) continue;
          // d(dist)/dx_i = n, d(dist)/dx_j = -n.
          const Vec3 g = (weight_ * slope * w / dist) * diff;
          pointJacobian(model_, data, a.frame, kin.center(t, i), J_);
          addJacobianTranspose(J_, g, *grad, t);
          pointJacobian(model_, data, b.frame, kin.center(t, j), J_);
          addJacobianTranspose(J_, -g, *grad, t);
        }
      }
    }
    penalty_[static_cast<size_t>(t)] = C;
    f += w * C;
  }
  if (grad) {
    // Through the lengths: f = sum_t l_t (C_t + C_{t+1}) / 2.
    for (int t = 0; t + 1 < N; ++t) {
      const double l = seg_len_[static_cast<size_t>(t)];
      const double m =
          0.5 * (penalty_[static_cast<size_t>(t)] + penalty_[static_cast<size_t>(t + 1)]);
      if (m == 0.0 || l < 1e-12) continue;
      const auto dq = (kin.data[static_cast<size_t>(t + 1)].q - kin.data[static_cast<size_t>(t)].q);
      const double s = weight_ * m / l;
      if (t >= first_free) grad->row(t).noalias() -= s * dq.transpose();
      if (t + 1 >= first_free && t + 1 <= N - 2) grad->row(t + 1).noalias() += s * dq.transpose();
    }
  }
  return weight_ * f;
}

}  // namespace pgb
