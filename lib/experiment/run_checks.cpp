#include "experiment/run_checks.h"

#include <cmath>

#include "chomp/joint_limits.h"
#include "chomp/start_constraint.h"
#include "core/error.h"
#include "experiment/algorithms.h"
#include "robot/kinematics.h"
#include "tasks/transport.h"

namespace pgb::bench {

bool passesNumericalCheck(const ChompResult& res, double cost, RunRecord& r) {
  if (res.status != ChompStatus::Numerical && res.trajectory.allFinite() && std::isfinite(cost))
    return true;
  failRun(r, RunStatus::Numerical,
          res.message.empty() ? "non-finite trajectory or cost" : res.message);
  return false;
}

bool passesTrajectoryChecks(const TaskContext& ctx, const ChompResult& res, int surface,
                            const RunnerOptions& options, KinematicsData& data, RunRecord& r) {
  const MatX& xi = res.trajectory;
  if (res.status == ChompStatus::Timeout) {
    failRun(r, RunStatus::Timeout, res.message);
    return false;
  }
  // A start where the held object overlaps a body (possible on a reachable surface): no push
  // puts the object there, whatever else the trajectory does.
  if (xi.rows() > 0) {
    const std::vector<std::string> occupied =
        ctx.checker().attachedContacts(xi.row(0).transpose(), data);
    if (!occupied.empty()) {
      std::string bodies;
      for (const std::string& id : occupied) bodies += (bodies.empty() ? "" : ", ") + id;
      failRun(r, RunStatus::Unreachable,
              "o_tau is occupied by " + bodies + ": no push puts the object there");
      return false;
    }
  }
  int segment = -1;
  const CollisionReport coll =
      ctx.checker().checkTrajectory(xi, data, options.check_step_rad, &segment);
  if (coll.collision) {
    failRun(r, RunStatus::Collision,
            "collision " + coll.pair + " on segment " + std::to_string(segment));
    return false;
  }
  const double limits =
      maxLimitViolation(xi, ctx.model().lowerLimits(), ctx.model().upperLimits(), 0);
  if (limits > options.joint_tolerance_rad) {
    failRun(r, RunStatus::JointLimits, "joint limit violated by " + formatNumber(limits) + " rad");
    return false;
  }
  forwardKinematics(ctx.model(), data, xi.row(0).transpose());
  const double residual = constraintResidual(ctx.model(), data, startConstraint(ctx, surface));
  if (!(residual <= options.constraint_tolerance)) {
    failRun(r, RunStatus::Constraint, "start constraint residual " + formatNumber(residual));
    return false;
  }
  const double goal_err = (xi.row(xi.rows() - 1).transpose() - ctx.goal().q).cwiseAbs().maxCoeff();
  if (goal_err > options.joint_tolerance_rad) {
    failRun(r, RunStatus::Goal, "last waypoint is " + formatNumber(goal_err) + " rad off the goal");
    return false;
  }
  return true;
}

}  // namespace pgb::bench
