// The CHOMP transport optimizer with a constrained free start point and a start cost
// (paper section IV). Each iteration:
//   1. covariant step (eq. 7)          D = -(1/lambda) A^-1 grad U
//   2. projection (eq. 11b)            D loses the part that changes the linearised h
//   3. optional joint cap              D scaled so no joint moves more than the cap
//   4. offset correction (eq. 11c)     Newton steps until |h| <= tol
//   5. joint limits                    smooth A^-1-shaped corrections, re-projection, clamp
// Plain single-goal CHOMP is the same loop with the start fixed (no constraint, no start
// cost). Every collision_check_every iterations the exact checker (if any) is run; the loop
// stops once converged and collision-free.
//
// Choices, and why:
// * |xdot| power: the obstacle gradient carries |xdot| once, as in the paper; it is then the
//   exact Euler-Lagrange expression of f_obs = int c |xdot| dt, the cost we report and check
//   (libcd's second factor of |xdot| is a different, unreported functional). All gradients
//   are Euclidean gradients of the discretised costs (functional ones times dt), the scale
//   of A xi + b, so one lambda serves all terms.
// * Support contact: the object rests on its support at waypoint 0, where its covering
//   spheres reach into the table. Its spheres on waypoints [0, support_release_waypoints)
//   see sdf_without_support (so other obstacles next to it still count) or, without one,
//   are not charged there. The robot's own spheres are charged everywhere.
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

/// One iteration (steps 1-5) on xi, whose gradient is in ws.grad; then re-evaluates the
/// costs and gradient at the new xi. Exposed for the benchmarks.
ChompCosts chompIteration(ChompWorkspace& ws, MatX& xi);

/// Steps 4-5 alone: projects xi onto the start constraint and into the joint limits.
/// Returns the constraint residual (0 without a constraint).
double enforceConstraints(ChompWorkspace& ws, MatX& xi);

}  // namespace pgb
