#include "chomp/optimizer.h"

#include <chrono>
#include <cmath>

#include "chomp/joint_limits.h"
#include "chomp/start_projection.h"
#include "core/error.h"
#include "world/collision_checker.h"

namespace pgb {

namespace {

double reproject(ChompWorkspace& ws, MatX& xi, const JointMask* frozen) {
  const ChompProblem& p = ws.problem;
  if (!p.constraint) return 0.0;
  return correctOffset(ws.model, ws.scratch, *p.constraint, ws.g0, xi,
                       ws.options.constraint_tolerance, ws.options.max_newton_steps, frozen);
}

// Joints of waypoint 0 resting on a limit: the re-projection must not move them.
JointMask pinnedAtLimit(const MatX& xi, const VecX& lo, const VecX& hi) {
  JointMask m{};
  for (int j = 0; j < xi.cols() && j < static_cast<int>(m.size()); ++j)
    m[static_cast<size_t>(j)] = xi(0, j) <= lo[j] + 1e-9 || xi(0, j) >= hi[j] - 1e-9;
  return m;
}

}  // namespace

double enforceConstraints(ChompWorkspace& ws, MatX& xi) {
  const VecX lo = ws.model.lowerLimits(), hi = ws.model.upperLimits();
  const int f0 = ws.metric.firstFree();
  double residual = reproject(ws, xi, nullptr);
  // Smooth corrections, then re-projection (which may undo a little of them), a few rounds.
  for (int round = 0; round < 3; ++round) {
    if (maxLimitViolation(xi, lo, hi, f0) == 0.0) return residual;
    smoothLimitCorrection(xi, ws.metric, lo, hi, ws.options.max_limit_corrections, ws.column);
    const JointMask pinned = pinnedAtLimit(xi, lo, hi);
    residual = reproject(ws, xi, &pinned);
  }
  if (maxLimitViolation(xi, lo, hi, f0) == 0.0) return residual;
  // Last resort: clamp, re-project with the clamped start joints held, clamp again.
  clampToLimits(xi, lo, hi, f0);
  const JointMask pinned = pinnedAtLimit(xi, lo, hi);
  reproject(ws, xi, &pinned);
  clampToLimits(xi, lo, hi, f0);
  if (!ws.problem.constraint) return 0.0;
  forwardKinematics(ws.model, ws.scratch, xi.row(0).transpose());
  return constraintResidual(ws.model, ws.scratch, *ws.problem.constraint);
}

ChompCosts chompIteration(ChompWorkspace& ws, MatX& xi) {
  const ChompOptions& o = ws.options;
  // 1. Covariant step (eq. 7).
  ws.step = ws.grad;
  ws.metric.applyInverse(ws.step);
  ws.step *= -1.0 / o.lambda;
  // 2. Projection onto C D = 0 (eq. 11b), C at the current start.
  if (ws.problem.constraint)
    projectStep(ws.model, ws.kin.data[0], *ws.problem.constraint, ws.g0, ws.step);
  // 3. Joint cap.
  if (o.max_joint_step_rad > 0.0) {
    const double m = ws.step.cwiseAbs().maxCoeff();
    if (m > o.max_joint_step_rad) ws.step *= o.max_joint_step_rad / m;
  }
  xi += ws.step;
  // 4-5. Offset correction (eq. 11c, Newton) and joint limits.
  enforceConstraints(ws, xi);
  return ws.evaluate(xi, &ws.grad);
}

ChompResult optimizeTrajectory(const ChompProblem& problem, const ChompOptions& options,
                               const MatX& seed) {
  options.validate();
  ChompWorkspace ws(problem, options);
  return optimizeTrajectory(ws, seed);
}

ChompResult optimizeTrajectory(ChompWorkspace& ws, const MatX& seed) {
  return optimizeTrajectory(ws, seed, IterationObserver());
}

ChompResult optimizeTrajectory(ChompWorkspace& ws, const MatX& seed,
                               const IterationObserver& observer) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ChompOptions& o = ws.options;
  const ChompProblem& p = ws.problem;
  ChompResult r;
  if (seed.rows() != o.n_points || seed.cols() != ws.model.dof())
    throw InputError("seed: expected " + std::to_string(o.n_points) + " x " +
                     std::to_string(ws.model.dof()) + ", got " + std::to_string(seed.rows()) +
                     " x " + std::to_string(seed.cols()));
  MatX xi = seed;
  xi.row(xi.rows() - 1) = p.goal.transpose();
  auto finish = [&](ChompStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.trajectory = xi;
    r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.time_per_iteration_s = r.iterations > 0 ? r.time_total_s / r.iterations : 0.0;
    return r;
  };
  if (!allFinite(xi)) return finish(ChompStatus::Numerical, "seed or goal is not finite");
  r.constraint_residual = enforceConstraints(ws, xi);
  r.costs = ws.evaluate(xi, &ws.grad);
  r.cost_history.push_back(r.costs.total());
  if (observer) observer(0, xi, r.costs);
  bool converged = false, collision_free = p.checker == nullptr, timed_out = false;
  for (int it = 1; it <= o.max_iterations; ++it) {
    const double before = r.costs.total();
    r.costs = chompIteration(ws, xi);
    r.iterations = it;
    const double now = r.costs.total();
    r.cost_history.push_back(now);
    if (observer) observer(it, xi, r.costs);
    if (!std::isfinite(now) || !allFinite(xi) || !ws.grad.allFinite())
      return finish(ChompStatus::Numerical,
                    "non-finite cost or trajectory at iteration " + std::to_string(it));
    converged = std::abs(before - now) <= o.relative_tolerance * std::abs(now);
    if (p.checker && it % o.collision_check_every == 0)
      collision_free = !p.checker->checkTrajectory(xi, ws.scratch).collision;
    if (converged && collision_free && (!p.checker || it % o.collision_check_every == 0)) break;
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.time_limit_s) {
      timed_out = true;
      break;
    }
  }
  if (p.constraint) {
    forwardKinematics(ws.model, ws.scratch, xi.row(0).transpose());
    r.constraint_residual = constraintResidual(ws.model, ws.scratch, *p.constraint);
  }
  if (p.checker) collision_free = !p.checker->checkTrajectory(xi, ws.scratch).collision;
  if (p.constraint && r.constraint_residual > 1e-6)
    return finish(ChompStatus::ConstraintViolated,
                  "start constraint residual " + std::to_string(r.constraint_residual));
  if (!collision_free) return finish(ChompStatus::Collision, "exact checker reports a collision");
  if (timed_out) return finish(ChompStatus::Timeout, "time limit reached");
  if (converged) return finish(ChompStatus::Converged, "relative cost decrease below tolerance");
  return finish(ChompStatus::MaxIterations, "iteration limit reached");
}

}  // namespace pgb
