#include "push/occupancy.h"

#include <algorithm>
#include <cmath>

#include "push/distance_transform.h"

namespace pgb {

int OccupancyGrid::numOccupied() const {
  return static_cast<int>(std::count(occupied.begin(), occupied.end(), 1));
}

OccupancyGrid rasterizeObstacles(const std::vector<CollisionObject>& world,
                                 const std::string& support_id, double z_lo, double z_hi,
                                 const GridFrame& frame) {
  OccupancyGrid g;
  g.frame = frame;
  g.occupied.assign(static_cast<std::size_t>(frame.nx) * frame.ny, 0);
  const double h = frame.resolution_m;
  const int nz = std::max(1, static_cast<int>(std::ceil((z_hi - z_lo) / h)));
  const double dz = (z_hi - z_lo) / nz;
  // Any point of the sub-box (cell x dz slab piece) is within tol of its centre.
  const double tol = std::sqrt(0.5 * h * h + 0.25 * dz * dz);
  for (const CollisionObject& obj : world) {
    if (obj.id == support_id) continue;
    for (const Shape& s : obj.shapes) {
      const Vec3 c = s.pose.translation();
      const double r = s.boundingRadius() + tol;
      if (c.z() - r > z_hi || c.z() + r < z_lo) continue;
      const int i0 = std::max(0, static_cast<int>(std::floor((c.x() - r - frame.origin_x) / h)));
      const int i1 =
          std::min(frame.nx - 1, static_cast<int>(std::ceil((c.x() + r - frame.origin_x) / h)));
      const int j0 = std::max(0, static_cast<int>(std::floor((c.y() - r - frame.origin_y) / h)));
      const int j1 =
          std::min(frame.ny - 1, static_cast<int>(std::ceil((c.y() + r - frame.origin_y) / h)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          std::uint8_t& cell = g.occupied[frame.index(i, j)];
          if (cell) continue;
          const double x = frame.origin_x + i * h, y = frame.origin_y + j * h;
          for (int k = 0; k < nz && !cell; ++k)
            if (signedDistance(s, Vec3(x, y, z_lo + (k + 0.5) * dz)) <= tol) cell = 1;
        }
    }
  }
  updateDerived(g);
  return g;
}

void updateDerived(OccupancyGrid& g) {
  const int nx = g.frame.nx, ny = g.frame.ny;
  g.free_run.assign(g.occupied.size(), 0);
  for (int j = 0; j < ny; ++j) {
    int run = 0;
    for (int i = nx - 1; i >= 0; --i) {
      run = g.occupied[g.frame.index(i, j)] ? 0 : std::min(run + 1, 65535);
      g.free_run[g.frame.index(i, j)] = static_cast<std::uint16_t>(run);
    }
  }
  const std::vector<double> d2 = squaredDistanceTransform(g.occupied, nx, ny);
  g.clearance_m.resize(d2.size());
  for (std::size_t i = 0; i < d2.size(); ++i)
    g.clearance_m[i] = static_cast<float>(std::min(1e6, std::sqrt(d2[i]) * g.frame.resolution_m));
}

}  // namespace pgb
