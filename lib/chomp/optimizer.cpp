#include "chomp/optimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "chomp/joint_limits.h"
#include "chomp/start_projection.h"
#include "core/error.h"
#include "core/rng.h"
#include "world/collision_checker.h"

namespace pgb {

namespace {

// The largest start constraint residual of an accepted iterate and of a result.
constexpr double kResidualLimit = 1e-6;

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

double enforceConstraints(ChompWorkspace& ws, MatX& xi, bool hold_start) {
  const VecX& lo = ws.model.lowerLimits();
  const VecX& hi = ws.model.upperLimits();
  if (hold_start) {
    // Row 0 is where it was, on the surface and within the limits: the corrections act on
    // the interior alone, shaped by the metric with the start held.
    for (int round = 0; round < 3; ++round) {
      if (maxLimitViolation(xi, lo, hi, 1) == 0.0) return 0.0;
      smoothLimitCorrection(xi, *ws.fixed_metric, lo, hi, ws.options.max_limit_corrections,
                            ws.column);
    }
    clampToLimits(xi, lo, hi, 1);
    return 0.0;
  }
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

namespace {

// Largest first-order motion of the object at the start for a step d of row 0 (dof): its
// position in the plane plus its heading change times its reach (ChompOptions).
// d is taken as the row it is (a copy into a VecX would allocate).
template <typename Row>
double startTravel(const ChompWorkspace& ws, const Row& d) {
  const Eigen::Matrix<double, 6, 1> v = ws.start_jacobian * d;
  return v.head<2>().norm() + std::abs(v[5]) * ws.start_reach_m;
}

// The largest factor on a step that keeps it within the joint cap and, at a free start, the
// start cap (infinity without caps).
double capRatio(const ChompWorkspace& ws, const MatX& step) {
  const ChompOptions& o = ws.options;
  double ratio = std::numeric_limits<double>::infinity();
  if (o.max_joint_step_rad > 0.0) {
    const double m = step.cwiseAbs().maxCoeff();
    if (m > 0.0) ratio = o.max_joint_step_rad / m;
  }
  if (ws.metric.startFree() && o.max_start_step_m > 0.0) {
    const double travel = startTravel(ws, step.row(0).transpose());
    if (travel > 0.0) ratio = std::min(ratio, o.max_start_step_m / travel);
  }
  return ratio;
}

// Scale (<= 1) that keeps a step within the caps.
double stepScale(const ChompWorkspace& ws, const MatX& step) {
  return std::min(1.0, capRatio(ws, step));
}

// Covariant step of a gradient (eq. 7) projected onto the linearised constraint (eq. 11b).
void covariantStep(ChompWorkspace& ws, MatX& step) {
  ws.metric.applyInverse(step);
  step *= -1.0 / ws.options.lambda;
  if (ws.problem.constraint)
    projectStep(ws.model, ws.kin.data[0], *ws.problem.constraint, ws.g0, step);
}

double frobenius(const MatX& a, const MatX& b) { return (a.array() * b.array()).sum(); }

}  // namespace

double searchDirection(ChompWorkspace& ws) {
  const bool start_term = ws.metric.startFree() && ws.problem.start_cost != nullptr &&
                          ws.options.start_cost_weight > 0.0;
  if (ws.metric.startFree())
    frameJacobian(ws.model, ws.kin.data[0], ws.start_link, ws.start_grasp, ws.start_jacobian);
  // The transport's part (every term but the start cost) and the start cost's part (row 0
  // only, so A^-1 of it is g0 times that row), each capped on its own.
  ws.step = ws.grad;
  if (start_term) ws.step.row(0) -= ws.start_grad.transpose();
  covariantStep(ws, ws.step);
  const double s_transport = stepScale(ws, ws.step);
  if (!start_term) {
    ws.step *= s_transport;
    return frobenius(ws.grad, ws.step);
  }
  ws.step_start.setZero();
  ws.step_start.row(0) = ws.start_grad.transpose();
  covariantStep(ws, ws.step_start);
  const double s_start = stepScale(ws, ws.step_start);
  const double s_common = std::min(s_transport, s_start);
  ws.trial = ws.step;  // unscaled transport part, for the fallback below
  ws.step = s_transport * ws.step + s_start * ws.step_start;
  const double slope = frobenius(ws.grad, ws.step);
  if (slope < 0.0) return slope;
  // The two parts scaled apart can oppose each other's decrease; the whole projected
  // covariant step under one scale cannot (A^-1 restricted to C D = 0 is positive
  // semi-definite), so it is the fallback.
  ws.step = s_common * (ws.trial + ws.step_start);
  return frobenius(ws.grad, ws.step);
}

ChompCosts prepareIterations(ChompWorkspace& ws, MatX& xi) {
  ws.step_fraction = 1.0;
  ws.held_step_fraction = 1.0;
  ws.cg_valid = false;
  enforceConstraints(ws, xi);
  return ws.evaluate(xi, &ws.grad, &ws.start_grad);
}

namespace {

// The longest step the line search tries, a multiple of D.
constexpr double kMaxStep = 64.0;

// The line search along ws.step (slope <grad U, step>): true, with xi, costs and ws's
// gradient those of the accepted point, when a step lowers U by the Armijo fraction of its
// prediction.
bool lineSearch(ChompWorkspace& ws, MatX& xi, ChompCosts& costs, double slope,
                double& step_fraction, bool hold_start, IterationOutcome& out) {
  const ChompOptions& o = ws.options;
  const double u = costs.total();
  // A direction along which U does not fall to first order: xi is stationary along it.
  if (!(slope < -1e-14 * std::max(1.0, std::abs(u)))) return false;
  // The first trial is the step the last line search predicted best (at most the full
  // step). Each trial's value gives the curvature of U along D, and the next step is the
  // minimiser of that quadratic, safeguarded: within [t/10, t/2] after a rejection and
  // [t/2, 2t] for the next iteration after an acceptance. On a steady curvature the first
  // trial is accepted and lands near the minimum along D.
  // D within the caps: up to the factor that reaches them (at least 1), at most kMaxStep.
  const double t_max = std::clamp(capRatio(ws, ws.step), 1.0, kMaxStep);
  double t = std::min(t_max, step_fraction);
  for (int k = 0; k <= o.max_backtracks; ++k) {
    ws.trial = xi + t * ws.step;
    // A trial the projection cannot put back on the surface (a start pinned at joint limits
    // the correction may not move) is rejected like one that does not lower U.
    if (enforceConstraints(ws, ws.trial, hold_start) > kResidualLimit) {
      ++out.backtracks;
      t *= 0.5;
      continue;
    }
    const ChompCosts c = ws.evaluate(ws.trial, &ws.trial_grad, &ws.trial_start_grad);
    const double v = c.total();
    const double excess = v - u - t * slope;  // = curvature * t^2 / 2 for a quadratic
    const double t_best = excess > 0.0 ? -slope * t * t / (2.0 * excess) : 2.0 * t;
    if (std::isfinite(v) && v <= u + o.sufficient_decrease * t * slope) {
      xi.swap(ws.trial);
      ws.grad.swap(ws.trial_grad);
      ws.start_grad.swap(ws.trial_start_grad);
      costs = c;
      // At least 1/1024 of the full step to start from next time: a run of short steps
      // (the start at a kink) must not leave the search unable to lengthen it again.
      step_fraction = std::max(std::clamp(t_best, 0.5 * t, 2.0 * t), 1.0 / 1024.0);
      out.step = t;
      return true;
    }
    ++out.backtracks;
    t = std::isfinite(v) ? std::clamp(t_best, 0.1 * t, 0.5 * t) : 0.1 * t;
  }
  return false;
}

// The covariant step of the transport with the start held (Pre-Grasp's step), into
// ws.step, capped; returns its slope.
double fixedStartDirection(ChompWorkspace& ws) {
  ws.step = ws.grad;
  ws.step.row(0).setZero();
  ws.fixed_metric->applyInverse(ws.step);
  ws.step *= -1.0 / ws.options.lambda;
  ws.step *= stepScale(ws, ws.step);
  return frobenius(ws.grad, ws.step);
}

}  // namespace

namespace {

// Conjugate directions (Polak-Ribiere+, preconditioned by CHOMP's covariant step): ws.step,
// the covariant step D = -M g whose slope is `slope`, plus beta times the last direction,
// beta = <g - g', M g> / <g', M g'>, kept when it descends and within the caps; otherwise D
// alone. Returns the slope of ws.step.
double conjugateDirection(ChompWorkspace& ws, double slope) {
  const double gm = -slope;
  if (!ws.cg_valid || !(gm > 0.0) || !(ws.cg_gm > 0.0)) return slope;
  const double beta = std::max(0.0, (gm + frobenius(ws.cg_gradient, ws.step)) / ws.cg_gm);
  if (!(beta > 0.0)) return slope;
  ws.trial = ws.step;  // D, should the conjugate direction not descend
  ws.step += beta * ws.cg_direction;
  ws.step *= stepScale(ws, ws.step);
  const double conjugate = frobenius(ws.grad, ws.step);
  if (conjugate < 0.0) return conjugate;
  ws.step.swap(ws.trial);
  return slope;
}

}  // namespace

IterationOutcome chompIteration(ChompWorkspace& ws, MatX& xi, ChompCosts& costs) {
  IterationOutcome out;
  out.slope = searchDirection(ws);
  const double gm = -out.slope;  // <g, M g> of the covariant step
  out.slope = conjugateDirection(ws, out.slope);
  ws.cg_gradient = ws.grad;  // the gradient here, before the line search replaces it
  out.accepted = lineSearch(ws, xi, costs, out.slope, ws.step_fraction, false, out);
  ws.cg_valid = out.accepted;
  if (out.accepted) {
    ws.cg_direction = ws.step;
    ws.cg_gm = gm;
  }
  // At a free start the step's start part can stall the whole step: a kink of the start
  // cost under the start (a minimum of the interpolated u_R*, the edge of its feasible part),
  // a steep start cost's curvature along D, or the start cap scaling D down (max_start_step_m)
  // while the constraint's curvature or the joint limits bend the start's path. The line
  // search then accepts only a small fraction of D, or none, and the transport, whose part of
  // D alone would lower U, stalls with it. Then the transport's step with the start held
  // (Pre-Grasp's step, a descent direction of U) follows. The rule depends only on the start
  // being free, not on which terms U has.
  if (ws.fixed_metric && (!out.accepted || out.step < 0.25)) {
    const double slope = fixedStartDirection(ws);
    if (lineSearch(ws, xi, costs, slope, ws.held_step_fraction, true, out)) {
      ws.cg_valid = false;
      out.accepted = true;
      out.start_held = true;
      out.slope = slope;
    }
  }
  // No step lowered U: the kinematics cache holds the last trial, not xi.
  if (!out.accepted) ws.evaluate(xi, &ws.grad, &ws.start_grad);
  return out;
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

namespace {

// The collision weights' factors of the current phase (1, 1 before any recovery).
struct Scales {
  double obstacle = 1.0, self = 1.0;
  bool raised() const { return obstacle != 1.0 || self != 1.0; }
};

// U with the options' collision weights, from costs evaluated under the scaled weights (the
// terms are linear in their weights).
double unscaledTotal(const ChompCosts& c, const Scales& s) {
  return c.smoothness + c.start + c.obstacle / s.obstacle + c.self / s.self;
}

// The exact checker's verdicts on iterates, and the best collision-free one (least U with the
// options' weights).
struct CollisionWatch {
  const CollisionChecker* checker = nullptr;
  double step_rad = 0.04;
  MatX best;
  double best_u = std::numeric_limits<double>::infinity();
  /// The checked iterate of least U in collision: the result when none was collision-free.
  MatX best_colliding;
  double best_colliding_u = std::numeric_limits<double>::infinity();
  int checks = 0;
  bool last_self = false;  ///< the last collision found was the robot against itself
  /// True when xi is collision-free (always without a checker); keeps it when best.
  bool check(const MatX& xi, const ChompCosts& costs, const Scales& scales, KinematicsData& data) {
    if (!checker) return true;
    ++checks;
    const CollisionReport report = checker->checkTrajectory(xi, data, step_rad);
    const double u = unscaledTotal(costs, scales);
    if (report.collision) {
      last_self = report.self;
      if (u < best_colliding_u) {
        best_colliding_u = u;
        best_colliding = xi;
      }
      return false;
    }
    if (u < best_u) {
      best_u = u;
      best = xi;
    }
    return true;
  }
  bool found() const { return std::isfinite(best_u); }
};

// A recovery's perturbation (MoveIt CHOMP's recovery draws anew too): the interior moved by
// A^-1 z, z standard normal per waypoint and joint, scaled to the largest joint motion
// ChompOptions::recovery_perturbation_rad: a smooth displacement that keeps the ends. Then
// the joint limits (the start, on its surface, is held).
void perturbInterior(ChompWorkspace& ws, MatX& xi, Rng& rng) {
  const SmoothnessMetric& held = ws.fixed_metric ? *ws.fixed_metric : ws.metric;
  MatX& d = ws.trial;
  for (int t = 0; t < d.rows(); ++t)
    for (int j = 0; j < d.cols(); ++j) d(t, j) = rng.normal();
  d.row(0).setZero();
  d.row(d.rows() - 1).setZero();
  held.applyInverse(d);
  const double m = d.cwiseAbs().maxCoeff();
  if (!(m > 0.0)) return;
  xi += (ws.options.recovery_perturbation_rad / m) * d;
  enforceConstraints(ws, xi, ws.fixed_metric != nullptr);
}

}  // namespace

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
  CollisionWatch watch;
  watch.checker = p.checker;
  watch.step_rad = p.check_step_rad;
  auto finish = [&](ChompStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.trajectory = xi;
    r.collision_checks = watch.checks;
    r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.time_per_iteration_s = r.iterations > 0 ? r.time_total_s / r.iterations : 0.0;
    return r;
  };
  ws.setCollisionScales(1.0, 1.0);
  if (!allFinite(xi)) return finish(ChompStatus::Numerical, "seed or goal is not finite");
  r.costs = prepareIterations(ws, xi);
  if (p.constraint) {
    forwardKinematics(ws.model, ws.scratch, xi.row(0).transpose());
    r.constraint_residual = constraintResidual(ws.model, ws.scratch, *p.constraint);
  }
  r.cost_history.push_back(r.costs.total());
  if (observer) observer(0, xi, r.costs);
  if (!std::isfinite(r.costs.total()) || !allFinite(xi) || !ws.grad.allFinite())
    return finish(ChompStatus::Numerical, "non-finite cost or gradient at the seed");
  const bool periodic = p.checker && o.collision_check_interval > 0;
  Scales scales;
  if (periodic) watch.check(xi, r.costs, scales, ws.scratch);
  bool timed_out = false, stalled = false, last_free = !p.checker;
  const int k = o.convergence_window;
  int phase_start = 0;  // cost_history index where the current weights began
  int free_since = -1;  // in a recovery: the first iteration found collision-free
  Rng rng(p.recovery_seed);
  bool in_restart = false;  // descending from the planner's path
  // A new phase (a recovery's raised weights, or the planner's path) from xi: its costs, the
  // line search and conjugate directions started afresh, a new objective in cost_history.
  auto beginPhase = [&] {
    r.costs = ws.evaluate(xi, &ws.grad, &ws.start_grad);
    ws.step_fraction = 1.0;
    ws.held_step_fraction = 1.0;
    ws.cg_valid = false;
    phase_start = static_cast<int>(r.cost_history.size());
    r.recovery_starts.push_back(phase_start);
    r.cost_history.push_back(r.costs.total());
    stalled = false;
    free_since = -1;
  };
  while (r.iterations < o.max_iterations) {
    const IterationOutcome step = chompIteration(ws, xi, r.costs);
    r.backtracks += step.backtracks;
    bool phase_end = false;
    stalled = !step.accepted;
    if (step.accepted) {
      const int it = ++r.iterations;
      const double now = r.costs.total();
      r.cost_history.push_back(now);
      if (observer) observer(it, xi, r.costs);
      if (!ws.grad.allFinite())
        return finish(ChompStatus::Numerical,
                      "non-finite gradient at iteration " + std::to_string(it));
      // Relative to the transport's part of U: the start cost has a floor no step removes
      // (the least push onto the surface), which at alpha near 1 is most of U.
      const double tol = o.relative_tolerance * std::abs(r.costs.total() - r.costs.start);
      const int h = static_cast<int>(r.cost_history.size()) - 1;
      phase_end = h - phase_start >= k && r.cost_history[static_cast<size_t>(h - k)] - now <= tol;
      if (in_restart) {
        // Every iterate checked: the watch keeps the best collision-free one.
        watch.check(xi, r.costs, scales, ws.scratch);
      } else if (scales.raised()) {
        // A recovery checks every iterate until one is collision-free, then ends
        // convergence_window iterations later (MoveIt CHOMP's iterations after the first
        // collision-free one), or at the convergence test.
        if (free_since < 0 && watch.check(xi, r.costs, scales, ws.scratch)) free_since = it;
        phase_end |= free_since >= 0 && it - free_since >= k;
        // Still in collision after recovery_iterations: the next recovery raises the weight.
        phase_end |= free_since < 0 && h - phase_start >= o.recovery_iterations;
      } else if (!phase_end && periodic && it % o.collision_check_interval == 0) {
        watch.check(xi, r.costs, scales, ws.scratch);
      }
    }
    if (phase_end || stalled) {
      last_free = watch.check(xi, r.costs, scales, ws.scratch);
      if (!last_free && r.recoveries >= o.max_recoveries && r.iterations < o.max_iterations &&
          r.restarts < o.planner_restarts && p.restart_path) {
        // The recoveries are spent and the iterate still collides: the descent goes on from
        // a collision-free path of the problem's planner from the iterate's start, with the
        // options' weights, every iterate checked (lib/chomp/README.md).
        ++r.restarts;
        std::optional<MatX> path = p.restart_path(xi.row(0).transpose());
        if (path && path->rows() == xi.rows() && path->cols() == xi.cols() && allFinite(*path)) {
          xi = *path;
          xi.row(xi.rows() - 1) = p.goal.transpose();
          scales = Scales();
          ws.setCollisionScales(1.0, 1.0);
          beginPhase();
          watch.check(xi, r.costs, scales, ws.scratch);  // the planner's path, collision-free
          in_restart = true;
          continue;
        }
      }
      if (last_free || r.recoveries >= o.max_recoveries || r.iterations >= o.max_iterations) {
        r.converged = true;
        break;
      }
      // Collision recovery: the same descent from here with the term of what collides (the
      // robot against itself, or against the world) weighted more (lib/chomp/README.md).
      ++r.recoveries;
      (watch.last_self ? scales.self : scales.obstacle) *= o.recovery_weight_factor;
      ws.setCollisionScales(scales.obstacle, scales.self);
      if (o.recovery_perturbation_rad > 0.0) perturbInterior(ws, xi, rng);
      beginPhase();
      continue;
    }
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.time_limit_s) {
      timed_out = true;
      break;
    }
  }
  if (!r.converged && !stalled) last_free = watch.check(xi, r.costs, scales, ws.scratch);
  // The result: the collision-free iterate of least U (with the options' weights) among those
  // checked (the last one included, when free), else (after a recovery) the checked iterate
  // of least U, else the last; its costs with the options' weights. Before a recovery U falls at
  // every iteration, so a collision-free last iterate of a run without recoveries is its best.
  const bool adjusted = r.recoveries > 0 || r.restarts > 0;  // a recovery or a restart
  const bool replaced = watch.found() && !(last_free && !adjusted);
  if (replaced) {
    xi = watch.best;
    last_free = true;
  } else if (!last_free && std::isfinite(watch.best_colliding_u) && adjusted) {
    // No collision-free iterate: the checked one of least U (a recovery's perturbation may
    // have left the last above it).
    xi = watch.best_colliding;
  }
  if (adjusted || replaced) {
    ws.setCollisionScales(1.0, 1.0);
    r.costs = ws.evaluate(xi, nullptr);
  }
  if (p.constraint) {
    forwardKinematics(ws.model, ws.scratch, xi.row(0).transpose());
    r.constraint_residual = constraintResidual(ws.model, ws.scratch, *p.constraint);
  }
  if (p.constraint && r.constraint_residual > kResidualLimit)
    return finish(ChompStatus::ConstraintViolated,
                  "start constraint residual " + std::to_string(r.constraint_residual));
  if (!last_free) return finish(ChompStatus::Collision, "exact checker reports a collision");
  if (timed_out) return finish(ChompStatus::Timeout, "time limit reached");
  const std::string recovered =
      (r.recoveries > 0 ? " (after " + std::to_string(r.recoveries) + " collision recoveries" +
                              (r.restarts > 0 ? " and a restart from the planner's path" : "") + ")"
                        : "");
  if (stalled)
    return finish(ChompStatus::Converged,
                  "no step along the descent direction lowers the cost" + recovered);
  if (r.converged)
    return finish(ChompStatus::Converged, "relative cost decrease below tolerance over " +
                                              std::to_string(k) + " iterations" + recovered);
  return finish(ChompStatus::MaxIterations, "iteration limit reached");
}

}  // namespace pgb
