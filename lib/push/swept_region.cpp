#include "push/swept_region.h"

#include <algorithm>
#include <cmath>

#include "push/push_model.h"

namespace pgb {
namespace {

struct Rect {
  Eigen::Vector2d c;
  double angle, hx, hy;  // half extents
};

// Marks cells whose centres lie inside the rectangle grown by tol on every side.
void rasterize(const Rect& r, double tol, double h, int ox, int oy, int w, int ht,
               std::vector<std::uint8_t>& mark) {
  const double ca = std::cos(r.angle), sa = std::sin(r.angle);
  const Eigen::Vector2d ex(ca, sa), ey(-sa, ca);
  const double hx = r.hx + tol, hy = r.hy + tol;
  const Eigen::Vector2d v[4] = {r.c + hx * ex + hy * ey, r.c - hx * ex + hy * ey,
                                r.c - hx * ex - hy * ey, r.c + hx * ex - hy * ey};
  double ymin = v[0].y(), ymax = v[0].y();
  for (const auto& p : v) ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  // Rows ceil(ymin / h) .. floor(ymax / h), clipped to the mark grid (rows outside it
  // would mark nothing).
  const double j_lo = std::max(std::ceil(ymin / h), static_cast<double>(oy));
  const double j_hi = std::min(std::floor(ymax / h), static_cast<double>(oy + ht - 1));
  if (!(j_lo <= j_hi)) return;
  for (int j = static_cast<int>(j_lo); j <= static_cast<int>(j_hi); ++j) {
    const double y = j * h;
    double xmin = 1e9, xmax = -1e9;
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d& a = v[e];
      const Eigen::Vector2d& b = v[(e + 1) % 4];
      if ((a.y() - y) * (b.y() - y) > 0) continue;
      if (a.y() == b.y()) {
        xmin = std::min({xmin, a.x(), b.x()}), xmax = std::max({xmax, a.x(), b.x()});
        continue;
      }
      const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    }
    // Cells ceil(xmin / h) .. floor(xmax / h) (none when no edge crosses the row),
    // clipped to the mark grid, as one span.
    const double i_lo = std::max(std::ceil(xmin / h), static_cast<double>(ox));
    const double i_hi = std::min(std::floor(xmax / h), static_cast<double>(ox + w - 1));
    if (!(i_lo <= i_hi)) continue;
    const int li = static_cast<int>(i_lo) - ox,
              n = static_cast<int>(i_hi) - static_cast<int>(i_lo) + 1;
    std::fill_n(mark.begin() + (static_cast<std::ptrdiff_t>(j - oy) * w + li), n, std::uint8_t{1});
  }
}

// Probes (fast reject) and the residual rows: candidate probe cells are the centre's and
// the hand's cells at five points of the path. For each, s = the least squared cell
// distance of a cell outside the region, so every cell at squared distance <= s - 1 is
// swept; an obstacle cell nearer than the midpoint between sqrt(s - 1) and sqrt(s) cells
// lies in the region. The residual rows are the region's cells outside every probe's
// covered disc: when no probe rejects, those discs hold no obstacle.
void addProbes(SweptRegion& out, const Primitive& prim, int side, const Vec3& size,
               const Eigen::Vector2d& hand, double h, CellDistances& cd,
               const std::vector<std::uint8_t>& mark, int ox, int oy, int w, int ht) {
  const auto swept = [&](int i, int j) {
    const int li = i - ox, lj = j - oy;
    return li >= 0 && lj >= 0 && li < w && lj < ht && mark[lj * w + li];
  };
  const int n = static_cast<int>(prim.samples.size());
  const bool with_hand = hand.x() > 0 && hand.y() > 0;
  std::vector<std::pair<int, int>> cand;
  for (int j : {0, n / 4, n / 2, (3 * n) / 4, n - 1}) {
    const Eigen::Vector3d& p = prim.samples[j];
    cand.emplace_back(static_cast<int>(std::lround(p.x() / h)),
                      static_cast<int>(std::lround(p.y() / h)));
    if (with_hand) {
      const Pose2 hp = handPose({p.x(), p.y(), p.z() - 0.5 * M_PI * side}, size,
                                static_cast<PushSide>(side), hand.x());
      cand.emplace_back(static_cast<int>(std::lround(hp.x / h)),
                        static_cast<int>(std::lround(hp.y / h)));
    }
  }
  struct Covered {
    int dx, dy, sq;  ///< cells at squared distance <= sq are swept
  };
  std::vector<Covered> cov;
  const std::vector<std::array<int, 3>>& offsets = cd.sortedOffsets();
  for (const auto& c : cand) {
    if (!swept(c.first, c.second)) continue;
    bool dup = false;
    for (const Covered& k : cov) dup = dup || (k.dx == c.first && k.dy == c.second);
    if (dup) continue;
    int s_out = offsets.back()[2] + 1;  // all listed offsets swept: the next square is out
    for (const auto& o : offsets)
      if (!swept(c.first + o[0], c.second + o[1])) {
        s_out = o[2];
        break;
      }
    if (s_out - 1 < 4) continue;  // radius below 2 cells: not worth a look-up
    cov.push_back({c.first, c.second, s_out - 1});
    out.probes.push_back(
        {c.first, c.second, 0.5 * h * (std::sqrt(s_out - 1.0) + std::sqrt(double(s_out)))});
  }
  // Largest covered disc first.
  std::vector<int> order(cov.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cov[a].sq > cov[b].sq; });
  std::vector<SweptRegion::Probe> probes;
  for (int i : order) probes.push_back(out.probes[i]);
  out.probes = probes;
  std::vector<const Covered*> near;
  for (const RowInterval& row : out.rows) {
    near.clear();  // the probes whose disc reaches this row
    for (const Covered& q : cov)
      if ((row.dy - q.dy) * (row.dy - q.dy) <= q.sq) near.push_back(&q);
    bool open = false;
    int start = 0;
    for (int i = row.x0; i <= row.x1 + 1; ++i) {
      bool keep = i <= row.x1;
      for (std::size_t q = 0; keep && q < near.size(); ++q) {
        const int dx = i - near[q]->dx, dy = row.dy - near[q]->dy;
        keep = dx * dx + dy * dy > near[q]->sq;
      }
      if (keep && !open) start = i, open = true;
      if (!keep && open) {
        out.residual.push_back(
            {row.dy, static_cast<std::int16_t>(start), static_cast<std::int16_t>(i - 1)});
        open = false;
      }
    }
  }
  // Farthest from the start cell first: there a push meets obstacles the start pose
  // did not.
  // Key: (2 x distance of the interval's middle)^2, in integers.
  const auto far = [](const RowInterval& r) {
    const int mx = r.x0 + r.x1, my = 2 * r.dy;
    return mx * mx + my * my;
  };
  std::stable_sort(out.residual.begin(), out.residual.end(),
                   [&](const RowInterval& a, const RowInterval& b) { return far(a) > far(b); });
}

}  // namespace

