// The checks every optimised trajectory of a run passes, book or drill, in one order with one
// set of messages (the first failure found sets the record's status):
//
//   numerical  the optimiser failed numerically, or the trajectory or its cost is not finite
//   timeout    the optimiser stopped at its time limit
//   collision  the exact checker finds a contact on the whole trajectory (robot, world, the
//              held object), every segment stepped at check_step_rad
//   joint_limits  a waypoint beyond the joint limits by more than joint_tolerance_rad
//   constraint the start waypoint off its piece of the constraint surface by more than
//              constraint_tolerance
//   goal       the last waypoint off the goal configuration by more than joint_tolerance_rad
//
// The task's own checks follow these in the caller: for the book the insertion, pushing
// reachability and the push arm (experiment/algorithms.cpp); for the drill the lift's torques
// (experiment/drill.cpp).
#pragma once

#include <string>

#include "chomp/optimizer.h"
#include "records/record.h"
#include "records/runner_options.h"
#include "tasks/context.h"

namespace pgb::bench {

/// The numerical check: false (and r failed with status numerical) when the optimiser failed
/// numerically or the trajectory or its cost (`cost`, the scoring function's value) is not
/// finite.
bool passesNumericalCheck(const ChompResult& res, double cost, RunRecord& r);

/// The checks from timeout to goal on res.trajectory with the start on piece `surface`:
/// false (and r failed with the first failure's status and message) when one fails.
/// data is scratch.
bool passesTrajectoryChecks(const TaskContext& ctx, const ChompResult& res, int surface,
                            const RunnerOptions& options, KinematicsData& data, RunRecord& r);

}  // namespace pgb::bench
