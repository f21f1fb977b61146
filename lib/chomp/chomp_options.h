// Options and result of the CHOMP transport optimizer (Ceres-style: every field
// defaulted and documented, validate() names the bad field; a status, not an abort).
// Defaults follow the authors' CHOMP (or_cdchomp / libcd) where they are known.
#pragma once

#include <string>
#include <vector>

#include "chomp/smoothness.h"
#include "core/option_table.h"

namespace pgb {

struct ChompOptions {
  int n_points = 101;  ///< waypoints N including both ends; dt = 1/(N-1)
  SmoothnessType smoothness = SmoothnessType::Velocity;
  double lambda = 100.0;           ///< step regulariser of eq. 6-7 (larger = smaller steps)
  double epsilon_m = 0.10;         ///< obstacle cost margin epsilon, m
  double obstacle_weight = 200.0;  ///< factor on f_obs
  double self_epsilon_m = 0.04;    ///< self-collision margin, m
  double self_weight = 200.0;      ///< factor on the self-collision cost; 0 disables it
  double start_cost_weight = 1.0;  ///< factor on the lifted start cost u (eq. 12)
  /// Largest joint motion allowed per iteration, rad; the step is scaled down to it. 0 = no cap.
  /// Seeds are straight lines that often start through the support (the object lifting
  /// off it), where the obstacle gradient is large: uncapped, the first steps throw the
  /// start onto the joint limits, where the start constraint can no longer be met.
  double max_joint_step_rad = 0.1;
  int max_iterations = 200;            ///< iterations of eq. 7/11
  double relative_tolerance = 1e-5;    ///< converged when |U_prev - U| <= tol * |U|
  double time_limit_s = 60.0;          ///< wall-clock cap, s
  int collision_check_every = 10;      ///< exact checker period, iterations (if a checker is given)
  double constraint_tolerance = 1e-8;  ///< target |h| of the Newton offset correction (eq. 11c)
  int max_newton_steps = 5;            ///< Newton steps of the offset correction per iteration
  /// Object spheres at waypoints [0, k) use the support-free distance field (or are not
  /// charged when none is given): the object rests on its support at the start.
  int support_release_waypoints = 1;
  int max_limit_corrections = 50;  ///< libcd-style smooth joint-limit corrections per iteration
  double object_sphere_tolerance_m = 0.01;  ///< covering tolerance of the object's spheres, m

  /// The fields above but smoothness (read and echoed by name), as the config's `chomp` map
  /// names them (core/option_table.h); start_cost_weight is the runner's, not settable.
  static const OptionTable<ChompOptions>& fields();
  /// Throws InputError ("ChompOptions.<field>: ...") naming the first field out of range.
  void validate() const;
};

enum class ChompStatus {
  Converged,           ///< relative cost decrease below tolerance (and collision-free if checked)
  MaxIterations,       ///< iteration budget used up
  Timeout,             ///< time_limit_s reached
  Collision,           ///< the exact checker still reports a collision at the end
  ConstraintViolated,  ///< start constraint residual above tolerance at the end
  Numerical            ///< NaN/inf in the input or during the iterations
};
const char* toString(ChompStatus s);
/// Throws InputError for an unknown name.
ChompStatus chompStatusFromString(const std::string& s);

/// Cost of a trajectory by term (weights applied).
struct ChompCosts {
  double smoothness = 0.0;
  double obstacle = 0.0;
  double self = 0.0;
  double start = 0.0;
  double total() const { return smoothness + obstacle + self + start; }
};

struct ChompResult {
  ChompStatus status = ChompStatus::MaxIterations;
  std::string message;
  MatX trajectory;  ///< N x dof, row 0 the start, row N-1 the goal
  ChompCosts costs;
  int iterations = 0;
  double constraint_residual = 0.0;  ///< |h(q_0)| (0 without a constraint)
  std::vector<double> cost_history;  ///< total cost after each iteration (index 0 = seed)
  double time_total_s = 0.0;
  double time_per_iteration_s = 0.0;  ///< mean
  bool success() const { return status == ChompStatus::Converged; }
};

}  // namespace pgb
