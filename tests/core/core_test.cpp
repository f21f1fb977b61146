#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/geometry.h"
#include "core/rng.h"

namespace pgb {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs |= (x != c.uniform());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformMomentsMatchTheory) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean is sqrt(1/12/n) ~ 6.5e-4; allow 5 sigma.
  EXPECT_NEAR(mean, 0.5, 3.3e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 2e-3);
}

TEST(Rng, NormalMomentsMatchTheory) {
  Rng r(9);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.012);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
}

TEST(Rng, BelowIsInRangeAndCoversIt) {
  Rng r(3);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 5000; ++i) {
    const auto k = r.below(5);
    ASSERT_LT(k, 5u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_GT(c, 800);
}

TEST(Rng, DerivedSeedsDependOnKey) {
  EXPECT_NE(deriveSeed(1, "a"), deriveSeed(1, "b"));
  EXPECT_NE(deriveSeed(1, "a"), deriveSeed(2, "a"));
  EXPECT_EQ(deriveSeed(5, "book_01/3"), deriveSeed(5, "book_01/3"));
  // FNV-1a of the empty string is its offset basis.
  EXPECT_EQ(stableHash(""), 1469598103934665603ull);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5 + 4 * M_PI), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5 - 2 * M_PI), -0.5, 1e-12);
}

TEST(Geometry, RpyRoundTrip) {
  Rng r(11);
  for (int i = 0; i < 100; ++i) {
    const double roll = r.uniform(-3, 3), pitch = r.uniform(-1.5, 1.5), yaw = r.uniform(-3, 3);
    const Iso3 T = makePose(0, 0, 0, roll, pitch, yaw);
    const Vec3 rpy = rpyFromRotation(T.linear());
    EXPECT_NEAR(rpy.x(), roll, 1e-9);
    EXPECT_NEAR(rpy.y(), pitch, 1e-9);
    EXPECT_NEAR(rpy.z(), yaw, 1e-9);
  }
}

// Signed distance against brute force: distance to a dense sampling of the surface.
TEST(Geometry, SignedDistanceMatchesSurfaceSampling) {
  const Shape shapes[] = {
      Shape::box(Vec3(0.4, 0.2, 0.1), makePose(0.1, -0.2, 0.3, 0.3, 0.2, 0.1)),
      Shape::sphere(0.15, makePose(0.0, 0.1, 0.0)),
      Shape::cylinder(0.1, 0.3, makePose(-0.1, 0.0, 0.2, 0.5, 0.0, 0.0)),
  };
  Rng r(5);
  for (const Shape& s : shapes) {
    // Surface samples by bisection along random rays from the shape's centre.
    std::vector<Vec3> surface;
    for (int k = 0; k < 20000; ++k) {
      Vec3 dir(r.normal(), r.normal(), r.normal());
      dir.normalize();
      double lo = 0, hi = 1.0;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (signedDistance(s, s.pose * (mid * dir)) < 0 ? lo : hi) = mid;
      }
      surface.push_back(s.pose * (lo * dir));
    }
    for (int k = 0; k < 50; ++k) {
      const Vec3 p = s.pose.translation() +
                     Vec3(r.uniform(-0.5, 0.5), r.uniform(-0.5, 0.5), r.uniform(-0.5, 0.5));
      double best = 1e9;
      for (const Vec3& q : surface) best = std::min(best, (p - q).norm());
      const double d = signedDistance(s, p);
      EXPECT_NEAR(std::abs(d), best, 0.01) << toString(s.type);
    }
  }
}

TEST(Error, MessageNamesLocation) {
  SourceLocation loc{"scenes/a.yaml", 14, 7, "object.size"};
  InputError e(loc, "expected 3 positive numbers");
  EXPECT_STREQ(e.what(), "scenes/a.yaml:14:7: object.size: expected 3 positive numbers");
}

// A binary file's bytes quoted in a message: a NUL must not end what(), a control byte must
// not reach the terminal as it is; UTF-8 stays as it is.
TEST(Error, ControlBytesInAMessageAreEscaped) {
  const std::string got("a\0b\x1b[31m\x7f\xc3\xa9", 11);
  InputError e(SourceLocation{"w.scene", 2, 1, "key"}, "expected x, got " + got + ", in y");
  EXPECT_STREQ(e.what(), "w.scene:2:1: key: expected x, got a\\x00b\\x1b[31m\\x7f\xc3\xa9, in y");
  EXPECT_EQ(e.message(), "expected x, got a\\x00b\\x1b[31m\\x7f\xc3\xa9, in y");
  EXPECT_EQ(printable("tab\there"), "tab\\x09here");
  // The tool's own messages of several lines keep their line breaks; a carriage return does not
  // pass (it would let quoted input overwrite the start of the line).
  EXPECT_EQ(printable("differences:\n  a\r\n"), "differences:\n  a\\x0d\n");
}

}  // namespace
}  // namespace pgb
