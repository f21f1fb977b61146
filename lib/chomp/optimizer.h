// The CHOMP transport optimizer with a constrained free start point and a start cost
// (paper section IV). It minimises one objective, the value it reports:
//   U(xi) = f_prior + f_obs + f_self + w u(q_0)      (eqs. 5, 9, 12; lib/chomp/README.md)
// Each iteration:
//   1. covariant step (eq. 7)          D = -(1/lambda) A^-1 grad U, grad U exact (below)
//   2. projection (eq. 11b)            D loses the part that changes the linearised h
//   3. step caps                       the transport's part and the start cost's part of D
//                                      scaled apart (joint cap; object motion at the start)
//   4. offset correction (eq. 11c)     Newton steps until |h| <= tol, at every trial point
//   5. joint limits                    smooth A^-1-shaped corrections, re-projection, clamp
//   6. line search                     xi + t D (t <= 1, shortened by a safeguarded
//                                      quadratic) after 4-5 is accepted when U falls by the
//                                      Armijo fraction of t <grad U, D>
//   7. start held                      at a free start, when 6 took less than a quarter of
//                                      D or nothing: the same search along the transport's
//                                      step with row 0 held (lib/chomp/README.md)
// so U never rises within a phase. A phase ends when U fell by less than
// relative_tolerance |U_T| (U without the start cost) over convergence_window iterations, or
// when no step lowers U. With an exact checker the iterate is checked every
// collision_check_interval iterations and at every phase end; a phase that ends in collision
// starts a recovery (the colliding term's weight raised, lib/chomp/README.md "Collision
// recovery"), and the result is the collision-free iterate of least U, else the last one.
// Every phase counts in the iteration and time limits.
// Plain single-goal CHOMP is the same loop with the start fixed (no constraint, no start
// cost).
//
// Choices, and why:
// * Exact gradient. grad U is the Euclidean gradient of the discretised costs that are
//   reported, not CHOMP's functional gradient of their continuous limit: the two differ by
//   O(dt) on smooth stretches but disagree, even in sign, where the clearance has a kink or
//   the trajectory ends, and the line search needs a descent direction of what it measures.
//   The covariant metric A^-1 (eq. 7) and the projection (eq. 11b) are CHOMP's; A^-1 is
//   positive definite and the projection is A-orthogonal, so D is a descent direction.
// * Step caps per part: a steep start cost (alpha near 1) would otherwise scale the whole
//   step down to the start's cap and freeze the transport. The two capped parts may oppose
//   each other; then D is the whole projected step under the smaller of the two scales.
// * Support contact: the object rests on its support at waypoint 0; its covering spheres are
//   measured against the support from its resting face (obstacle_cost.h), so lifting off is
//   charged by how close the object stays, and every waypoint is charged.
// * Rotation chart of the constraint: roll, pitch, yaw of R = Rz Ry Rx in T_c; exactly zero
//   on a level surface and smooth there (singular only at pitch = +-pi/2).
// * Free-coordinate bounds: a crossed bound of (x, y, yaw) joins h as an equality row at the
//   bound for the Newton correction of that iteration (an active set), so the start slides
//   back onto the bound along the surface.
// * Joint limits: libcd's smooth A^-1-shaped corrections (1.01x the violation), then
//   re-projection with start joints resting on a limit held; after three rounds a hard clamp,
//   re-projection with the clamped joints held, and a final clamp. The limits always win;
//   a residual left by that is reported (status ConstraintViolated above 1e-6).
#pragma once

#include <functional>

#include "chomp/chomp_workspace.h"

namespace pgb {

/// Optimises from seed (N x dof; the last row is replaced by problem.goal; for plain CHOMP
/// row 0 is the fixed start). Throws InputError for invalid options or a malformed problem;
/// every other failure (NaN/inf, timeout, collision, constraint) is a status in the result.
ChompResult optimizeTrajectory(const ChompProblem& problem, const ChompOptions& options,
                               const MatX& seed);

/// Same with a caller-owned workspace (built from the same problem and options), reusable
/// across runs of one thread.
ChompResult optimizeTrajectory(ChompWorkspace& ws, const MatX& seed);

/// Watches the optimizer's steps: called with iteration 0 for the projected seed, then after
/// each iteration i = 1, 2, ... with the trajectory and its costs. It must not keep references.
using IterationObserver =
    std::function<void(int iteration, const MatX& xi, const ChompCosts& costs)>;

/// Same, reporting every iterate to `observer` (may be empty).
ChompResult optimizeTrajectory(ChompWorkspace& ws, const MatX& seed,
                               const IterationObserver& observer);

/// The search direction at xi into ws.step, from the costs' gradient in ws.grad and the
/// start term's part in ws.start_grad (as evaluate() leaves them, kinematics at xi): the
/// covariant step (eq. 7) projected (eq. 11b), its transport and start-cost parts capped
/// apart (ChompOptions::max_joint_step_rad, max_start_step_m). Returns the directional
/// derivative <grad U, step>, negative unless xi is stationary.
double searchDirection(ChompWorkspace& ws);

struct IterationOutcome {
  bool accepted = false;    ///< a step lowered the objective (else xi is unchanged)
  int backtracks = 0;       ///< step halvings
  double slope = 0.0;       ///< <grad U, step> of the full step (of the accepted search's)
  double step = 0.0;        ///< the accepted fraction of the step (the last line search's)
  bool start_held = false;  ///< the accepted step held a free start (no step along D lowered U)
};

/// One iteration on xi, whose costs are `costs` and whose gradient is in ws (evaluate()):
/// the search direction, then the line search (steps 4-5 on every trial point) that accepts
/// the first step lowering U by the Armijo fraction of its prediction. On acceptance xi,
/// costs and ws's gradient are those of the new point. Exposed for the benchmarks.
IterationOutcome chompIteration(ChompWorkspace& ws, MatX& xi, ChompCosts& costs);

/// Prepares xi for chompIteration(): steps 4-5 on it, then its costs with their gradient
/// (and the start term's part) into ws. Returns the costs.
ChompCosts prepareIterations(ChompWorkspace& ws, MatX& xi);

/// Steps 4-5 alone: projects xi onto the start constraint and into the joint limits.
/// Returns the constraint residual (0 without a constraint). hold_start: row 0 is left as
/// it is (the step with the start held) and only the interior is brought into the limits.
double enforceConstraints(ChompWorkspace& ws, MatX& xi, bool hold_start = false);

}  // namespace pgb
