#include "push/start_cost_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "push/distance_transform.h"

namespace pgb {

StartCostMap::StartCostMap(const PushProblem& pb, const CostToCome& ctc)
    : grid_(pb.states()),
      K_(pb.numHeadings()),
      max_cost_(ctc.max_cost),
      penalty_(pb.options().unreachable_penalty_per_m),
      symmetry_(pb.symmetry()) {
  for (int k = 0; k < K_; ++k) angle_.push_back(pb.lattice().angle(k));
  angle_.push_back(2.0 * M_PI);
  const int nc = grid_.nx * grid_.ny;
  const std::size_t n = static_cast<std::size_t>(nc) * K_;
  values_.resize(n);
  reach_.resize(n);
  // Symmetric headings are one physical state: take the best of them. u = +inf where
  // none of them is reached.
  const int period = K_ / symmetry_;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u_sym;
  const double* u = nullptr;
  const bool full = ctc.cost.size() >= n && ctc.parent.size() >= n;
  if (symmetry_ == 1 && full) {
    u = ctc.cost.data();  // reached(s) is cost[s] < 1e300, and unreached costs are +inf
  } else {
    u_sym.assign(n, inf);
    std::vector<int> shifted(static_cast<std::size_t>(K_) * symmetry_);
    for (int k = 0; k < K_; ++k)
      for (int j = 0; j < symmetry_; ++j) shifted[k * symmetry_ + j] = (k + j * period) % K_;
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < K_; ++k)
        for (int j = 0; j < symmetry_; ++j) {
          const int s = c * K_ + shifted[k * symmetry_ + j];
          if (ctc.reached(s)) u_sym[c * K_ + k] = std::min(u_sym[c * K_ + k], ctc.cost[s]);
        }
    u = u_sym.data();
  }
  // Per heading, the cells where u is finite; any: of some heading.
  std::vector<std::uint8_t> any(nc, 0), masks(n);
  std::vector<std::uint8_t> has(K_, 0);
  for (int c = 0; c < nc; ++c)
    for (int k = 0; k < K_; ++k) {
      const std::size_t i = static_cast<std::size_t>(c) * K_ + k;
      const std::uint8_t m = u[i] < 1e300;
      masks[static_cast<std::size_t>(k) * nc + c] = m;
      any[c] |= m, has[k] |= m;
    }
  std::vector<double> d_any;  // only needed for a heading without any reachable cell
  std::vector<std::uint8_t> mask(nc);
  const double h = grid_.resolution_m;
  for (int k = 0; k < K_; ++k) {
    std::copy_n(masks.begin() + static_cast<std::ptrdiff_t>(k) * nc, nc, mask.begin());
    std::vector<double> d2_k;
    if (has[k]) {
      d2_k = squaredDistanceTransform(mask, grid_.nx, grid_.ny);
    } else if (d_any.empty()) {
      d_any = squaredDistanceTransform(any, grid_.nx, grid_.ny);
    }
    const std::vector<double>& d2 = has[k] ? d2_k : d_any;
    for (int c = 0; c < nc; ++c) {
      const std::size_t i = static_cast<std::size_t>(c) * K_ + k;
      reach_[i] = mask[c];
      const double d = d2[c] < 1e19 ? std::sqrt(d2[c]) * h : 0.0;
      values_[i] = static_cast<float>(mask[c] ? u[i] : max_cost_ + penalty_ * d);
    }
  }
}

double StartCostMap::value(const Pose2& p, Eigen::Vector3d* grad) const {
  const double h = grid_.resolution_m;
  // Clamp onto the lattice's extent; the distance outside is penalised.
  const double fx = (p.x - grid_.origin_x) / h, fy = (p.y - grid_.origin_y) / h;
  const double cx = std::clamp(fx, 0.0, grid_.nx - 1.0), cy = std::clamp(fy, 0.0, grid_.ny - 1.0);
  const int ix = std::min(static_cast<int>(cx), std::max(grid_.nx - 2, 0));
  const int iy = std::min(static_cast<int>(cy), std::max(grid_.ny - 2, 0));
  const double tx = grid_.nx > 1 ? cx - ix : 0.0, ty = grid_.ny > 1 ? cy - iy : 0.0;
  const int ix1 = std::min(ix + 1, grid_.nx - 1), iy1 = std::min(iy + 1, grid_.ny - 1);
  double a = std::fmod(p.theta, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(angle_.begin(), angle_.end(), a) - angle_.begin()) - 1, 0,
      K_ - 1);
  const double span = angle_[k + 1] - angle_[k];
  const double tt = (a - angle_[k]) / span;
  const int k1 = (k + 1) % K_;
  double v[2][2][2];
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di)
      for (int dk = 0; dk < 2; ++dk)
        v[dj][di][dk] = values_[index(di ? ix1 : ix, dj ? iy1 : iy, dk ? k1 : k)];
  const auto lerp = [](double x0, double x1, double t) { return x0 + t * (x1 - x0); };
  double e[2][2];  // interpolated in theta: e[dj][di]
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) e[dj][di] = lerp(v[dj][di][0], v[dj][di][1], tt);
  const double e0 = lerp(e[0][0], e[0][1], tx), e1 = lerp(e[1][0], e[1][1], tx);
  const double out_x = (fx - cx) * h, out_y = (fy - cy) * h;
  const double outside = std::hypot(out_x, out_y);
  const double val = lerp(e0, e1, ty) + penalty_ * outside;
  if (grad) {
    double gx = 0, gy = 0, gt = 0;
    if (out_x == 0.0 && grid_.nx > 1) gx = lerp(e[0][1] - e[0][0], e[1][1] - e[1][0], ty) / h;
    if (out_y == 0.0 && grid_.ny > 1) gy = (e1 - e0) / h;
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di) {
        const double wxy = (di ? tx : 1 - tx) * (dj ? ty : 1 - ty);
        gt += wxy * (v[dj][di][1] - v[dj][di][0]) / span;
      }
    if (outside > 0) gx += penalty_ * out_x / outside, gy += penalty_ * out_y / outside;
    *grad = Eigen::Vector3d(gx, gy, gt);
  }
  return val;
}

bool StartCostMap::reachable(const Pose2& p) const {
  const double h = grid_.resolution_m;
  const int ix = static_cast<int>(std::lround((p.x - grid_.origin_x) / h));
  const int iy = static_cast<int>(std::lround((p.y - grid_.origin_y) / h));
  if (!grid_.contains(ix, iy)) return false;
  double a = std::fmod(p.theta, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  int best = 0;
  for (int k = 1; k < K_; ++k)
    if (std::abs(wrapAngle(a - angle_[k])) < std::abs(wrapAngle(a - angle_[best]))) best = k;
  return reach_[index(ix, iy, best)] != 0;
}

std::size_t StartCostMap::bytes() const {
  return sizeof(*this) + values_.capacity() * sizeof(float) + reach_.capacity() +
         angle_.capacity() * sizeof(double);
}

}  // namespace pgb
