// What `pregrasp-bench validate` reports of a book scene beyond loading it: the constraint
// surface's pieces (always), and with --surface how much of the surface is graspable and how
// much of that a push the arm follows reaches (tasks/surface_feasibility.h, with the runs'
// push and push_arm options), with --stability how many of the pushes the arm could not follow
// it follows with more IK effort or another seed.
#pragma once

#include <ostream>

#include "records/runner_options.h"
#include "tasks/context.h"

namespace pgb::bench {

/// One indented line "  constraint: ...": the pieces, where they lie and how long they are;
/// for a computed surface then reportGaps' line, and for a reachable one "  occupied: ...", the
/// stretches an obstacle stands on and which.
void reportPieces(std::ostream& out, const TaskContext& ctx);

/// "  off the surface: ...": every stretch of a computed surface's sides that is not on it,
/// consecutive samples with the same reason merged, and the reason: the world bodies the
/// grasps found collide with, the robot against itself, or no IK solution within the joint
/// limits (TaskContext's IK and checkers; nothing for a hand-entered surface).
void reportGaps(std::ostream& out, const TaskContext& ctx);

/// "  surface: ..." (and "  stability: ..." when asked), computed as the runs compute them.
void reportSurface(std::ostream& out, const TaskContext& ctx, const RunnerOptions& options,
                   bool stability);

}  // namespace pgb::bench
