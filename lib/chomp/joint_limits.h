// Joint limits along a trajectory. CHOMP's update is smooth, so a violation is removed by
// a smooth update too (libcd): move joint j by the A^-1-shaped bump centred on its worst
// waypoint t, sized to take it back 1.01x the violation inside the limit; repeat until
// clear. A final hard clamp is the last resort.
#pragma once

#include "chomp/smoothness.h"
#include "robot/robot_model.h"

namespace pgb {

/// Largest limit violation (rad or m) over the free waypoints; 0 when within limits.
double maxLimitViolation(const MatX& xi, const VecX& lower, const VecX& upper, int first_free);

/// Smooth corrections until within limits or max_corrections used; column is a
/// preallocated N x 1 scratch. Returns true when within limits at the end.
bool smoothLimitCorrection(MatX& xi, const SmoothnessMetric& metric, const VecX& lower,
                           const VecX& upper, int max_corrections, MatX& column);

/// Clamps every free waypoint into the limits.
void clampToLimits(MatX& xi, const VecX& lower, const VecX& upper, int first_free);

}  // namespace pgb
