// Obstacle cost of CHOMP over body spheres and the carried object's spheres: the arc-length
// integral of the penalty along each sphere centre's path, by the trapezoid rule on the two
// halves of every segment,
//   f_obs = sum_{t=0}^{N-2} sum_u |x_u(t+1) - x_u(t)| (c_u(t)/4 + c_u(t+1/2)/2 + c_u(t+1)/4)
// with c_u(t) = c(d_u(x_u(t))), x_u(t+1/2) the segment's midpoint, and d_u the sphere's
// clearance. Weighting by the segment's length makes it an arc-length integral: rushing
// through an obstacle does not lower it. Charging the midpoint too means a segment cannot
// cross a thin obstacle unseen by putting its two ends on either side of it. Every segment
// is charged, the one from the start and the one into the fixed goal included, whether the
// start is free or fixed, so every algorithm's transport is measured by the same sum.
//
// Clearance. A robot sphere's is sdf(x) - r. The carried object's covering spheres are
// larger than the object in its thin direction (a 3 cm book under 1 cm covering spheres),
// so against the support they would report a penetration of up to r - h/2 while the object
// merely rests on it. Against the support an object sphere therefore uses the distance from
// its centre to the object's resting face, rho_u = min(r_u, z_u) (z_u: the centre's height
// above the face that lies on the support), instead of r_u:
//   d_u = min(sdf_without_support(x) - r_u, sdf_support(x) - rho_u),
// which is 0 exactly when the object lies on its support and grows as it lifts off, and
// against every other obstacle the sphere keeps its full radius.
#pragma once

#include <utility>
#include <vector>

#include "chomp/trajectory.h"
#include "world/distance_field.h"

namespace pgb {

enum class ObstacleGradient {
  /// The exact Euclidean gradient of the discretised f_obs above: what CHOMP descends.
  Discrete,
  /// CHOMP's functional gradient, dt * J^T |xdot| [(I - x'x'^T) grad c - c kappa] (paper's
  /// single power of |xdot|, velocity and curvature by central differences, c at the
  /// waypoint), at waypoints t > 0 (the exact form at 0). It is the gradient of the
  /// continuous functional, not of the sum above: a search direction, checked against it.
  Functional
};

struct ObstacleTermConfig {
  const DistanceField* sdf = nullptr;  ///< every obstacle (required)
  /// The world without the object's support and the support alone, on the same grid: when
  /// both are given, object spheres measure their clearance from them as described above;
  /// otherwise object spheres see sdf with their full radius.
  const DistanceField* sdf_without_support = nullptr;
  const DistanceField* sdf_support = nullptr;
  /// is_object[u]: sphere u belongs to the carried object.
  std::vector<char> is_object;
  /// rho_u of object sphere u (m); ignored for other spheres. Missing entries: r_u.
  std::vector<double> support_radius;
  double epsilon_m = 0.10;
  double weight = 1.0;
  ObstacleGradient gradient = ObstacleGradient::Discrete;
};

/// Per-thread evaluator (holds scratch buffers sized once).
class ObstacleCost {
 public:
  ObstacleCost(const RobotModel& model, const std::vector<BodySphere>& spheres,
               ObstacleTermConfig config, int n_points);
  /// Value over the segments [t, t+1], t in [0, N-2], N = kin.points (any number: the
  /// scratch grows when needed);
  /// adds weight * gradient (of the config's form) into the free rows [first_free, N-2] of
  /// grad when non-null, and weight * CHOMP's functional gradient into functional_grad when
  /// non-null (both from one pass).
  double evaluate(const TrajectoryKinematics& kin, int first_free, MatX* grad,
                  MatX* functional_grad = nullptr);
  /// Clearance d_u of sphere u with its centre at x, m, and its gradient (header comment).
  double clearance(int u, const Vec3& x, Vec3* gradient) const;
  /// The factor on the term (ObstacleTermConfig::weight); the collision recovery raises it.
  void setWeight(double weight) { cfg_.weight = weight; }
  /// The penalty's margin (ObstacleTermConfig::epsilon_m).
  void setEpsilon(double epsilon_m) { cfg_.epsilon_m = epsilon_m; }