const std::vector<std::array<int, 3>>& CellDistances::sortedOffsets() {
  if (offsets_.empty()) {
    constexpr int R = 40;
    for (int a = -R; a <= R; ++a)
      for (int b = -R; b <= R; ++b)
        if (a * a + b * b <= R * R) offsets_.push_back({a, b, a * a + b * b});
    std::stable_sort(offsets_.begin(), offsets_.end(),
                     [](const auto& x, const auto& y) { return x[2] < y[2]; });
  }
  return offsets_;
}

int SweptRegion::numCells() const {
  int n = 0;
  for (const auto& r : rows) n += r.x1 - r.x0 + 1;
  return n;
}

CellDistances::CellDistances() : table_((2 * kHalf + 1) * (2 * kHalf + 1), -1.0) {}

double CellDistances::operator()(int a, int b) {
  if (a < -kHalf || a > kHalf || b < -kHalf || b > kHalf) return std::hypot(a, b);
  double& d = table_[static_cast<std::size_t>(a + kHalf) * (2 * kHalf + 1) + (b + kHalf)];
  if (d < 0) d = std::hypot(a, b);
  return d;
}

SweptRegion sweepPrimitive(const Primitive& prim, double R, int side, const Vec3& size,
                           const Eigen::Vector2d& hand, double h) {
  CellDistances distances;
  return sweepPrimitive(prim, R, side, size, hand, h, distances);
}

