#include "push/occupancy.h"

#include <algorithm>
#include <cmath>

#include "core/mesh.h"
#include "push/distance_transform.h"

namespace pgb {

namespace {

// A mesh's cells: as for a primitive, a cell is occupied when the shape's signed distance at a
// slab centre of it is at most `tol`. Near the surface that is a triangle within tol (+ half
// the shell of an open mesh), found triangle by triangle over the cells of its box; inside a
// closed mesh it is the centres between an odd and an even crossing of their row along x.
void rasterizeMesh(const Shape& s, double z_lo, double dz, int nz, double tol,
                   const GridFrame& frame, OccupancyGrid& g) {
  const TriangleMesh& m = *s.mesh;
  const double h = frame.resolution_m;
  std::vector<Vec3> v;
  v.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) v.push_back(s.pose * p);
  const double reach = tol + (m.closed ? 0.0 : 0.5 * kOpenMeshThickness);
  const double z_hi = z_lo + nz * dz;
  for (const auto& tri : m.triangles) {
    const Vec3& a = v[static_cast<std::size_t>(tri[0])];
    const Vec3& b = v[static_cast<std::size_t>(tri[1])];
    const Vec3& c = v[static_cast<std::size_t>(tri[2])];
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c).array() - reach;
    const Vec3 hi = a.cwiseMax(b).cwiseMax(c).array() + reach;
    if (lo.z() > z_hi || hi.z() < z_lo) continue;
    const int i0 = std::max(0, static_cast<int>(std::floor((lo.x() - frame.origin_x) / h)));
    const int i1 =
        std::min(frame.nx - 1, static_cast<int>(std::ceil((hi.x() - frame.origin_x) / h)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - frame.origin_y) / h)));
    const int j1 =
        std::min(frame.ny - 1, static_cast<int>(std::ceil((hi.y() - frame.origin_y) / h)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        std::uint8_t& cell = g.occupied[frame.index(i, j)];
        if (cell) continue;
        const double x = frame.origin_x + i * h, y = frame.origin_y + j * h;
        for (int k = 0; k < nz && !cell; ++k) {
          const Vec3 p(x, y, z_lo + (k + 0.5) * dz);
          if ((closestPointOnTriangle(p, a, b, c) - p).norm() <= reach) cell = 1;
        }
      }
  }
  if (!m.closed) return;
  Eigen::AlignedBox3d box;
  for (const Vec3& p : v) box.extend(p);
  std::vector<double> xs;
  for (int k = 0; k < nz; ++k) {
    const double z = z_lo + (k + 0.5) * dz + 2.71e-9;
    if (z < box.min().z() || z > box.max().z()) continue;
    for (int j = 0; j < frame.ny; ++j) {
      const double y = frame.origin_y + j * h + 1.37e-9;
      if (y < box.min().y() || y > box.max().y()) continue;
      xs.clear();
      for (const auto& tri : m.triangles) {
        const Vec3& a = v[static_cast<std::size_t>(tri[0])];
        const Vec3& b = v[static_cast<std::size_t>(tri[1])];
        const Vec3& c = v[static_cast<std::size_t>(tri[2])];
        const double v0y = b.y() - a.y(), v0z = b.z() - a.z();
        const double v1y = c.y() - a.y(), v1z = c.z() - a.z();
        const double v2y = y - a.y(), v2z = z - a.z();
        const double d = v0y * v1z - v1y * v0z;
        if (d == 0.0) continue;
        const double wb = (v2y * v1z - v1y * v2z) / d, wc = (v0y * v2z - v2y * v0z) / d;
        if (wb < 0.0 || wc < 0.0 || wb + wc > 1.0) continue;
        xs.push_back((1.0 - wb - wc) * a.x() + wb * b.x() + wc * c.x());
      }
      std::sort(xs.begin(), xs.end());
      for (int i = 0; i < frame.nx; ++i) {
        const double x = frame.origin_x + i * h;
        const auto left = std::lower_bound(xs.begin(), xs.end(), x) - xs.begin();
        const bool inside =
            xs.size() % 2 == 0 ? left % 2 == 1 : insideMesh(m, s.pose.inverse() * Vec3(x, y, z));
        if (inside) g.occupied[frame.index(i, j)] = 1;
      }
    }
  }
}

}  // namespace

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
      if (s.type == Shape::Type::Mesh) {
        rasterizeMesh(s, z_lo, dz, nz, tol, frame, g);
        continue;
      }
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