 private:
  const RobotModel& model_;
  const std::vector<BodySphere>& spheres_;
  ObstacleTermConfig cfg_;
  int n_;                      ///< waypoints of the last evaluation
  void reserve(int n_points);  ///< scratch for n_points waypoints
  std::vector<double> cost_;   ///< c at waypoint t, sphere u (index t S + u)
  std::vector<Vec3> dir_;      ///< grad c there
  std::vector<Vec3> mid_dir_;  ///< grad c at the midpoint of segment [t, t+1]
  std::vector<double> bound_;  ///< per sphere: a lower bound of its clearance at the last waypoint
  std::vector<char> inside_;   ///< per sphere: that waypoint known to be inside the grid
  std::vector<double> key_;    ///< per sphere: d - 2 err + A + rho_u B at its last lookup
  std::vector<char> slope_;    ///< grad c at waypoint t is not zero
  std::vector<char> active_;   ///< segment [t, t+1] has a term with a slope
  std::vector<Vec3> force_, moment_;  ///< per frame: pass 2's sums at one waypoint
  std::vector<double> seg_len_;       ///< |x_{t+1} - x_t|
  std::vector<double> seg_charge_;    ///< c_t/4 + c_mid/2 + c_{t+1}/4
  std::vector<char> mid_slope_;       ///< grad c at the midpoint of segment [t, t+1] is not zero
  struct Group {                      ///< the moving spheres of one frame
    int frame;
    Vec3 center;     ///< C, in the frame: the members' mean centre
    double rho_max;  ///< max over the members of rho_u
  };
  struct GroupState {  ///< a group at one waypoint
    Vec3 center = Vec3::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    bool inside = false;  ///< every member's centre inside the grid
    double a = 0.0, b = 0.0;
  };
  std::vector<Group> groups_;
  std::vector<int> group_of_;            ///< per sphere: its group, -1 when static
  std::vector<double> rho_;              ///< per sphere: |c_u - C| of its group
  std::vector<GroupState> group_state_;  ///< per group at the last two waypoints
  Eigen::Matrix3Xd J_;

  // evaluate()'s steps (obstacle_cost.cpp explains the bounds).
  /// What every step of a pass reads, as values: held in registers rather than read again
  /// from members after every store to the scratch arrays.
  struct PassConstants {
    int S;                       ///< spheres
    double eps, jump;            ///< the margin; jump()
    const DistanceField* field;  ///< cfg_.sdf
  };
  /// The interpolation error a straight line may pick up where it crosses the grid's faces.
  double jump() const;
  /// The penalty of sphere u at x, its gradient (into dir) and the clearance there (into d).
  double penalty(int u, const Vec3& x, Vec3* dir, double* d) const;
  /// The groups' states at waypoint t (now) and t - 1 (before).
  std::pair<GroupState*, const GroupState*> advanceGroups(const TrajectoryKinematics& kin, int t);
  /// Pass 1: the value, and what pass 2 reads.
  double costPass(const TrajectoryKinematics& kin);
  /// Pass 1 for sphere u at waypoint t > 0 known clear of every margin there and at the
  /// midpoint of [t-1, t] (`far` the second bound): segment [t-1, t]'s charge only.
  double passClearSphere(const PassConstants& c, const TrajectoryKinematics& kin, int t, int u,
                         const GroupState& now, double far);
  /// Pass 1 for sphere u at waypoint t otherwise: its penalty where the bounds allow no
  /// skipping, and segment [t-1, t]'s charge (returned).
  double lookUpSphere(const PassConstants& c, const TrajectoryKinematics& kin, int t, int u,
                      const GroupState& now, const GroupState& before, double far);
  /// Pass 2 at free waypoint t: the gradient rows.
  void gradientPass(const TrajectoryKinematics& kin, int t, MatX* exact_out, MatX* functional_out);
  /// Sphere u's part of pass 2 at waypoint t; true when it added a force to pull back.
  bool sphereGradient(int S, const TrajectoryKinematics& kin, int t, int u, MatX* exact_out,
                      MatX* functional_out);
  /// The Euler-Lagrange form of the functional gradient of sphere u at interior waypoint t.
  Vec3 functionalTerm(const TrajectoryKinematics& kin, int t, int u) const;
  /// The forces and moments of waypoint t's frames pulled back onto the joints, into row t.
  void pullBack(const KinematicsData& data, int t, MatX& exact_out);
};

}  // namespace pgb
