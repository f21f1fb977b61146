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

/// One indented line "  constraint: ...": the pieces, where they lie and how long they are.
void reportPieces(std::ostream& out, const TaskContext& ctx);

/// "  surface: ..." (and "  stability: ..." when asked), computed as the runs compute them.
void reportSurface(std::ostream& out, const TaskContext& ctx, const RunnerOptions& options,
                   bool stability);

}  // namespace pgb::bench
