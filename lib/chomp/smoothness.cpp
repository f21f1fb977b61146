#include "chomp/smoothness.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace pgb {

const char* toString(SmoothnessType t) {
  return t == SmoothnessType::Velocity ? "velocity" : "acceleration";
}

SmoothnessType smoothnessTypeFromString(const std::string& s) {
  if (s == "velocity") return SmoothnessType::Velocity;
  if (s == "acceleration") return SmoothnessType::Acceleration;
  throw InputError("smoothness: expected \"velocity\" or \"acceleration\", got \"" + s + "\"");
}

BandedCholesky::BandedCholesky(const MatX& band) : L_(band) {
  const int p = static_cast<int>(band.rows()) - 1;
  const int n = static_cast<int>(band.cols());
  // Column-oriented band Cholesky: L(i, j) for i - j <= p.
  for (int j = 0; j < n; ++j) {
    double d = L_(0, j);
    for (int k = std::max(0, j - p); k < j; ++k) d -= L_(j - k, j) * L_(j - k, j);
    if (!(d > 0.0)) throw std::runtime_error("BandedCholesky: matrix is not positive definite");
    const double ljj = std::sqrt(d);
    L_(0, j) = ljj;
    for (int i = j + 1; i <= std::min(n - 1, j + p); ++i) {
      double s = L_(i - j, i);  // A(i, j)
      for (int k = std::max(0, i - p); k < j; ++k) s -= L_(i - k, i) * L_(j - k, j);
      L_(i - j, i) = s / ljj;
    }
  }
}

void BandedCholesky::solveInPlace(Eigen::Ref<MatX> x) const {
  const int p = static_cast<int>(L_.rows()) - 1;
  const int n = size();
  for (int c = 0; c < x.cols(); ++c) {
    for (int i = 0; i < n; ++i) {  // L y = rhs
      double s = x(i, c);
      for (int k = std::max(0, i - p); k < i; ++k) s -= L_(i - k, i) * x(k, c);
      x(i, c) = s / L_(0, i);
    }
    for (int i = n - 1; i >= 0; --i) {  // L^T x = y
      double s = x(i, c);
      for (int k = i + 1; k <= std::min(n - 1, i + p); ++k) s -= L_(k - i, k) * x(k, c);
      x(i, c) = s / L_(0, i);
    }
  }
}

SmoothnessMetric::SmoothnessMetric(int n_points, bool start_free, SmoothnessType type)
    : n_(n_points), start_free_(start_free), type_(type), dt_(1.0 / (n_points - 1)) {
  if (n_points < 3) throw InputError("n_points: expected >= 3, got " + std::to_string(n_points));
  int p = 1;
  if (type_ == SmoothnessType::Velocity) {
    // f = 1/2 sum_t |(q_{t+1} - q_t) / dt|^2 dt: the discretised integral of |qdot|^2 / 2.
    scale_ = 1.0 / dt_;
    for (int r = 0; r + 1 < n_; ++r) rows_.push_back({{r, r + 1, 0}, {-1.0, 1.0, 0.0}, 2});
  } else {
    // f = 1/2 sum_t |(q_{t+1} - 2 q_t + q_{t-1}) / dt^2|^2 dt with the ends at rest
    // (q_{-1} = q_0, q_N = q_{N-1}). The rest rows keep A definite when the start is free:
    // without them any straight line through the goal would cost nothing.
    p = 2;
    scale_ = 1.0 / (dt_ * dt_ * dt_);
    for (int t = 0; t < n_; ++t)
      rows_.push_back({{std::max(t - 1, 0), t, std::min(t + 1, n_ - 1)}, {1.0, -2.0, 1.0}, 3});
  }
  // Assemble the free block of A = scale K^T K as a lower band.
  const int f0 = firstFree(), nf = freeCount();
  band_ = MatX::Zero(p + 1, nf);
  for (const Row& r : rows_)
    for (int a = 0; a < r.len; ++a)
      for (int b = 0; b < r.len; ++b) {
        const int i = r.idx[a] - f0, j = r.idx[b] - f0;
        if (i < 0 || j < 0 || i >= nf || j >= nf || j > i) continue;
        band_(i - j, i) += scale_ * r.coeff[a] * r.coeff[b];
      }
  chol_ = BandedCholesky(band_);
}

double SmoothnessMetric::value(const MatX& xi) const {
  double f = 0.0;
  for (const Row& r : rows_) {
    double sq = 0.0;
    for (int j = 0; j < xi.cols(); ++j) {
      double d = 0.0;
      for (int a = 0; a < r.len; ++a) d += r.coeff[a] * xi(r.idx[a], j);
      sq += d * d;
    }
    f += sq;
  }
  return 0.5 * scale_ * f;
}

void SmoothnessMetric::gradient(const MatX& xi, MatX& grad) const {
  grad.setZero(xi.rows(), xi.cols());
  for (const Row& r : rows_)
    for (int j = 0; j < xi.cols(); ++j) {
      double d = 0.0;
      for (int a = 0; a < r.len; ++a) d += r.coeff[a] * xi(r.idx[a], j);
      for (int a = 0; a < r.len; ++a) grad(r.idx[a], j) += scale_ * r.coeff[a] * d;
    }
  // Fixed waypoints are not variables.
  grad.row(n_ - 1).setZero();
  if (!start_free_) grad.row(0).setZero();
}

void SmoothnessMetric::applyInverse(MatX& x) const {
  chol_.solveInPlace(x.middleRows(firstFree(), freeCount()));
}

VecX SmoothnessMetric::inverseColumn(int t) const {
  MatX e(n_, 1);
  inverseColumn(t, e);
  return e.col(0);
}

void SmoothnessMetric::inverseColumn(int t, MatX& out) const {
  out.setZero(n_, 1);
  out(t, 0) = 1.0;
  applyInverse(out);
}

}  // namespace pgb
