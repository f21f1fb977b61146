#include "push/lattice.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/enum_names.h"

namespace pgb {
namespace {

Eigen::Vector2i rot90(const Eigen::Vector2i& v, int times) {
  Eigen::Vector2i r = v;
  for (int i = 0; i < ((times % 4) + 4) % 4; ++i) r = Eigen::Vector2i(-r.y(), r.x());
  return r;
}

Eigen::Vector3d rot90(const Eigen::Vector3d& p, int times) {
  Eigen::Vector3d r = p;
  for (int i = 0; i < ((times % 4) + 4) % 4; ++i) r = Eigen::Vector3d(-r.y(), r.x(), r.z());
  r.z() = p.z() + 0.5 * M_PI * (((times % 4) + 4) % 4);
  return r;
}

// Straight L1 along a0, arc of radius R turning left to a1, straight L2 along a1.
Eigen::Vector3d leftTurnPose(double t, double L1, double R, double a0, double a1) {
  const double arc = R * (a1 - a0);
  if (t <= L1) return {t * std::cos(a0), t * std::sin(a0), a0};
  const Eigen::Vector2d p1(L1 * std::cos(a0), L1 * std::sin(a0));
  if (t <= L1 + arc) {
    const double a = a0 + (t - L1) / R;
    return {p1.x() + R * (std::sin(a) - std::sin(a0)), p1.y() + R * (std::cos(a0) - std::cos(a)),
            a};
  }
  const Eigen::Vector2d p2 =
      p1 + R * Eigen::Vector2d(std::sin(a1) - std::sin(a0), std::cos(a0) - std::cos(a1));
  const double s = t - L1 - arc;
  return {p2.x() + s * std::cos(a1), p2.y() + s * std::sin(a1), a1};
}

int sampleCount(double length, double spacing) {
  return std::max(2, static_cast<int>(std::ceil(length / spacing - 1e-9)) + 1);
}

}  // namespace

namespace {
constexpr EnumName<PrimitiveKind> kKindNames[] = {{PrimitiveKind::Straight, "straight"},
                                                  {PrimitiveKind::Left, "left"},
                                                  {PrimitiveKind::Right, "right"}};
}  // namespace

const char* toString(PrimitiveKind k) { return nameIn(kKindNames, k); }

std::vector<Eigen::Vector2i> latticeHeadingVectors(int K) {
  if (K < 8 || K % 8 != 0) throw std::invalid_argument("num_headings must be a multiple of 8");
  // First octant [0, 45deg): for each uniform target angle the coprime vector (p, q),
  // 0 <= q < p <= K/8, closest in angle. Components bounded by K/8 keep steps short.
  const int n8 = K / 8, bound = std::max(2, K / 8);
  std::vector<Eigen::Vector2i> octant;
  for (int j = 0; j < n8; ++j) {
    const double target = 2.0 * M_PI * j / K;
    Eigen::Vector2i best(1, 0);
    double err = std::numeric_limits<double>::infinity();
    for (int p = 1; p <= bound; ++p)
      for (int q = 0; q < p; ++q) {
        if (std::gcd(p, q) != 1) continue;
        const double e = std::abs(std::atan2(q, p) - target);
        const bool used = std::any_of(octant.begin(), octant.end(), [&](const Eigen::Vector2i& v) {
          return v == Eigen::Vector2i(p, q);
        });
        if (!used && e < err - 1e-12) err = e, best = Eigen::Vector2i(p, q);
      }
    octant.push_back(best);
  }
  std::sort(octant.begin(), octant.end(), [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x());
  });
  std::vector<Eigen::Vector2i> quadrant = octant;
  quadrant.emplace_back(1, 1);
  for (int j = n8 - 1; j >= 1; --j) quadrant.emplace_back(octant[j].y(), octant[j].x());
  std::vector<Eigen::Vector2i> all;
  for (int r = 0; r < 4; ++r)
    for (const auto& v : quadrant) all.push_back(rot90(v, r));
  return all;
}

