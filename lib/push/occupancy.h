// 2-D occupancy of the layer just above the support: the footprints of the world's
// obstacles (every collision object but the support) that meet the slab
// [z_lo, z_hi], rasterised conservatively onto a grid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

/// Axis-aligned grid: cell (i, j) has its centre at origin + (i, j) * resolution.
struct GridFrame {
  double origin_x = 0.0, origin_y = 0.0;  ///< centre of cell (0, 0), m
  double resolution_m = 0.01;
  int nx = 0, ny = 0;
  int index(int i, int j) const { return j * nx + i; }
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
};

struct OccupancyGrid {
  GridFrame frame;
  std::vector<std::uint8_t> occupied;  ///< 1 where a cell may hold an obstacle
  /// Number of consecutive free cells starting at a cell and going +x (row-run test).
  std::vector<std::uint16_t> free_run;
  /// Distance from each cell centre to the nearest occupied cell centre, m.
  std::vector<float> clearance_m;
  int numOccupied() const;
};

/// A cell is occupied when any point of its column within [z_lo, z_hi] may lie inside an
/// obstacle: shapes are tested at z samples with a tolerance covering the cell and the
/// gap between samples, so the grid over-approximates the true footprint.
OccupancyGrid rasterizeObstacles(const std::vector<CollisionObject>& world,
                                 const std::string& support_id, double z_lo, double z_hi,
                                 const GridFrame& frame);

/// Recomputes free_run and clearance_m from occupied.
void updateDerived(OccupancyGrid& g);

}  // namespace pgb
