// The start-constraint surface computed from the robot (paper §VI-A: "reachable poses of
// the book which lie on edges of the table"): along every side a scene names
// (ComputedSurfaceSpec), the object is placed every step_m, overhanging the side, spine
// outward, and kept where the transport hand has an IK solution within the joint limits
// holding it there that passes the surface kind's check; consecutive kept samples are merged
// into one edge piece. SurfaceKind::Graspable asks the whole robot and the held object to be
// free of collision (TaskContext::checker()); SurfaceKind::Reachable, the paper's, asks the
// same but for the held object's overlap with the world's bodies (TaskContext::reachChecker()),
// and records, per kept sample, the bodies the object overlaps there (its occupied stretches).
//
// A sample whose tip pose lies beyond the arm's reach bound (armReachBound) is not
// kept without IK. Sample k of side s is solved first from the previous sample's solution
// (when that one was kept), then from home, then from random restarts drawn from its own generator,
// deriveSeed(goal_seed, "surface/<scene>/<side>/<k>"), so the result is one function of the
// scene, the kind and the seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace pgb {

class TaskContext;

struct SideSample {
  int side = 0;             ///< index into ComputedSurfaceSpec::sides
  double free = 0.0;        ///< the object's centre along the side (its frame's x), m
  bool on_surface = false;  ///< kept: a grasp passing the surface kind's check
  VecX q;                   ///< the grasp found (when on_surface)
  /// When not on the surface: the colliding pairs of the IK solutions found
  /// (GoalSolution::blocking); empty when there was none within the joint limits (or the
  /// pose is beyond the arm's reach).
  std::vector<std::string> blocking;
  /// On a reachable surface, when on it: the world bodies the held object overlaps at q, in
  /// the world's order (empty: the pose is graspable as well).
  std::vector<std::string> occupied_by;
  /// On the surface and free of every collision, the held object's included.
  bool graspable() const { return on_surface && occupied_by.empty(); }
};

/// A stretch of a piece where an obstacle occupies the surface (a reachable surface's): the
/// samples from free_min to free_max (the piece frame's x) and the bodies met there.
struct OccupiedStretch {
  size_t piece = 0;
  double free_min = 0.0, free_max = 0.0;
  std::vector<std::string> bodies;
};

struct ComputedSurface {
  std::vector<ConstraintSurface> pieces;  ///< named <side>_<n>, n counting along the side
  std::vector<SideSample> samples;        ///< every sample, side by side, along each
  double length_m = 0.0;                  ///< the pieces' summed length (step_m per sample)
  int sides_used = 0;                     ///< sides with at least one piece
  std::vector<int> piece_side;            ///< each piece's side (SideSample::side)
  double step_m = 0.01;
  SurfaceKind kind = SurfaceKind::Graspable;
  /// The sample of `piece` at its free coordinate `free` (nearest, within step_m / 2);
  /// nullptr when there is none.
  const SideSample* sampleAt(size_t piece, double free) const;
  /// The occupied stretches, piece by piece along each (a run of consecutive samples that
  /// overlap the same bodies is one stretch); none on a graspable surface.
  std::vector<OccupiedStretch> occupied() const;
};

/// Samples spec's sides with the transport hand of ctx (its model, checkers and IK options)
/// for a surface of the given kind (a reachable one needs ctx.reachChecker()); ctx's own
/// constraint is not read.
ComputedSurface computeSurface(const TaskContext& ctx, const ComputedSurfaceSpec& spec,
                               SurfaceKind kind, std::uint64_t seed);

/// The length of a piece as computeGraspableSurface counts it: step_m per sample.
double pieceLength(const ConstraintSurface& piece, double step_m);

}  // namespace pgb
