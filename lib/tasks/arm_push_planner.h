// The least-cost push that the push arm(s) can follow (paper §V, last paragraph, run to
// exhaustion): the lattice's path is followed action by action; an action the arm cannot
// follow is removed and the push re-planned, until the path is followed or none is left.
//
// Whether the arm can follow an action is a property of that action alone, so that one
// removal is right for every goal and every order of the questions:
// - the hand may leave the object and come back between two actions (the pushed object
//   stays where it is when the hand lets go: quasi-static pushing), so an action is followed
//   from any arm configuration that puts the hand at its start;
// - those configurations come from a fixed sequence of IK problems per (state, side, arm,
//   tilt): seeded at the arm's home pose first, then at random configurations drawn from
//   generators of their own (deriveSeed(seed, "push_ik/<state>/<side>/<arm>/<tilt>/<n>"));
// - from each collision-free solution in that order, the arm tracks the action's samples
//   (the primitive's own, IK seeded at the previous sample, joint steps bounded,
//   collision-free); the first that reaches the end is the action's arm path. Where none
//   does, the solutions at the neighbouring states (4 neighbours, same heading and side),
//   continued to this one, are tried, and then tracks backwards from the solutions at the
//   action's end.
// The verdict of an action therefore depends on the geometry, the options and the seed, not
// on which goals were asked for before, in which order, or on how many threads ask.
//
// plan() runs the lazy search for all its goals together (one lattice search per round of
// removals, every goal asked again in each round), starting from the removals kept by
// earlier calls; it keeps its own when asked to. The paths returned therefore depend only on
// the kept removals and the goals, not on what else was asked. The arm's configurations along a
// followed push continue from one action to the next where they can, and the hand is placed afresh
// where they cannot.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "tasks/push_arm.h"

namespace pgb {

/// One lattice action as the arm follows it.
struct ActionVerdict {
  PathSegment segment;  ///< the action
  bool ok = false;
  int arm = -1;                     ///< which of TaskContext::pushArms() pushes
  int tilt = -1;                    ///< which tilt (tilt_rad, then tilt_alternatives_rad)
  std::vector<PathSample> samples;  ///< along the action, both ends included
  std::vector<PathSample> dense;    ///< the primitive's own samples, which the arm tracks
  std::vector<std::uint8_t> kept;   ///< per dense sample: one of `samples`
  std::vector<VecX> q;              ///< the arm's configuration at each sample (when ok)
  bool start_unreachable = false;   ///< no collision-free IK solution at the action's start
  std::string why;                  ///< the failure, for messages
};

class ArmPushPlanner {
 public:
  /// `unblocked`: the search from o_s with nothing removed (Reconfiguration::costToCome()).
  /// The problem, the context and the search must outlive the planner.
  ArmPushPlanner(const TaskContext& ctx, const PushProblem& pb, const CostToCome& unblocked,
                 const PushArmOptions& options, std::uint64_t seed);

  /// The followed push to each goal (same order); keep: later calls start from this call's
  /// removals. Thread-safe: calls are serialised.
  std::vector<PushArmResult> plan(const std::vector<StateId>& goals, bool keep = false);
  PushArmResult plan(StateId goal, bool keep = false);

  /// The verdict of the action of `segment` (memoised). Not thread-safe; plan() is.
  const ActionVerdict& action(const PathSegment& segment);

  /// The lattice search with the kept removals (the unblocked one before any).
  const CostToCome& costToCome() const { return searched_ ? blocked_ctc_ : unblocked_; }
  const BlockedEdges& removed() const { return removed_; }
  int searches() const { return searches_; }
  int actionsChecked() const { return static_cast<int>(actions_.size()); }
  /// Every action checked so far, by edgeKey.
  const std::map<std::int64_t, ActionVerdict>& actions() const { return actions_; }
  const PushArmOptions& options() const { return options_; }

 private:
  struct Candidate {
    bool valid = false;  ///< collision-free IK solution found
    int arm = 0, tilt = 0;
    VecX q;
  };
  Iso3 toolPose(const PathSample& s, int tilt) const;
  Candidate solveAt(StateId state, int side, int arm, int tilt, const VecX& seed, Rng& rng);
  const Candidate& candidate(StateId state, int side, int index);
  const std::vector<Candidate>& neighbourCandidates(StateId state, int side);
  PushArmResult follow(const PushPath& path);
  bool track(int arm, int tilt, const VecX& q0, const std::vector<PathSample>& samples,
             const std::vector<std::uint8_t>& kept, std::vector<VecX>& out, std::string* why);

  const TaskContext& ctx_;
  const PushProblem& pb_;
  const CostToCome& unblocked_;
  PushArmOptions options_;
  std::uint64_t seed_;
  std::vector<double> tilts_;
  IkOptions ik_;  ///< the context's IK, no restarts, roll about the approach free
  int candidates_per_node_ = 0;
  std::vector<KinematicsData> data_;  ///< per push arm
  std::map<std::pair<StateId, int>, std::vector<Candidate>> nodes_;
  std::map<std::pair<StateId, int>, std::vector<Candidate>> neighbours_;
  std::map<std::int64_t, ActionVerdict> actions_;
  BlockedEdges removed_;
  CostToCome blocked_ctc_;
  bool searched_ = false;
  int searches_ = 0;
  std::mutex mutex_;
};

}  // namespace pgb
