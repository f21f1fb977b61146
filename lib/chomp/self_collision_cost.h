// Self-collision cost between spheres of links that can collide:
//   f_self = sum_{t=0}^{N-2} sum_{(i,j)} c(|x_i - x_j| - r_i - r_j) dt
// with CHOMP's hinge c (margin self_epsilon). Pairs are fixed at construction: different,
// non-adjacent links on different frames; the carried object's spheres skip the links that
// hold it. The gradient is exact.
#pragma once

#include <utility>
#include <vector>

#include "chomp/trajectory.h"

namespace pgb {

/// Sphere pairs that can collide. is_object[u] marks the carried object's spheres;
/// object_touch_links are the links allowed to touch it.
std::vector<std::pair<int, int>> selfCollisionPairs(const RobotModel& model,
                                                    const std::vector<BodySphere>& spheres,
                                                    const std::vector<char>& is_object,
                                                    const std::vector<int>& object_touch_links);

/// Per-thread evaluator.
class SelfCollisionCost {
 public:
  SelfCollisionCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
                    std::vector<std::pair<int, int>> pairs, double epsilon_m, double weight);
  /// Value over waypoints [0, N-2] (the goal is fixed, its term constant and left out); adds
  /// the gradient of the free rows [first_free, N-2] into grad when non-null.
  double evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad);
  size_t pairCount() const { return pairs_.size(); }
  /// The factor on the term; the collision recovery raises it.
  void setWeight(double weight) { weight_ = weight; }

 private:
  const RobotModel& model_;
  const std::vector<BodySphere>& spheres_;
  // Broad phase: spheres grouped by (link, object?); a group's bounding sphere (in its frame)
  // rejects whole blocks of pairs at once. pairs_ is sorted by block.
  struct Group {
    int frame;
    Vec3 center;
    double radius;
  };
  struct Block {
    int ga, gb, begin, end;
    int run_begin, run_end;  ///< its runs in runs_
    double reach_sq;         ///< (R_a + R_b + eps)^2: farther groups cannot interact
  };
  // Consecutive pairs of a block that share their first sphere: that sphere against the
  // other group's bounding sphere rejects the whole run (narrow phase unchanged, in order).
  struct Run {
    int sphere, other_group, begin, end;
    double reach_sq;  ///< (r_i + R + eps + 1 nm)^2
  };
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Group> groups_;
  std::vector<Block> blocks_;
  std::vector<Run> runs_;
  std::vector<Vec3> group_world_;  ///< scratch: world centres of the groups
  double eps_, weight_;
  Eigen::Matrix3Xd J_;
};

}  // namespace pgb
