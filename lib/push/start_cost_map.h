// StartCostMap: the continuous reconfiguration cost u_R*(x, y, theta) of eq. 4 and its
// gradient, for the start cost of eq. 12.
//
// Values live on the lattice (1 cm cells x K headings) and are interpolated trilinearly:
// linear in x and y, and linear in theta between the two neighbouring lattice headings
// (the headings are not uniform, see lattice.h), with wrap-around from the last heading
// to 2 pi. The gradient is the exact derivative of that interpolant: the paper's
// numerical differentiation of the 1 cm grid combined with linear interpolation.
//
// Unreachable lattice states get max reachable cost + penalty * (distance to the nearest
// reachable cell of the same heading, by an exact distance transform; if a heading has
// none, of any heading), so the optimizer is pulled towards the reachable set. Poses off
// the lattice are clamped onto it and pay penalty * distance outside as well.
// The object's heading symmetry (1, 2, 4) is applied: u(theta) = u(theta + 2 pi / sym).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "push/cost_to_come.h"

namespace pgb {

class StartCostMap {
 public:
  StartCostMap(const PushProblem& problem, const CostToCome& ctc);

  /// u at a pose, m; gradient (du/dx, du/dy, du/dtheta) when requested.
  double value(const Pose2& p, Eigen::Vector3d* gradient = nullptr) const;
  /// The stored lattice value of state (ix, iy, k).
  double latticeValue(int ix, int iy, int k) const { return values_[index(ix, iy, k)]; }
  /// True when the nearest lattice state of p is reachable by pushing.
  bool reachable(const Pose2& p) const;
  double maxReachableCost() const { return max_cost_; }
  std::size_t bytes() const;

 private:
  int index(int ix, int iy, int k) const { return (iy * grid_.nx + ix) * K_ + k; }

  GridFrame grid_;
  int K_;
  std::vector<double> angle_;  ///< K + 1 knots, the last = 2 pi
  std::vector<float> values_;
  std::vector<std::uint8_t> reach_;
  double max_cost_;
  double penalty_;
  int symmetry_;
};

}  // namespace pgb
