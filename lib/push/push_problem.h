// PushProblem: the immutable pushing lattice of one scene — state grid over the support,
// obstacle occupancy of the layer above it, primitives and their swept cells — and the
// edge validity test shared by the search and the tests.
#pragma once

#include <array>
#include <vector>

#include "core/geometry.h"
#include "push/lattice.h"
#include "push/occupancy.h"
#include "push/push_model.h"
#include "push/push_options.h"
#include "push/swept_region.h"
#include "scene/scene.h"

namespace pgb {

/// Lattice state index: (iy * nx + ix) * K + k, so the headings of one cell are adjacent.
using StateId = int;

class PushProblem {
 public:
  /// Builds everything from plain data; validates the options (throws InputError) and
  /// the object and support sizes.
  PushProblem(const PushOptions& options, const Vec3& object_size, int symmetry, const Pose2& start,
              const SupportSpec& support, const std::vector<CollisionObject>& world);

  const PushOptions& options() const { return options_; }
  const Lattice& lattice() const { return lattice_; }
  const GridFrame& states() const { return states_; }
  const OccupancyGrid& obstacles() const { return obstacles_; }
  const Vec3& objectSize() const { return object_size_; }
  const SupportSpec& support() const { return support_; }
  int symmetry() const { return symmetry_; }
  const Pose2& start() const { return start_; }
  /// Radius of side s (turningRadius of push_model.h), m.
  double radius(int side) const { return lattice_.radius(side); }

  int numHeadings() const { return lattice_.numHeadings(); }
  int numStates() const { return states_.nx * states_.ny * numHeadings(); }
  StateId state(int ix, int iy, int k) const {
    return (iy * states_.nx + ix) * numHeadings() + lattice_.wrap(k);
  }
  void coords(StateId s, int& ix, int& iy, int& k) const;
  Pose2 pose(StateId s) const;
  /// Nearest lattice state to a pose; -1 when the position is off the state grid.
  StateId nearestState(const Pose2& p) const;
  /// The start state(s): the snapped start and its symmetric headings (or -1 entries).
  std::vector<StateId> startStates() const;

  /// True when pushing on `side` with primitive p from s is allowed (side enabled, centre
  /// of mass supported along the path, no swept cell occupied); *to receives the end.
  bool edgeValid(StateId s, int side, PrimitiveKind p, StateId* to) const;
  /// The two halves of edgeValid, for the search: the cheap end-state lookup (-1 when the
  /// side is disabled or the end is off the grid) and the swept-cell and support test.
  StateId edgeTarget(int ix, int iy, int k, int side, PrimitiveKind p) const;
  bool edgeClear(int ix, int iy, int k, int side, PrimitiveKind p) const;
  /// Per (object heading, side, primitive): what the search needs without recomputing
  /// headings (end cell offset, end heading, length); side disabled = length < 0.
  struct EdgeInfo {
    int di, dj, k_to;
    double length_m;
  };
  const EdgeInfo& edgeInfo(int k, int side, PrimitiveKind p) const {
    return edges_[(k * kNumPushSides + side) * kNumPrimitives + static_cast<int>(p)];
  }
  const SweptRegion& swept(int k, int side, PrimitiveKind p) const {
    return swept_[(lattice_.wrap(k) * kNumPushSides + side) * kNumPrimitives + static_cast<int>(p)];
  }
  /// Restricts the pushed sides per state: bit s of mask[state] allows side s (e.g. where
  /// the arm can reach the hand pose). Empty: every side allowed. Size numStates().
  void setSideMask(std::vector<std::uint8_t> mask);
  bool sideAllowed(StateId s, int side) const {
    return side_mask_.empty() || ((side_mask_[static_cast<std::size_t>(s)] >> side) & 1);
  }
  /// Bytes held by this problem's arrays (for memory reports).
  std::size_t bytes() const;

 private:
  PushOptions options_;
  Vec3 object_size_;
  int symmetry_;
  Pose2 start_;
  SupportSpec support_;
  Lattice lattice_;
  GridFrame states_;
  OccupancyGrid obstacles_;
  int border_ = 0;  ///< occupancy cell (ix + border, iy + border) is state cell (ix, iy)
  std::vector<SweptRegion> swept_;
  std::vector<EdgeInfo> edges_;
  std::vector<std::uint8_t> side_mask_;
};

/// The problem of a scene: object size, symmetry and start pose, the support's top face,
/// and the world's collision objects (the support itself excluded) as obstacles.
PushProblem fromScene(const Scene& scene, const PushOptions& options);

}  // namespace pgb
