// The start-constraint surface computed from the robot (paper §VI-A: "reachable poses of
// the book which lie on edges of the table"): along every side a scene names
// (ComputedSurfaceSpec), the object is placed every step_m, overhanging the side, spine
// outward, and kept where the transport hand has a collision-free IK solution within the
// joint limits holding it there; consecutive kept samples are merged into one edge piece.
//
// A sample whose tip pose lies beyond the arm's reach bound (armReachBound) is not
// graspable without IK. Sample k of side s is solved first from the previous sample's solution
// (when that one was kept), then from home, then from random restarts drawn from its own generator,
// deriveSeed(goal_seed, "surface/<scene>/<side>/<k>"), so the result is one function of the
// scene and the seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace pgb {

class TaskContext;

struct SideSample {
  int side = 0;       ///< index into ComputedSurfaceSpec::sides
  double free = 0.0;  ///< the object's centre along the side (its frame's x), m
  bool graspable = false;
  VecX q;  ///< the grasp found (when graspable)
  /// When not graspable: the colliding pairs of the IK solutions found (GoalSolution::blocking);
  /// empty when there was none within the joint limits (or the pose is beyond the arm's reach).
  std::vector<std::string> blocking;
};

struct ComputedSurface {
  std::vector<ConstraintSurface> pieces;  ///< named <side>_<n>, n counting along the side
  std::vector<SideSample> samples;        ///< every sample, side by side, along each
  double length_m = 0.0;                  ///< the pieces' summed length (step_m per sample)
  int sides_used = 0;                     ///< sides with at least one piece
  std::vector<int> piece_side;            ///< each piece's side (SideSample::side)
  double step_m = 0.01;
  /// The sample of `piece` at its free coordinate `free` (nearest, within step_m / 2);
  /// nullptr when there is none.
  const SideSample* sampleAt(size_t piece, double free) const;
};

/// Samples spec's sides with the transport hand of ctx (its model, checker and IK options);
/// ctx's own constraint is not read.
ComputedSurface computeGraspableSurface(const TaskContext& ctx, const ComputedSurfaceSpec& spec,
                                        std::uint64_t seed);

/// The length of a piece as computeGraspableSurface counts it: step_m per sample.
double pieceLength(const ConstraintSurface& piece, double step_m);

}  // namespace pgb
