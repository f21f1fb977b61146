// Obstacle cost of CHOMP over body spheres and the carried object's spheres:
//   f_obs = sum_{t charged} sum_u c(sdf(x_u) - r_u) |xdot_u| dt
// with workspace velocities by finite differences of the sphere centres (central inside,
// forward at the free start). Weighting by |xdot| makes the cost an arc-length integral:
// it cannot be lowered by rushing through an obstacle.
#pragma once

#include <vector>

#include "chomp/trajectory.h"
#include "world/distance_field.h"

namespace pgb {

enum class ObstacleGradient {
  /// CHOMP's functional gradient, dt * J^T |xdot| [(I - x'x'^T) grad c - c kappa] (paper's
  /// single power of |xdot|), at interior waypoints; at a free start it uses the exact form.
  Functional,
  /// The exact Euclidean gradient of the discretised f_obs above (for checks).
  Discrete
};

struct ObstacleTermConfig {
  const DistanceField* sdf = nullptr;                  ///< obstacles (required)
  const DistanceField* sdf_without_support = nullptr;  ///< for object spheres near the start
  /// is_object[u]: sphere u belongs to the carried object.
  std::vector<char> is_object;
  int support_release_waypoints = 1;  ///< see ChompOptions
  double epsilon_m = 0.10;
  double weight = 1.0;
  ObstacleGradient gradient = ObstacleGradient::Functional;
};

/// Per-thread evaluator (holds scratch buffers sized once).
class ObstacleCost {
 public:
  ObstacleCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
               ObstacleTermConfig config, int n_points);
  /// Value over waypoints [first_free, N-2] (the goal is fixed, its term constant and left out);
  /// adds weight * gradient into grad rows [first_free, N-2] when grad is non-null.
  double evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad);

 private:
  const RobotModel& model_;
  const std::vector<BodySphere>& spheres_;
  ObstacleTermConfig cfg_;
  int n_;
  std::vector<double> cost_;  ///< c at (t, u)
  std::vector<Vec3> dir_;     ///< grad c at (t, u)
  std::vector<Vec3> vel_;     ///< xdot at (t, u)
  Eigen::Matrix3Xd J_;
};

}  // namespace pgb
