// squaredDistanceTransform against a brute force: for every cell, the least squared distance
// to any marked cell, over random masks of several sizes and densities (a local, seeded
// generator), the empty mask and a single marked cell.
#include "push/distance_transform.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace pgb {
namespace {

std::vector<double> bruteForce(const std::vector<std::uint8_t>& mask, int nx, int ny) {
  std::vector<double> out(mask.size(), 1e20);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x)
      for (int v = 0; v < ny; ++v)
        for (int u = 0; u < nx; ++u)
          if (mask[static_cast<size_t>(v * nx + u)]) {
            const double d = double(x - u) * (x - u) + double(y - v) * (y - v);
            double& o = out[static_cast<size_t>(y * nx + x)];
            o = std::min(o, d);
          }
  return out;
}

TEST(DistanceTransform, EqualsTheBruteForceOnRandomMasks) {
  Rng rng(20261223);
  int compared = 0;
  for (const auto& [nx, ny] : {std::pair{1, 1}, {1, 17}, {23, 1}, {7, 5}, {31, 29}, {64, 9}}) {
    for (const double density : {0.0, 0.002, 0.05, 0.3, 0.9}) {
      std::vector<std::uint8_t> mask(static_cast<size_t>(nx * ny));
      for (auto& m : mask) m = rng.uniform() < density ? 1 : 0;
      const std::vector<double> got = squaredDistanceTransform(mask, nx, ny);
      const std::vector<double> want = bruteForce(mask, nx, ny);
      ASSERT_EQ(got.size(), want.size());
      for (size_t i = 0; i < got.size(); ++i) {
        SCOPED_TRACE(std::to_string(nx) + "x" + std::to_string(ny) + " cell " + std::to_string(i));
        if (want[i] >= 1e20) {
          EXPECT_GE(got[i], 1e19);  // an empty mask: "a huge value"
        } else {
          EXPECT_EQ(got[i], want[i]);  // squared distances of cells are integers, exact
        }
      }
      compared += static_cast<int>(got.size());
    }
  }
  EXPECT_GT(compared, 5000);
}

TEST(DistanceTransform, OneMarkedCornerGivesSquaredDistancesToIt) {
  const int nx = 6, ny = 4;
  std::vector<std::uint8_t> mask(nx * ny, 0);
  mask[static_cast<size_t>((ny - 1) * nx + nx - 1)] = 1;
  const std::vector<double> d = squaredDistanceTransform(mask, nx, ny);
  EXPECT_EQ(d[0], 5.0 * 5.0 + 3.0 * 3.0);
  EXPECT_EQ(d[static_cast<size_t>((ny - 1) * nx + nx - 1)], 0.0);
  EXPECT_EQ(d[static_cast<size_t>(1 * nx + 4)], 1.0 + 4.0);
}

}  // namespace
}  // namespace pgb
