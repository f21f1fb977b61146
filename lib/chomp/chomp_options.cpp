#include "chomp/chomp_options.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace pgb {

namespace {
void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    char got[32];
    std::snprintf(got, sizeof got, "%.6g", value + 0.0);  // 0, not 0.000000; -0 as 0
    throw InputError(std::string("ChompOptions.") + field + ": expected " + rule + ", got " + got);
  }
}
}  // namespace

void ChompOptions::validate() const {
  require(n_points >= 3, "n_points", n_points, ">= 3");
  require(std::isfinite(lambda) && lambda > 0, "lambda", lambda, "> 0");
  require(std::isfinite(epsilon_m) && epsilon_m > 0, "epsilon_m", epsilon_m, "> 0");
  require(std::isfinite(obstacle_weight) && obstacle_weight >= 0, "obstacle_weight",
          obstacle_weight, ">= 0");
  require(std::isfinite(self_epsilon_m) && self_epsilon_m > 0, "self_epsilon_m", self_epsilon_m,
          "> 0");
  require(std::isfinite(self_weight) && self_weight >= 0, "self_weight", self_weight, ">= 0");
  require(std::isfinite(start_cost_weight) && start_cost_weight >= 0, "start_cost_weight",
          start_cost_weight, ">= 0");
  require(std::isfinite(max_joint_step_rad) && max_joint_step_rad >= 0, "max_joint_step_rad",
          max_joint_step_rad, ">= 0");
  require(max_iterations >= 0, "max_iterations", max_iterations, ">= 0");
  require(std::isfinite(relative_tolerance) && relative_tolerance >= 0, "relative_tolerance",
          relative_tolerance, ">= 0");
  require(time_limit_s > 0, "time_limit_s", time_limit_s, "> 0");
  require(collision_check_every >= 1, "collision_check_every", collision_check_every, ">= 1");
  require(std::isfinite(constraint_tolerance) && constraint_tolerance > 0, "constraint_tolerance",
          constraint_tolerance, "> 0");
  require(max_newton_steps >= 1, "max_newton_steps", max_newton_steps, ">= 1");
  require(support_release_waypoints >= 0 && support_release_waypoints < n_points,
          "support_release_waypoints", support_release_waypoints, "in [0, n_points)");
  require(max_limit_corrections >= 0, "max_limit_corrections", max_limit_corrections, ">= 0");
  require(std::isfinite(object_sphere_tolerance_m) && object_sphere_tolerance_m > 0,
          "object_sphere_tolerance_m", object_sphere_tolerance_m, "> 0");
}

namespace {
constexpr ChompStatus kAll[] = {
    ChompStatus::Converged, ChompStatus::MaxIterations,      ChompStatus::Timeout,
    ChompStatus::Collision, ChompStatus::ConstraintViolated, ChompStatus::Numerical};
}  // namespace

const char* toString(ChompStatus s) {
  switch (s) {
    case ChompStatus::Converged:
      return "converged";
    case ChompStatus::MaxIterations:
      return "max_iterations";
    case ChompStatus::Timeout:
      return "timeout";
    case ChompStatus::Collision:
      return "collision";
    case ChompStatus::ConstraintViolated:
      return "constraint_violated";
    case ChompStatus::Numerical:
      return "numerical";
  }
  return "unknown";
}

ChompStatus chompStatusFromString(const std::string& s) {
  for (ChompStatus c : kAll)
    if (s == toString(c)) return c;
  throw InputError("status: unknown CHOMP status \"" + s + "\"");
}

}  // namespace pgb
