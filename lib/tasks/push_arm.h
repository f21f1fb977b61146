// Push-arm feasibility (paper §V, last paragraph): the pushing planner gives only the
// object's and the hand's paths; the arm must follow the hand. IK along the path, the
// hand behind the pushed face with its fingertips on the face; where IK fails (or the
// arm collides, or jumps), the offending lattice edge is removed and the push re-planned.
#pragma once

#include "push/cost_to_come.h"
#include "push/push_problem.h"
#include "tasks/context.h"

namespace pgb {

struct PushArmOptions {
  /// Tool frame (between the finger pads) behind the fingertips along the approach, m.
  double tool_offset_m = 0.05;
  /// Approach pitched down from the horizontal push direction, rad (0 = level).
  double tilt_rad = 0.6;
  /// Arc length between IK samples along the object's path, m.
  double sample_spacing_m = 0.03;
  /// Consecutive arm configurations may differ by at most this in any joint, rad.
  double max_joint_step_rad = 0.5;
  /// Re-plans after removing an edge before giving up.
  int max_replans = 40;
  /// IK attempts (restarts) for the first sample of a path.
  int first_attempts = 40;
  void validate() const;
};

struct PushArmResult {
  bool feasible = false;
  std::string message;
  int replans = 0;
  CostToCome cost_to_come;            ///< the search the final path came from
  PushPath path;
  std::vector<PathSample> samples;    ///< object and hand poses where the arm was solved
  std::vector<VecX> arm;              ///< arm configuration at each sample
  double time_s = 0.0;
};

/// Hand tool pose (world) that pushes `sample`'s object on its side.
Iso3 pushToolPose(const PushProblem& pb, const PathSample& sample, const PushArmOptions& options);

/// Follows the lattice path to `goal` with the arm, re-planning around edges the arm
/// cannot follow. `ctc` is the unblocked search from o_s (reused when nothing fails).
PushArmResult planPushArm(const TaskContext& ctx, const PushProblem& pb, const CostToCome& ctc,
                          StateId goal, const PushArmOptions& options, Rng& rng);

}  // namespace pgb
