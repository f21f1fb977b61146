// Push-arm feasibility (paper §V, last paragraph): the pushing planner gives only the
// object's and the hand's paths; the arm must follow the hand. IK along the path, the
// hand behind the pushed face with its fingertips on the face; where IK fails (or the
// arm collides, or jumps), the offending lattice edge is removed and the push re-planned.
#pragma once

#include <cstdint>
#include <vector>

#include "core/option_table.h"
#include "push/cost_to_come.h"
#include "push/push_problem.h"
#include "tasks/context.h"

namespace pgb {

struct PushArmOptions {
  /// Tool frame (between the finger pads) behind the fingertips along the approach, m.
  double tool_offset_m = 0.05;
  /// Approach pitched down from the horizontal push direction, rad (0 = level).
  double tilt_rad = 1.1;
  /// Further tilts tried, in order, where the arm cannot reach the hand pose at tilt_rad.
  std::vector<double> tilt_alternatives_rad = {0.8, 1.4, 0.5};
  /// Arc length between IK samples along the object's path, m.
  double sample_spacing_m = 0.03;
  /// Consecutive arm configurations may differ by at most this in any joint, rad.
  double max_joint_step_rad = 0.5;
  /// IK problems per state, side, arm and tilt from which the arm may start an action: the
  /// first seeded at the arm's home pose, the others at random configurations
  /// (arm_push_planner.h).
  int ik_attempts = 4;
  /// Cell of the reach map over contact positions (restrictToArmReach), m.
  double reach_map_resolution_m = 0.05;
  /// Threads that build the reach map (restrictToArmReach), one heading at a time. The map
  /// does not depend on it.
  int threads = 1;
  /// The fields above but threads (no result depends on it), as the config's `push_arm` map
  /// names them (core/option_table.h).
  static const OptionTable<PushArmOptions>& fields();
  /// Throws InputError ("push_arm.<field>: ...") for a field out of its bounds, or threads < 1.
  void validate() const;
};

struct PushArmResult {
  bool feasible = false;
  std::string message;
  int replans = 0;  ///< removals made while planning this push
  /// Where the hand is put on the object: at the first action, and at every later one it
  /// cannot reach by continuing from the previous (another arm, tilt or side, or a joint
  /// jump). Between two placements the arm's configuration changes continuously.
  int placements = 0;
  /// ... of them where the pushed side does not change (the hand lets go and comes back).
  int same_side_placements = 0;
  PushPath path;
  std::vector<PathSample> samples;  ///< object and hand poses where the arm was solved
  std::vector<VecX> arm;            ///< arm configuration at each sample
  std::vector<int> arm_index;       ///< which of TaskContext::pushArms() pushes at each sample
  double time_s = 0.0;
};

/// Hand tool pose (world) with the fingertips at `contact` (world), pushing along the
/// horizontal unit direction d.
Iso3 pushToolPoseAt(const Vec3& contact, const Vec3& d, const PushArmOptions& options);
/// Hand tool pose (world) that pushes `sample`'s object on its side: the fingertips on
/// the middle of the face opposite to the motion, at mid height.
Iso3 pushToolPose(const PushProblem& pb, const PathSample& sample, const PushArmOptions& options);

/// An upper bound of the distance of the tip link's origin from the first joint's origin
/// (which no joint moves) over every configuration: the sum of the distances between
/// successive joint origins and from the last one to the tip, constant for revolute joints
/// (their axes pass through their origins), measured at q. Infinity when a joint is
/// prismatic. A target farther away cannot be reached.
double armReachBound(const RobotModel& model, const VecX& q);

/// Restricts the lattice to the sides the arm can push (PushProblem::setSideMask): the
/// hand pose of every (state, side) is looked up in a reach map of the tool over contact
/// positions (cells of `resolution_m`) and the lattice's push directions, built by IK
/// once and cached for the same robot, support height and options. Each heading is built
/// from its own generator (seeded by the map's key and the heading), on up to
/// options.threads threads: the map is the same for any thread count. Kinematic reach only:
/// collisions are checked while following the path. Returns the time spent obtaining the
/// reach map (building it, or waiting for another thread to build it; ~0 when cached), s.
double restrictToArmReach(const TaskContext& ctx, PushProblem& pb, const PushArmOptions& options,
                          double resolution_m = 0.05);

/// The reach map restrictToArmReach() looks up, built afresh (not cached): per contact cell
/// (row-major, resolution_m), bit k set when some arm reaches the hand pose pushing along
/// the lattice's heading k. For checks of the map itself.
std::vector<std::uint64_t> buildReachMapBits(const TaskContext& ctx, const PushProblem& pb,
                                             const PushArmOptions& options,
                                             double resolution_m = 0.05);

/// The least-cost push to `goal` that the arm follows, re-planning around the actions it
/// cannot follow (ArmPushPlanner, arm_push_planner.h, on its own). `ctc` is the unblocked
/// search from o_s.
PushArmResult planPushArm(const TaskContext& ctx, const PushProblem& pb, const CostToCome& ctc,
                          StateId goal, const PushArmOptions& options, std::uint64_t seed);

}  // namespace pgb
