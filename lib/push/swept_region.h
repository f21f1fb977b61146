// Cells swept by the object (and the hand) along one primitive, precomputed per
// (object heading, side, primitive) as offsets from the start cell, SBPL-style.
//
// Conservative: a cell is swept when its centre lies within tol of the object's (or
// hand's) rectangle at some path sample, tol = half the cell diagonal plus the largest
// displacement of any rectangle point between two samples. Any point the bodies cover
// then lies in a swept cell, and occupied cells (occupancy.h) cover every obstacle point,
// so "no swept cell occupied" implies no contact.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "push/lattice.h"

namespace pgb {

/// Cells [x0, x1] of row dy, relative to the start cell.
struct RowInterval {
  std::int16_t dy, x0, x1;
};

struct SweptRegion {
  std::vector<RowInterval> rows;
  /// Largest distance from the start cell centre to a swept cell centre, m: a start cell
  /// with more clearance than this cannot collide (fast accept).
  double reach_m = 0.0;
  /// A tighter fast accept: every swept cell lies within radius_m of one of these cell
  /// offsets (start, middle and end of the centre's path).
  struct Disc {
    int dx, dy;
    double radius_m;
  };
  std::vector<Disc> discs;
  /// A fast reject: every cell within reject_below_m of cell (dx, dy) is swept, so an
  /// obstacle cell that near (clearance below it) collides. Largest first.
  struct Probe {
    int dx, dy;
    double reject_below_m;
  };
  std::vector<Probe> probes;
  /// The rows' cells outside every probe's disc (the part still to test when no probe
  /// rejects), farthest from the start cell first.
  std::vector<RowInterval> residual;
  /// Bounding box of the centre-of-mass path relative to the start cell centre, m.
  double com_min_x = 0, com_max_x = 0, com_min_y = 0, com_max_y = 0;
  int numCells() const;
};

/// std::hypot(a, b) of integer cell offsets, each pair computed once (the same call, so
/// the same value) and then looked up: the swept-cell construction needs it per cell.
class CellDistances {
 public:
  CellDistances();
  double operator()(int a, int b);
  /// Every offset (a, b, a^2 + b^2) with a^2 + b^2 <= 40^2, by increasing a^2 + b^2.
  const std::vector<std::array<int, 3>>& sortedOffsets();

 private:
  static constexpr int kHalf = 128;
  std::vector<double> table_;  ///< -1 where not yet computed
  std::vector<std::array<int, 3>> offsets_;
};

/// Bodies swept along a primitive: the object box (full extents object_size.xy) at
/// heading motion - side pi/2 and, when hand_size has positive entries, the hand box
/// behind the pushed face (hand_size = depth along the push, width across).
SweptRegion sweepPrimitive(const Primitive& prim, double turning_radius_m, int side,
                           const Vec3& object_size, const Eigen::Vector2d& hand_size,
                           double resolution_m);
/// As above, sharing `cell_distance` across calls (e.g. all primitives of a lattice).
SweptRegion sweepPrimitive(const Primitive& prim, double turning_radius_m, int side,
                           const Vec3& object_size, const Eigen::Vector2d& hand_size,
                           double resolution_m, CellDistances& cell_distance);

}  // namespace pgb
