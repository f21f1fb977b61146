// PushProblem: the immutable pushing lattice of one scene — state grid over the support,
// obstacle occupancy of the layer above it, primitives and their swept cells — and the
// edge validity test shared by the search and the tests.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "push/lattice.h"
#include "push/occupancy.h"
#include "push/primitive_set.h"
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
  /// the object and support sizes. The primitives and swept cells come from
  /// `primitives` when given (its key must be primitiveKey(object_size, options), else
  /// std::invalid_argument), otherwise from PrimitiveSet::shared.
  PushProblem(const PushOptions& options, const Vec3& object_size, int symmetry, const Pose2& start,
              const SupportSpec& support, const std::vector<CollisionObject>& world,
              std::shared_ptr<const PrimitiveSet> primitives = nullptr);

  const PushOptions& options() const { return options_; }
  const Lattice& lattice() const { return primitives_->lattice(); }
  const std::shared_ptr<const PrimitiveSet>& primitives() const { return primitives_; }
  const GridFrame& states() const { return states_; }
  const OccupancyGrid& obstacles() const { return obstacles_; }
  const Vec3& objectSize() const { return object_size_; }
  const SupportSpec& support() const { return support_; }
  int symmetry() const { return symmetry_; }
  const Pose2& start() const { return start_; }
  /// Radius of side s (turningRadius of push_model.h), m.
  double radius(int side) const { return lattice().radius(side); }

  int numHeadings() const { return lattice().numHeadings(); }
  int numStates() const { return states_.nx * states_.ny * numHeadings(); }
  StateId state(int ix, int iy, int k) const {
    return (iy * states_.nx + ix) * numHeadings() + lattice().wrap(k);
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
    return primitives_->swept(k, side, p);
  }

  /// The search's view of the 12 edges of object heading k (side-major, then primitive):
  /// integer start-cell ranges in which the end is on the grid and the centre of mass
  /// stays supported (empty when the side is disabled), the state offset of the end, and
  /// the obstacle test as offsets into the obstacle grid. Exactly edgeTarget >= 0 &&
  /// edgeClear, with sideAllowed left to the caller.
  struct SearchEdge {
    int ix_lo, ix_hi, iy_lo, iy_hi;
    int dstate;  ///< end state minus start state
    double length_m;
    double reach_thr;  ///< start-cell clearance above this: clear
    std::array<int, 3> disc_off;
    std::array<double, 3> disc_thr;  ///< all three clearances above these: clear
    int probe_begin, probe_end;      ///< into searchProbes()
    int row_begin, row_end;          ///< residual rows, into searchRows()
  };
  struct SearchProbe {
    int off;             ///< obstacle-grid index offset of the probe cell
    float reject_below;  ///< clearance below this: collision
  };
  struct SearchRow {
    int off;  ///< obstacle-grid index offset of the row's first cell
    int len;  ///< cells in the row
  };
  const SearchEdge* searchEdges(int k) const {
    return &search_edges_[static_cast<std::size_t>(k) * kNumPushSides * kNumPrimitives];
  }
  const std::vector<SearchRow>& searchRows() const { return search_rows_; }
  const std::vector<SearchProbe>& searchProbes() const { return search_probes_; }
  /// Obstacle-grid index of state cell (ix, iy).
  int obstacleIndex(int ix, int iy) const {
    return obstacles_.frame.index(ix + border_, iy + border_);
  }
  /// The obstacle part of edgeClear: no swept cell of e occupied, from obstacle cell oc.
  bool obstacleFree(int oc, const SearchEdge& e) const {
    const float* cl = obstacles_.clearance_m.data() + oc;
    if (cl[0] > e.reach_thr) return true;
    if (cl[e.disc_off[0]] > e.disc_thr[0] && cl[e.disc_off[1]] > e.disc_thr[1] &&
        cl[e.disc_off[2]] > e.disc_thr[2])
      return true;
    const SearchProbe* probes = search_probes_.data();
    for (int i = e.probe_begin; i < e.probe_end; ++i)
      if (cl[probes[i].off] < probes[i].reject_below) return false;
    const std::uint16_t* run = obstacles_.free_run.data() + oc;
    const SearchRow* rows = search_rows_.data();
    for (int i = e.row_begin; i < e.row_end; ++i)
      if (run[rows[i].off] < rows[i].len) return false;
    return true;
  }
  /// Restricts the pushed sides per state: bit s of mask[state] allows side s (e.g. where
  /// the arm can reach the hand pose). Empty: every side allowed. Size numStates().
  void setSideMask(std::vector<std::uint8_t> mask);
  bool sideMaskEmpty() const { return side_mask_.empty(); }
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
  std::shared_ptr<const PrimitiveSet> primitives_;
  GridFrame states_;
  OccupancyGrid obstacles_;
  int border_ = 0;  ///< occupancy cell (ix + border, iy + border) is state cell (ix, iy)
  std::vector<EdgeInfo> edges_;
  std::vector<SearchEdge> search_edges_;
  std::vector<SearchRow> search_rows_;
  std::vector<SearchProbe> search_probes_;
  std::vector<std::uint8_t> side_mask_;

  // The constructor's steps.
  /// The state grid over the support, shrunk by the support margin.
  void sizeStates();
  /// edges_: every heading's, side's and primitive's edge (length -1 for a side not pushed).
  void buildEdges();
  /// The search's edge of (k, side, kind), its probes and rows appended to search_probes_
  /// and search_rows_; occ_nx the obstacle grid's width.
  SearchEdge searchEdge(int k, int side, PrimitiveKind kind, int occ_nx);
};

/// The problem of a scene: object size, symmetry and start pose, the support's top face,
/// and the world's collision objects (the support itself excluded) as obstacles.
/// With `primitives` null, the set comes from PrimitiveSet::shared.
PushProblem fromScene(const Scene& scene, const PushOptions& options,
                      std::shared_ptr<const PrimitiveSet> primitives = nullptr);

}  // namespace pgb
