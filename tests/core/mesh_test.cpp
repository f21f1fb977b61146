#include "core/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/meshes.h"
#include "core/geometry.h"

namespace pgb {
namespace {

TEST(TriangleMesh, TheClosestPointOfATriangleIsNoFartherThanAnyPointOfADenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p = 2.0 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 q = closestPointOnTriangle(p, a, b, c);
    // q is on the triangle: its barycentric coordinates are non-negative and sum to 1.
    const Vec3 n = (b - a).cross(c - a);
    EXPECT_NEAR(n.normalized().dot(q - a), 0.0, 1e-9);
    const double d = (q - p).norm();
    double sampled = kInf;
    const int k = 60;
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const double s = static_cast<double>(i) / k, t = static_cast<double>(j) / k;
        sampled = std::min(sampled, (a + s * (b - a) + t * (c - a) - p).norm());
      }
    EXPECT_LE(d, sampled + 1e-12);
    // ... and the sampling comes within its spacing of it.
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / k;
    EXPECT_GE(d, sampled - spacing);
  }
}

TEST(TriangleMesh, ACubeMeshHasTheBoxsSignedDistanceAndWindingNumber) {
  const Vec3 size(0.3, 0.2, 0.1);
  const auto cube = test_meshes::cube(size);
  ASSERT_TRUE(cube->closed);
  const Shape box = Shape::box(size);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const double expected = signedDistance(box, p);
    EXPECT_NEAR(meshSignedDistance(*cube, p), expected, 1e-12) << p.transpose();
    const double w = windingNumber(*cube, p);
    if (expected < 0) {
      ++inside;
      EXPECT_NEAR(std::abs(w), 1.0, 1e-9);
    } else if (expected > 1e-9) {
      EXPECT_NEAR(w, 0.0, 1e-9);
    }
  }
  EXPECT_GT(inside, 10);  // the sampling reaches the inside
}

TEST(TriangleMesh, AnOpenMeshIsAShellOfTheDocumentedThickness) {
  const Vec3 size(0.3, 0.2, 0.1);
  const auto closed = test_meshes::cube(size);
  std::vector<std::array<int, 3>> open(closed->triangles.begin(), closed->triangles.end() - 2);
  const auto shell = TriangleMesh::make(closed->vertices, open);
  EXPECT_FALSE(shell->closed);
  // At the centre the nearest triangle is 0.05 m away (the bottom and, here, the top's
  // neighbours are farther): the shell's distance is that less half its thickness, positive.
  const double d = meshSignedDistance(*shell, Vec3::Zero());
  EXPECT_NEAR(d, 0.05 - 0.5 * kOpenMeshThickness, 1e-12);
  EXPECT_FALSE(insideMesh(*shell, Vec3::Zero()));
}

TEST(TriangleMesh, MakeRefusesWhatIsNotAMesh) {
  const std::vector<Vec3> v = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_THROW(TriangleMesh::make(v, {}), InvalidMesh);
  EXPECT_THROW(TriangleMesh::make(v, {{0, 1, 3}}), InvalidMesh);
  EXPECT_THROW(TriangleMesh::make(v, {{0, 1, -1}}), InvalidMesh);
  EXPECT_THROW(TriangleMesh::make(v, {{0, 1, 1}}), InvalidMesh);
  std::vector<Vec3> bad = v;
  bad[2].z() = std::nan("");
  EXPECT_THROW(TriangleMesh::make(bad, {{0, 1, 2}}), InvalidMesh);
  const auto one = TriangleMesh::make(v, {{0, 1, 2}});
  EXPECT_FALSE(one->closed);
}

}  // namespace
}  // namespace pgb
