// Self-collision cost between spheres of links that can collide:
//   f_self = sum_{t=0}^{N-2} l_t (C_t + C_{t+1}) / 2,  C_t = sum_{(i,j)} c(|x_i - x_j| - r_i - r_j)
// at waypoint t, l_t = |q_{t+1} - q_t| the segment's joint-space length: the trapezoid rule
// for the integral of C along the joint-space path. Like the obstacle term's arc length, it
// does not depend on how the waypoints are spaced in time, so crossing a penetration in one
// long step costs what crossing it in many short ones does (a sum over time would charge the
// long step less, and reward a trajectory that jumps through the other arm between two
// waypoints).
// with CHOMP's hinge c (margin self_epsilon). Pairs are fixed at construction: different,
// non-adjacent links on different frames; the carried object's spheres skip the links that
// hold it. The gradient is exact.
#pragma once

#include <algorithm>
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
  /// Value over every segment, N = kin.points (kin.data[t].q are the waypoints); adds the
  /// gradient of the free rows [first_free, N-2] into grad when non-null.
  double evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad);
  size_t pairCount() const { return pairs_.size(); }
  /// The factor on the term; the collision recovery raises it.
  void setWeight(double weight) { weight_ = weight; }
  /// The penalty's margin, at most the constructor's (its broad phase is sized for that).
  void setEpsilon(double epsilon_m) { eps_ = std::min(epsilon_m, max_eps_); }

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
  double eps_, weight_, max_eps_;
  std::vector<double> seg_len_;  ///< scratch: l_t
  std::vector<double> penalty_;  ///< scratch: C_t
  Eigen::Matrix3Xd J_;
};

}  // namespace pgb
