// Meshes for tests: shapes whose exact distances are known in closed form.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/mesh.h"

namespace pgb {
namespace test_meshes {

/// A closed box of full extents `size` centred at the origin, 12 triangles wound outward;
/// the last two are the top face (+z).
inline std::shared_ptr<const TriangleMesh> cube(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  // Faces as quads (a, b, c, d) counter-clockwise seen from outside.
  const std::array<std::array<int, 4>, 6> quads = {{{0, 2, 3, 1},    // -z
                                                    {0, 1, 5, 4},    // -y
                                                    {2, 6, 7, 3},    // +y
                                                    {0, 4, 6, 2},    // -x
                                                    {1, 3, 7, 5},    // +x
                                                    {4, 5, 7, 6}}};  // +z
  std::vector<std::array<int, 3>> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return TriangleMesh::make(std::move(v), std::move(t));
}

}  // namespace test_meshes
}  // namespace pgb
