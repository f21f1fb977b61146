#include "chomp/joint_limits.h"

#include <algorithm>
#include <cmath>

namespace pgb {

namespace {
// Signed violation of xi(t, j): > 0 above the upper limit, < 0 below the lower.
double violation(double q, double lo, double hi) {
  if (q > hi) return q - hi;
  if (q < lo) return q - lo;
  return 0.0;
}
}  // namespace

double maxLimitViolation(const MatX& xi, const VecX& lower, const VecX& upper, int first_free) {
  double worst = 0.0;
  for (int t = first_free; t + 1 < xi.rows(); ++t)
    for (int j = 0; j < xi.cols(); ++j)
      worst = std::max(worst, std::abs(violation(xi(t, j), lower[j], upper[j])));
  return worst;
}

bool smoothLimitCorrection(MatX& xi, const SmoothnessMetric& metric, const VecX& lower,
                           const VecX& upper, int max_corrections, MatX& column) {
  const int f0 = metric.firstFree(), last = static_cast<int>(xi.rows()) - 2;
  int used = 0;
  for (;;) {
    bool clear = true;
    for (int j = 0; j < xi.cols(); ++j) {
      int worst_t = -1;
      double worst = 0.0;
      for (int t = f0; t <= last; ++t) {
        const double v = violation(xi(t, j), lower[j], upper[j]);
        if (std::abs(v) > std::abs(worst)) worst = v, worst_t = t;
      }
      if (worst_t < 0) continue;
      clear = false;
      if (used++ >= max_corrections) return false;
      // Bump A^-1 e_t scaled so waypoint t moves by -1.01 * violation.
      metric.inverseColumn(worst_t, column);
      xi.col(j) -= (1.01 * worst / column(worst_t, 0)) * column.col(0);
    }
    if (clear) return true;
  }
}

void clampToLimits(MatX& xi, const VecX& lower, const VecX& upper, int first_free) {
  for (int t = first_free; t + 1 < xi.rows(); ++t)
    for (int j = 0; j < xi.cols(); ++j) xi(t, j) = std::clamp(xi(t, j), lower[j], upper[j]);
}

}  // namespace pgb
