// Triangle meshes of the world (MoveIt's shape_msgs/Mesh): the geometry, whether it bounds a
// solid, and the exact signed distance the distance field and the occupancy grids sample.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pgb {

/// A mesh that is not closed is a shell this thick about its triangles (m): its signed
/// distance is the distance to the nearest triangle less half of it. The exact checker (FCL)
/// sees the triangles themselves.
inline constexpr double kOpenMeshThickness = 0.01;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< in the shape's frame, scale applied, m
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, each in range
  /// Every edge is shared by exactly two triangles: the mesh bounds a solid, and a point
  /// inside it (winding number of magnitude above 1/2) has a negative signed distance.
  bool closed = false;
  Eigen::AlignedBox3d box;  ///< of the vertices, in the shape's frame

  /// Checks the indices (InvalidMesh on one out of range or a triangle with a repeated
  /// vertex) and the coordinates (finite), then computes `closed` and `box`. Needs at least
  /// one triangle.
  static std::shared_ptr<const TriangleMesh> make(std::vector<Eigen::Vector3d> vertices,
                                                  std::vector<std::array<int, 3>> triangles);
};

/// What make() refuses, with the triangle or vertex index in the message.
struct InvalidMesh : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Distance from p (shape frame) to the nearest triangle.
double unsignedDistance(const TriangleMesh& m, const Eigen::Vector3d& p);

/// The generalised winding number of the mesh about p (shape frame): the sum of the triangles'
/// signed solid angles over 4 pi (Van Oosterom and Strackee). For a closed mesh it is +-1
/// inside (the sign is the orientation's) and 0 outside, up to rounding; p on a triangle is
/// undefined.
double windingNumber(const TriangleMesh& m, const Eigen::Vector3d& p);

/// p (shape frame) is inside the solid a closed mesh bounds; false for an open mesh.
bool insideMesh(const TriangleMesh& m, const Eigen::Vector3d& p);

/// Signed distance from p (shape frame): closed, minus the distance inside and plus it
/// outside; open, the distance less kOpenMeshThickness / 2.
double meshSignedDistance(const TriangleMesh& m, const Eigen::Vector3d& p);

}  // namespace pgb
