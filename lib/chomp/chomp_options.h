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
  /// Largest joint motion of any waypoint per iteration, rad; the transport's step is scaled
  /// down to it. 0 = no cap.
  double max_joint_step_rad = 0.1;
  /// Largest motion of the object at the free start per iteration, m (its position plus its
  /// heading change times half its diagonal, to first order): the start's own step is capped
  /// separately from the transport's, so a steep start cost neither freezes the transport nor
  /// throws the start across its piece of the surface in one step. One lattice cell (1 cm):
  /// the interpolated start cost is linear within a cell, not beyond. 0 = no cap (the drill's
  /// defaults: its start cost is analytic, drillChompDefaults()).
  double max_start_step_m = 0.01;
  int max_iterations = 200;  ///< iterations of eq. 7/11 (accepted steps)
  /// Converged when the objective fell by at most relative_tolerance * |U_T| over the last
  /// convergence_window iterations (U_T: U without the start cost, whose floor, the least
  /// start cost on the surface, no step removes), or when no step along the descent direction
  /// lowers it.
  double relative_tolerance = 1e-3;
  int convergence_window = 5;
  /// Backtracking line search on the objective: a step is accepted when it lowers U by at
  /// least sufficient_decrease times the decrease its gradient predicts (Armijo); otherwise
  /// halved, at most max_backtracks times.
  double sufficient_decrease = 1e-4;
  int max_backtracks = 10;
  double time_limit_s = 60.0;          ///< wall-clock cap, s
  double constraint_tolerance = 1e-8;  ///< target |h| of the Newton offset correction (eq. 11c)
  int max_newton_steps = 5;            ///< Newton steps of the offset correction per iteration
  int max_limit_corrections = 50;      ///< libcd-style smooth joint-limit corrections per iteration
  double object_sphere_tolerance_m = 0.01;  ///< covering tolerance of the object's spheres, m
  /// Collision recovery (lib/chomp/README.md "Collision recovery"), with an exact checker in the
  /// problem: the current iterate is checked every collision_check_interval accepted steps
  /// (0: only where a phase ends) and the best collision-free one is kept. When the descent
  /// ends (the convergence test, or no step lowers U) on an iterate the checker finds in
  /// collision, the obstacle and self-collision weights are multiplied by
  /// recovery_weight_factor and the descent goes on from that iterate, at most max_recoveries
  /// times, within the same max_iterations and time_limit_s. 0 recoveries: the descent ends
  /// there. The defaults are TrajOpt's penalty increase (x10) and MoveIt CHOMP's number of
  /// recovery attempts (5).
  int collision_check_interval = 10;
  int max_recoveries = 5;
  /// After max_recoveries, an iterate still in collision: restarts of the descent from the
  /// problem's collision-free path from its start (ChompProblem::restart_path), at most this many.
  int planner_restarts = 1;
  double recovery_weight_factor = 10.0;
  /// A recovery whose iterates are all still in collision after this many iterations ends
  /// (and the next one raises the weight again).
  int recovery_iterations = 20;
  /// Each recovery first moves the interior waypoints by a smooth random displacement whose
  /// largest joint motion is this, rad (ChompProblem::recovery_seed); 0 = none.
  double recovery_perturbation_rad = 1.0;

  /// The fields above but smoothness (read and echoed by name), as the config's `chomp` map
  /// names them (core/option_table.h); start_cost_weight is the runner's, not settable.
  static const OptionTable<ChompOptions>& fields();
  /// Throws InputError ("ChompOptions.<field>: ...") naming the first field out of range.
  void validate() const;
};

enum class ChompStatus {
  Converged,           ///< the convergence test of ChompOptions::relative_tolerance met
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
  /// N x dof, row 0 the start, row N-1 the goal: the iterate of least U among those the exact
  /// checker found collision-free, or the last iterate when none was (or without a checker)
  MatX trajectory;
  ChompCosts costs;        ///< of trajectory, with the options' weights; costs.total() is U
  int iterations = 0;      ///< accepted steps
  bool converged = false;  ///< the convergence test was met (whatever the final status)
  int backtracks = 0;      ///< step halvings of the line search, summed over the iterations
  int recoveries = 0;      ///< collision recoveries used (ChompOptions::max_recoveries)
  int restarts = 0;        ///< restarts from the problem's planner (ChompOptions::planner_restarts)
  int collision_checks = 0;  ///< exact checks of iterates (the final judgement included)
  /// Index into cost_history of the first iterate of each recovery: from there on
  /// cost_history holds U with the raised collision weights of that recovery.
  std::vector<int> recovery_starts;
  double constraint_residual = 0.0;  ///< |h(q_0)| (0 without a constraint)
  /// Objective the line search descends after each iteration (index 0 = the seed after its
  /// projection onto the constraint and the joint limits): never rising between two recovery
  /// starts (a recovery raises the collision weights, so its first entry is higher). Without
  /// a recovery its last entry is costs.total().
  std::vector<double> cost_history;
  double time_total_s = 0.0;
  double time_per_iteration_s = 0.0;  ///< mean
  bool success() const { return status == ChompStatus::Converged; }
};

}  // namespace pgb
