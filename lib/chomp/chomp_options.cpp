#include "chomp/chomp_options.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/enum_names.h"
#include "core/error.h"

namespace pgb {

const OptionTable<ChompOptions>& ChompOptions::fields() {
  using O = ChompOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"n_points", &O::n_points, "", 3, inf, false, false,
       "waypoints N including both ends; dt = 1/(N-1)"},
      {"lambda", &O::lambda, "", 0, inf, true, false,
       "step regulariser of eq. 6-7 (larger = smaller steps)"},
      {"epsilon_m", &O::epsilon_m, "m", 0, inf, true, false, "obstacle cost margin epsilon"},
      {"obstacle_weight", &O::obstacle_weight, "", 0, inf, false, false, "factor on f_obs"},
      {"self_epsilon_m", &O::self_epsilon_m, "m", 0, inf, true, false, "self-collision margin"},
      {"self_weight", &O::self_weight, "", 0, inf, false, false,
       "factor on the self-collision cost; 0 disables it"},
      {"start_cost_weight", &O::start_cost_weight, "", 0, inf, false, false,
       "factor on the lifted start cost u (eq. 12); Reconfiguration CHOMP's is alpha s / (1 - "
       "alpha)",
       false},
      {"max_joint_step_rad", &O::max_joint_step_rad, "rad", 0, inf, false, false,
       "largest joint motion of any transport waypoint per iteration; 0 = no cap"},
      {"max_start_step_m", &O::max_start_step_m, "m", 0, inf, false, false,
       "largest motion of the object at the free start per iteration; 0 = no cap"},
      {"max_iterations", &O::max_iterations, "", 0, inf, false, false,
       "iterations of eq. 7/11 (accepted steps)"},
      {"relative_tolerance", &O::relative_tolerance, "", 0, inf, false, false,
       "converged when U fell by at most tol |U| over the last convergence_window iterations"},
      {"convergence_window", &O::convergence_window, "iterations", 1, inf, false, false,
       "window of the convergence test"},
      {"sufficient_decrease", &O::sufficient_decrease, "", 0, 1, false, true,
       "Armijo factor of the line search"},
      {"max_backtracks", &O::max_backtracks, "", 0, inf, false, false,
       "step halvings of the line search per iteration"},
      {"time_limit_s", &O::time_limit_s, "s", 0, inf, true, false, "wall-clock cap"},
      {"constraint_tolerance", &O::constraint_tolerance, "", 0, inf, true, false,
       "target |h| of the Newton offset correction (eq. 11c)"},
      {"max_newton_steps", &O::max_newton_steps, "", 1, inf, false, false,
       "Newton steps of the offset correction per iteration"},
      {"max_limit_corrections", &O::max_limit_corrections, "", 0, inf, false, false,
       "smooth joint-limit corrections per iteration"},
      {"object_sphere_tolerance_m", &O::object_sphere_tolerance_m, "m", 0, inf, true, false,
       "covering tolerance of the object's spheres"},
      {"collision_check_interval", &O::collision_check_interval, "iterations", 0, inf, false, false,
       "exact collision check of the iterate every k accepted steps; 0 = at phase ends"},
      {"max_recoveries", &O::max_recoveries, "", 0, inf, false, false,
       "collision recoveries (collision weights raised, descent continued); 0 = none"},
      {"planner_restarts", &O::planner_restarts, "", 0, inf, false, false,
       "after the recoveries, restarts from the problem's collision-free path; 0 = none"},
      {"recovery_weight_factor", &O::recovery_weight_factor, "", 1, inf, false, false,
       "factor on the obstacle or the self-collision weight at each recovery"},
      {"recovery_iterations", &O::recovery_iterations, "iterations", 1, inf, false, false,
       "a recovery still in collision after this many iterations ends (the next raises the "
       "weight again)"},
      {"recovery_perturbation_rad", &O::recovery_perturbation_rad, "rad", 0, inf, false, false,
       "largest joint motion of a recovery's smooth random displacement of the interior; 0 = "
       "none"},
  };
  return table;
}

void ChompOptions::validate() const { validateFields(*this, fields(), "ChompOptions"); }

namespace {
constexpr EnumName<ChompStatus> kStatusNames[] = {
    {ChompStatus::Converged, "converged"},
    {ChompStatus::MaxIterations, "max_iterations"},
    {ChompStatus::Timeout, "timeout"},
    {ChompStatus::Collision, "collision"},
    {ChompStatus::ConstraintViolated, "constraint_violated"},
    {ChompStatus::Numerical, "numerical"}};
}  // namespace

const char* toString(ChompStatus s) { return nameIn(kStatusNames, s, "unknown"); }

ChompStatus chompStatusFromString(const std::string& s) {
  if (const auto c = valueIn(kStatusNames, s)) return *c;
  throw InputError("status: unknown CHOMP status \"" + s + "\"");
}

}  // namespace pgb