Lattice::Lattice(double h, int K, std::array<double, 2> radius_m, double spacing)
    : resolution_m_(h), num_headings_(K), radius_m_(radius_m) {
  step_ = latticeHeadingVectors(K);
  for (const auto& v : step_) {
    double a = std::atan2(v.y(), v.x());
    if (a < 0) a += 2.0 * M_PI;
    angle_.push_back(a);
  }
  const int q = K / 4;
  for (int r = 0; r < 2; ++r) {
    const double R = radius_m_[r];
    std::vector<Primitive>& P = prims_[r];
    P.assign(K * kNumPrimitives, Primitive());
    // Left turns of the first quadrant by search; others by rotation.
    std::vector<Primitive> left_base(q);
    for (int m = 0; m < q; ++m) {
      const double a0 = angle_[m], a1 = (m + 1 == q) ? 0.5 * M_PI : angle_[m + 1];
      const Eigen::Vector2d u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
      const Eigen::Vector2d A =
          R * Eigen::Vector2d(std::sin(a1) - std::sin(a0), std::cos(a0) - std::cos(a1));
      Eigen::Matrix2d U;
      U << u0, u1;
      const Eigen::Matrix2d Ui = U.inverse();
      double best = std::numeric_limits<double>::infinity(), bL1 = 0;
      Eigen::Vector2i bP(0, 0);
      const int cx = static_cast<int>(std::round(A.x() / h)),
                cy = static_cast<int>(std::round(A.y() / h));
      for (int w = 4; !std::isfinite(best); w *= 2)
        for (int i = cx - w; i <= cx + w; ++i)
          for (int j = cy - w; j <= cy + w; ++j) {
            const Eigen::Vector2d L = Ui * (Eigen::Vector2d(i * h, j * h) - A);
            if (L.x() < -1e-9 || L.y() < -1e-9) continue;
            const double len = std::max(L.x(), 0.0) + std::max(L.y(), 0.0);
            if (len < best - 1e-12) best = len, bL1 = std::max(L.x(), 0.0), bP = {i, j};
          }
      Primitive& p = left_base[m];
      p.di = bP.x(), p.dj = bP.y(), p.dk = 1;
      p.length_m = best + R * (a1 - a0);
      const int n = sampleCount(p.length_m, spacing);
      for (int i = 0; i < n; ++i)
        p.samples.push_back(leftTurnPose(p.length_m * i / (n - 1), bL1, R, a0, a1));
      p.samples.back() = Eigen::Vector3d(p.di * h, p.dj * h, a1);  // exact end
    }
    for (int m = 0; m < K; ++m) {
      Primitive& s = P[m * kNumPrimitives + 0];
      s.di = step_[m].x(), s.dj = step_[m].y();
      s.length_m = h * std::hypot(s.di, s.dj);
      const int n = sampleCount(s.length_m, spacing);
      for (int i = 0; i < n; ++i)
        s.samples.emplace_back(s.di * h * i / (n - 1), s.dj * h * i / (n - 1), angle_[m]);
      Primitive& l = P[m * kNumPrimitives + 1];
      const Primitive& b = left_base[m % q];
      const int turns = m / q;
      const Eigen::Vector2i d = rot90(Eigen::Vector2i(b.di, b.dj), turns);
      l.di = d.x(), l.dj = d.y(), l.dk = 1, l.length_m = b.length_m;
      for (const auto& smp : b.samples) l.samples.push_back(rot90(smp, turns));
    }
    for (int j = 0; j < K; ++j) {
      // Right turn from j = reversal of the left turn from j + K/2 - 1.
      const Primitive& l = P[wrap(j + K / 2 - 1) * kNumPrimitives + 1];
      Primitive& rt = P[j * kNumPrimitives + 2];
      rt.di = -l.di, rt.dj = -l.dj, rt.dk = -1, rt.length_m = l.length_m;
      const Eigen::Vector3d end = l.samples.back();
      for (auto it = l.samples.rbegin(); it != l.samples.rend(); ++it)
        rt.samples.emplace_back(it->x() - end.x(), it->y() - end.y(), it->z() + M_PI);
      rt.samples.back() = Eigen::Vector3d(rt.di * h, rt.dj * h, rt.samples.back().z());
    }
  }
}

double Lattice::minLength() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& P : prims_)
    for (const auto& p : P) m = std::min(m, p.length_m);
  return m;
}

}  // namespace pgb
