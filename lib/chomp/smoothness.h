// Smoothness prior of CHOMP (eq. 9): f_prior = 1/2 xi^T A xi + xi^T b + c over the
// free waypoints, A = K^T K / dt from finite differences, the fixed end(s) entering
// through b and c. Joints are independent, so A = A_s (x) I_dof and only the
// N_free x N_free banded matrix A_s is stored and factored (banded Cholesky, once).
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

enum class SmoothnessType {
  Velocity,     ///< sum of squared first differences (A tridiagonal)
  Acceleration  ///< sum of squared second differences, ends at rest (A pentadiagonal)
};
const char* toString(SmoothnessType t);
/// Throws InputError for an unknown name ("velocity", "acceleration").
SmoothnessType smoothnessTypeFromString(const std::string& s);

/// Cholesky factor L of a symmetric positive-definite band matrix (bandwidth p):
/// O(n p^2) to factor, O(n p) per solve, no allocation after construction.
class BandedCholesky {
 public:
  BandedCholesky() = default;
  /// band(k, i) = A(i, i - k) for k = 0..p (lower band, column-major storage by diagonal).
  /// Throws std::runtime_error when A is not positive definite.
  explicit BandedCholesky(const MatX& band);
  int size() const { return static_cast<int>(L_.cols()); }
  /// Solves A x = rhs in place for every column of x (n x m).
  void solveInPlace(Eigen::Ref<MatX> x) const;

 private:
  MatX L_;  ///< L_(k, i) = L(i, i - k)
};

/// The metric A over the free waypoints of an N-point trajectory on [0, 1].
class SmoothnessMetric {
 public:
  /// n_points >= 3; start_free: waypoint 0 is a variable (else fixed with the goal).
  SmoothnessMetric(int n_points, bool start_free, SmoothnessType type);

  int points() const { return n_; }
  bool startFree() const { return start_free_; }
  int firstFree() const { return start_free_ ? 0 : 1; }
  int freeCount() const { return n_ - 1 - firstFree(); }
  double dt() const { return dt_; }
  /// Lower band of A_s (see BandedCholesky).
  const MatX& band() const { return band_; }

  /// f_prior of the whole trajectory (rows = N waypoints, fixed rows included) (eq. 9).
  double value(const MatX& xi) const;
  /// Euclidean gradient A xi + b on the free rows, written into grad (N x dof, fixed rows 0).
  void gradient(const MatX& xi, MatX& grad) const;
  /// x <- A_s^{-1} x on the free rows of an N x dof matrix (fixed rows left untouched).
  void applyInverse(MatX& x) const;
  /// Column t (a free waypoint index) of A_s^{-1}, as an N vector (zeros at fixed rows).
  VecX inverseColumn(int t) const;
  /// Same into out (N x 1, preallocated): no allocation.
  void inverseColumn(int t, MatX& out) const;

 private:
  int n_;
  bool start_free_;
  SmoothnessType type_;
  double dt_;
  /// Finite-difference rows of K: up to three (waypoint, coefficient) terms each.
  struct Row {
    int idx[3];
    double coeff[3];
    int len;
  };
  std::vector<Row> rows_;
  double scale_;  ///< 1/dt (velocity) or 1/dt^3 (acceleration): f = scale/2 |K q|^2
  MatX band_;
  BandedCholesky chol_;
};

}  // namespace pgb