SweptRegion sweepPrimitive(const Primitive& prim, double R, int side, const Vec3& size,
                           const Eigen::Vector2d& hand, double h, CellDistances& cell_distance) {
  const PushSide s = static_cast<PushSide>(side);
  const bool with_hand = hand.x() > 0 && hand.y() > 0;
  const double depth = 0.5 * ((side % 2 == 0) ? size.x() : size.y());
  const double reach_body =
      std::hypot(0.5 * size.x(), 0.5 * size.y()) + (with_hand ? depth + hand.norm() : 0.0);
  const int n = static_cast<int>(prim.samples.size());
  const double ds = prim.length_m / (n - 1);
  // Between samples the centre moves <= ds and the heading turns <= ds / R.
  const double tol = h * std::sqrt(0.5) + 0.5 * ds * (1.0 + reach_body / R) + 1e-9;
  SweptRegion out;
  out.com_min_x = out.com_min_y = 1e9, out.com_max_x = out.com_max_y = -1e9;
  for (const auto& p : prim.samples) {
    out.com_min_x = std::min(out.com_min_x, p.x()), out.com_max_x = std::max(out.com_max_x, p.x());
    out.com_min_y = std::min(out.com_min_y, p.y()), out.com_max_y = std::max(out.com_max_y, p.y());
  }
  const double pad = reach_body + tol + h;
  const int ox = static_cast<int>(std::floor((out.com_min_x - pad) / h));
  const int oy = static_cast<int>(std::floor((out.com_min_y - pad) / h));
  const int w = static_cast<int>(std::ceil((out.com_max_x + pad) / h)) - ox + 1;
  const int ht = static_cast<int>(std::ceil((out.com_max_y + pad) / h)) - oy + 1;
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(w) * ht, 0);
  for (const auto& p : prim.samples) {
    const double obj_angle = p.z() - 0.5 * M_PI * side;
    rasterize({p.head<2>(), obj_angle, 0.5 * size.x(), 0.5 * size.y()}, tol, h, ox, oy, w, ht,
              mark);
    if (with_hand) {
      const Pose2 hp = handPose({p.x(), p.y(), obj_angle}, size, s, hand.x());
      rasterize({{hp.x, hp.y}, hp.theta, 0.5 * hand.x(), 0.5 * hand.y()}, tol, h, ox, oy, w, ht,
                mark);
    }
  }
  for (int lj = 0; lj < ht; ++lj)
    for (int li = 0; li < w; ++li) {
      if (!mark[lj * w + li]) continue;
      int e = li;
      while (e + 1 < w && mark[lj * w + e + 1]) ++e;
      out.rows.push_back({static_cast<std::int16_t>(lj + oy), static_cast<std::int16_t>(li + ox),
                          static_cast<std::int16_t>(e + ox)});
      for (int i : {li + ox, e + ox})
        out.reach_m = std::max(out.reach_m, h * cell_distance(i, lj + oy));
      li = e;
    }
  // Cover by discs about three cells of the centre's path; each cell joins the nearest.
  for (int j : {0, n / 2, n - 1}) {
    const int dx = static_cast<int>(std::lround(prim.samples[j].x() / h));
    const int dy = static_cast<int>(std::lround(prim.samples[j].y() / h));
    out.discs.push_back({dx, dy, 0.0});
  }
  for (const auto& row : out.rows)
    for (int i = row.x0; i <= row.x1; ++i) {
      SweptRegion::Disc* best = nullptr;
      double bd = 1e9;
      for (auto& d : out.discs) {
        const double dist = h * cell_distance(i - d.dx, row.dy - d.dy);
        if (dist < bd) bd = dist, best = &d;
      }
      best->radius_m = std::max(best->radius_m, bd);
    }
  addProbes(out, prim, side, size, hand, h, cell_distance, mark, ox, oy, w, ht);
  return out;
}

}  // namespace pgb
