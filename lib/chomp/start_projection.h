// The GSCHOMP projections (eq. 11) specialised to a constraint on waypoint 0 only.
// Because A = A_s (x) I_dof and C touches only row 0, with g = A_s^-1 e_0:
//   A^-1 C^T y  = g (C_0^T y)^T        C A^-1 C^T = g_0 C_0 C_0^T,
// so both corrections are rank-m outer products and cost O(N dof):
//   (11b)  D <- D - g (C_0^T (g_0 C_0 C_0^T)^-1 C_0 D_0)^T
//   (11c)  xi <- xi - g (C_0^T (g_0 C_0 C_0^T)^-1 h)^T     (the paper drops this inverse)
// Row 0 moves by the least-norm Newton step -C_0^T (C_0 C_0^T)^-1 h, the other waypoints by
// the same smooth A^-1 shape, so the trajectory stays smooth.
#pragma once

#include <array>

#include "chomp/start_constraint.h"

namespace pgb {

/// Joints excluded from the correction (e.g. pinned at a joint limit at waypoint 0), by joint
/// index; a fixed size so that building one allocates nothing. correctOffset refuses a chain
/// with more joints (InputError).
using JointMask = std::array<bool, 64>;

/// Eq. 11b: removes from step D (N x dof) the component that changes the linearised h.
/// data: kinematics at the current q_0; g: A_s^-1 e_0 as an N vector.
void projectStep(const RobotModel& model, const KinematicsData& data, const StartConstraint& c,
                 const VecX& g, MatX& step);

/// Eq. 11c iterated (Newton): corrects xi until |h(q_0)| <= tol or max_steps taken.
/// data is scratch (forward kinematics is recomputed). frozen[j]: joint j not moved.
/// Returns the final residual.
double correctOffset(const RobotModel& model, KinematicsData& data, const StartConstraint& c,
                     const VecX& g, MatX& xi, double tol, int max_steps,
                     const JointMask* frozen = nullptr);

/// correctOffset on a single configuration q (1 x dof, g = 1) that also keeps it within the
/// joint limits: the Newton steps may leave a limit, so the joints beyond one are clamped
/// and held while the others correct the offset, up to four rounds (Newton's target tol).
/// True when q ends within the limits with |h| <= accept.
bool correctOffsetWithinLimits(const RobotModel& model, KinematicsData& data,
                               const StartConstraint& constraint, double tol, double accept,
                               MatX& q);

}  // namespace pgb
