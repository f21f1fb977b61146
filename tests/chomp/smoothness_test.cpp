#include "chomp/smoothness.h"

#include <gtest/gtest.h>

#include "chomp_fixture.h"
#include "core/error.h"
#include "core/rng.h"

namespace pgb {
namespace {

// The dense free block of A from the band.
MatX denseA(const SmoothnessMetric& m) {
  const MatX& b = m.band();
  const int n = static_cast<int>(b.cols());
  MatX A = MatX::Zero(n, n);
  for (int k = 0; k < b.rows(); ++k)
    for (int i = k; i < n; ++i) A(i, i - k) = A(i - k, i) = b(k, i);
  return A;
}

MatX randomTrajectory(int n, int dof, std::uint64_t seed) {
  Rng r(seed);
  MatX xi(n, dof);
  for (int i = 0; i < xi.size(); ++i) xi.data()[i] = r.uniform(-1, 1);
  return xi;
}

struct Case {
  SmoothnessType type;
  bool start_free;
};

class Smoothness : public ::testing::TestWithParam<Case> {};

TEST_P(Smoothness, BandedSolveMatchesDenseSolve) {
  const SmoothnessMetric m(23, GetParam().start_free, GetParam().type);
  const MatX A = denseA(m);
  MatX x = randomTrajectory(23, 3, 1);
  const MatX rhs = x.middleRows(m.firstFree(), m.freeCount());
  m.applyInverse(x);
  const MatX expected = A.ldlt().solve(rhs);
  EXPECT_LT((x.middleRows(m.firstFree(), m.freeCount()) - expected).norm(), 1e-9);
}

TEST_P(Smoothness, GradientMatchesCentralDifferences) {
  const SmoothnessMetric m(17, GetParam().start_free, GetParam().type);
  const MatX xi = randomTrajectory(17, 2, 2);
  MatX g;
  m.gradient(xi, g);
  const MatX num =
      testing::numericGradient([&](const MatX& x) { return m.value(x); }, xi, m.firstFree(), 1e-5);
  EXPECT_LT((g - num).cwiseAbs().maxCoeff(), 1e-4 * (1 + g.cwiseAbs().maxCoeff()));
}

TEST_P(Smoothness, ValueIsTheQuadraticFormOfA) {
  // f(xi) - f(xi0) with xi0 sharing the fixed rows: 1/2 d^T A d + d^T grad f(xi0).
  const SmoothnessMetric m(15, GetParam().start_free, GetParam().type);
  const MatX xi0 = randomTrajectory(15, 2, 3);
  MatX xi = xi0;
  const MatX d = randomTrajectory(15, 2, 4);
  xi.middleRows(m.firstFree(), m.freeCount()) += d.middleRows(m.firstFree(), m.freeCount());
  MatX g0;
  m.gradient(xi0, g0);
  const MatX A = denseA(m);
  double expected = m.value(xi0);
  for (int j = 0; j < 2; ++j) {
    const VecX dj = d.col(j).segment(m.firstFree(), m.freeCount());
    expected += 0.5 * dj.dot(A * dj) + dj.dot(g0.col(j).segment(m.firstFree(), m.freeCount()));
  }
  EXPECT_NEAR(m.value(xi), expected, 1e-8 * (1 + std::abs(expected)));
}

INSTANTIATE_TEST_SUITE_P(All, Smoothness,
                         ::testing::Values(Case{SmoothnessType::Velocity, false},
                                           Case{SmoothnessType::Velocity, true},
                                           Case{SmoothnessType::Acceleration, false},
                                           Case{SmoothnessType::Acceleration, true}));

TEST(Smoothness, VelocityCostOfAStraightLineIsHalfTheSquaredDistance) {
  // Discretised integral of 1/2 |qdot|^2 over [0, 1]: exact for a line.
  const SmoothnessMetric m(101, false, SmoothnessType::Velocity);
  const VecX a = VecX::Constant(3, 0.2), b = VecX::Constant(3, -0.4);
  EXPECT_NEAR(m.value(straightLineTrajectory(a, b, 101)), 0.5 * (a - b).squaredNorm(), 1e-12);
}

TEST(Smoothness, RejectsTooFewPointsAndUnknownNames) {
  EXPECT_THROW(SmoothnessMetric(2, false, SmoothnessType::Velocity), InputError);
  EXPECT_THROW(smoothnessTypeFromString("jerk"), InputError);
  EXPECT_EQ(smoothnessTypeFromString(toString(SmoothnessType::Acceleration)),
            SmoothnessType::Acceleration);
}

}  // namespace
}  // namespace pgb
