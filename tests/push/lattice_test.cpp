#include "push/lattice.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pgb {
namespace {

TEST(Lattice, SixteenHeadingsAreTheSmallIntegerVectors) {
  const auto v = latticeHeadingVectors(16);
  ASSERT_EQ(v.size(), 16u);
  const int expect[4][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[i], Eigen::Vector2i(expect[i][0], expect[i][1]));
  for (int k = 0; k < 16; ++k)  // closed under 90-degree rotation
    EXPECT_EQ(v[(k + 4) % 16], Eigen::Vector2i(-v[k].y(), v[k].x()));
  for (int K : {24, 32}) {
    const auto w = latticeHeadingVectors(K);
    ASSERT_EQ(static_cast<int>(w.size()), K);
    for (int k = 1; k < K; ++k)
      EXPECT_GT(std::atan2(w[k].y(), w[k].x()) + (k >= K / 2 + 1 ? 2 * M_PI : 0.0),
                std::atan2(w[k - 1].y(), w[k - 1].x()) + (k - 1 >= K / 2 + 1 ? 2 * M_PI : 0.0));
  }
}

TEST(Lattice, PrimitivesEndOnCellsWithExactLengths) {
  const double h = 0.01;
  const Lattice L(h, 16, {0.40, 0.2425}, 0.0025);
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 16; ++k)
      for (int p = 0; p < kNumPrimitives; ++p) {
        const Primitive& pr = L.primitive(k, side, static_cast<PrimitiveKind>(p));
        const Eigen::Vector3d& a = pr.samples.front();
        const Eigen::Vector3d& b = pr.samples.back();
        EXPECT_NEAR(a.head<2>().norm(), 0.0, 1e-12);
        EXPECT_NEAR(b.x(), pr.di * h, 1e-12);
        EXPECT_NEAR(b.y(), pr.dj * h, 1e-12);
        const int m = L.motionHeading(k, side);
        EXPECT_NEAR(std::remainder(a.z() - L.angle(m), 2 * M_PI), 0.0, 1e-12);
        EXPECT_NEAR(std::remainder(b.z() - L.angle(m + pr.dk), 2 * M_PI), 0.0, 1e-12);
        // Polyline through the samples: length and curvature bound (chords are shorter
        // than arcs by a relative (d theta)^2 / 24, hence the tolerance).
        double len = 0.0;
        for (std::size_t i = 1; i < pr.samples.size(); ++i) {
          const Eigen::Vector3d d = pr.samples[i] - pr.samples[i - 1];
          const double ds = d.head<2>().norm();
          len += ds;
          const double dth = std::abs(std::remainder(d.z(), 2 * M_PI));
          EXPECT_LE(dth, ds / L.radius(side) * (1 + 1e-4) + 1e-12);
        }
        EXPECT_NEAR(len, pr.length_m, 1e-4);
        EXPECT_GE(pr.length_m + 1e-12, h * std::hypot(pr.di, pr.dj));
      }
}

TEST(Lattice, RightTurnIsTheReversedLeftTurnOfTheOppositeSide) {
  const Lattice L(0.01, 16, {0.40, 0.30}, 0.0025);
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 16; ++k) {
      const Primitive& l = L.primitive(k, side, PrimitiveKind::Left);
      // From the end state, pushing on the opposite side with a right turn retraces it.
      const Primitive& r = L.primitive(k + 1, (side + 2) % 4, PrimitiveKind::Right);
      EXPECT_EQ(r.di, -l.di);
      EXPECT_EQ(r.dj, -l.dj);
      EXPECT_EQ(r.length_m, l.length_m);
      ASSERT_EQ(r.samples.size(), l.samples.size());
    }
}

}  // namespace
}  // namespace pgb
