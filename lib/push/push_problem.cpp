#include "push/push_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace pgb {
namespace {

const PushOptions& validated(const PushOptions& o) {
  o.validate();
  return o;
}

// Checked before the primitives are built: their radii come from the size.
const Vec3& validatedSize(const Vec3& size) {
  if (!(size.x() > 0 && size.y() > 0 && size.z() > 0) || !size.allFinite())
    throw InputError("object.size: expected 3 positive numbers");
  return size;
}

std::shared_ptr<const PrimitiveSet> primitivesFor(const PushOptions& options, const Vec3& size,
                                                  std::shared_ptr<const PrimitiveSet> given) {
  const PrimitiveKey key = primitiveKey(size, options);
  if (!given) return PrimitiveSet::shared(key);
  if (!(given->key() == key))
    throw std::invalid_argument("PushProblem: primitive set built for another object or options");
  return given;
}

// The integer range [lo, hi] of i in [0, n) where ok(i) holds; ok must hold on one
// interval (it is monotone on both ends). lo > hi when it holds nowhere.
template <class F>
std::pair<int, int> validRange(int n, F ok) {
  int lo = 0, hi = n - 1;
  while (lo < n && !ok(lo)) ++lo;
  while (hi >= lo && !ok(hi)) --hi;
  for (int i = lo; i <= hi; ++i)
    if (!ok(i)) throw std::logic_error("PushProblem: support range is not an interval");
  return {lo, hi};
}

// A float threshold t with (clearance < t) exactly when (clearance < x) for every float
// clearance: the least float >= x.
float rejectBelow(double x) {
  float t = static_cast<float>(x);
  if (static_cast<double>(t) < x) t = std::nextafter(t, std::numeric_limits<float>::infinity());
  return t;
}

}  // namespace

PushProblem::PushProblem(const PushOptions& options, const Vec3& size, int symmetry,
                         const Pose2& start, const SupportSpec& support,
                         const std::vector<CollisionObject>& world,
                         std::shared_ptr<const PrimitiveSet> primitives)
    : options_(validated(options)),
      object_size_(validatedSize(size)),
      symmetry_(symmetry),
      start_(start),
      support_(support),
      primitives_(primitivesFor(options_, size, std::move(primitives))) {
  if (symmetry != 1 && symmetry != 2 && symmetry != 4)
    throw InputError("object.symmetry: expected 1, 2 or 4, got " + std::to_string(symmetry));
  if (symmetry == 4 && std::abs(size.x() - size.y()) > 1e-9)
    throw InputError("object.symmetry: 4 needs a square footprint");
  sizeStates();
  buildEdges();
  const double h = options_.resolution_m;
  border_ = primitives_->border();
  GridFrame occ;
  occ.resolution_m = h;
  occ.origin_x = states_.origin_x - border_ * h, occ.origin_y = states_.origin_y - border_ * h;
  occ.nx = states_.nx + 2 * border_, occ.ny = states_.ny + 2 * border_;
  obstacles_ = rasterizeObstacles(world, support.id, support.top_z,
                                  support.top_z + size.z() + options_.layer_margin_m, occ);
  const int K = lattice().numHeadings();
  search_edges_.reserve(edges_.size());
  for (int k = 0; k < K; ++k)
    for (int s = 0; s < kNumPushSides; ++s)
      for (int p = 0; p < kNumPrimitives; ++p)
        search_edges_.push_back(searchEdge(k, s, static_cast<PrimitiveKind>(p), occ.nx));
}

void PushProblem::sizeStates() {
  const double h = options_.resolution_m, m = options_.support_margin_m;
  const Eigen::Vector2d lo = support_.min + Eigen::Vector2d(m, m);
  const Eigen::Vector2d hi = support_.max - Eigen::Vector2d(m, m);
  if (!(hi.x() > lo.x() && hi.y() > lo.y()))
    throw InputError("support: top face smaller than twice support_margin_m");
  states_.resolution_m = h;
  states_.origin_x = lo.x(), states_.origin_y = lo.y();
  states_.nx = static_cast<int>(std::floor((hi.x() - lo.x()) / h + 1e-9)) + 1;
  states_.ny = static_cast<int>(std::floor((hi.y() - lo.y()) / h + 1e-9)) + 1;
}

void PushProblem::buildEdges() {
  const Lattice& lat = lattice();
  const int K = lat.numHeadings();
  edges_.reserve(static_cast<std::size_t>(K) * kNumPushSides * kNumPrimitives);
  for (int k = 0; k < K; ++k)
    for (int s = 0; s < kNumPushSides; ++s)
      for (int p = 0; p < kNumPrimitives; ++p) {
        const Primitive& prim = lat.primitive(k, s, static_cast<PrimitiveKind>(p));
        edges_.push_back(
            {prim.di, prim.dj, lat.wrap(k + prim.dk), options_.sides[s] ? prim.length_m : -1.0});
      }
}

// The same tests as edgeTarget and edgeClear, with the support test as integer ranges
// (x = origin + i h is monotone in i, so each bound holds on an interval) and the swept cells
// as obstacle-grid offsets.
PushProblem::SearchEdge PushProblem::searchEdge(int k, int s, PrimitiveKind kind, int occ_nx) {
  const double h = options_.resolution_m, m = options_.support_margin_m;
  const int K = lattice().numHeadings();
  const EdgeInfo& e = edgeInfo(k, s, kind);
  const SweptRegion& r = swept(k, s, kind);
  SearchEdge se;
  const auto xr = validRange(states_.nx, [&](int ix) {
    const double x = states_.origin_x + ix * h;
    return ix + e.di >= 0 && ix + e.di < states_.nx &&
           !(x + r.com_min_x < support_.min.x() + m - 1e-9 ||
             x + r.com_max_x > support_.max.x() - m + 1e-9);
  });
  const auto yr = validRange(states_.ny, [&](int iy) {
    const double y = states_.origin_y + iy * h;
    return iy + e.dj >= 0 && iy + e.dj < states_.ny &&
           !(y + r.com_min_y < support_.min.y() + m - 1e-9 ||
             y + r.com_max_y > support_.max.y() - m + 1e-9);
  });
  se.ix_lo = xr.first, se.ix_hi = xr.second, se.iy_lo = yr.first, se.iy_hi = yr.second;
  if (e.length_m < 0) se.ix_lo = 0, se.ix_hi = -1;
  se.dstate = (e.dj * states_.nx + e.di) * K + (e.k_to - k);
  se.length_m = e.length_m;
  se.reach_thr = r.reach_m + 1e-6;
  if (r.discs.size() != 3) throw std::logic_error("PushProblem: expected 3 discs");
  for (int d = 0; d < 3; ++d) {
    se.disc_off[d] = r.discs[d].dy * occ_nx + r.discs[d].dx;
    se.disc_thr[d] = r.discs[d].radius_m + 1e-6;
  }
  se.probe_begin = static_cast<int>(search_probes_.size());
  for (const SweptRegion::Probe& q : r.probes)
    search_probes_.push_back({q.dy * occ_nx + q.dx, rejectBelow(q.reject_below_m)});
  se.probe_end = static_cast<int>(search_probes_.size());
  se.row_begin = static_cast<int>(search_rows_.size());
  for (const RowInterval& row : r.residual)
    search_rows_.push_back({row.dy * occ_nx + row.x0, row.x1 - row.x0 + 1});
  se.row_end = static_cast<int>(search_rows_.size());
  return se;
}

void PushProblem::coords(StateId s, int& ix, int& iy, int& k) const {
  const int K = numHeadings();
  k = s % K;
  const int c = s / K;
  ix = c % states_.nx, iy = c / states_.nx;
}

Pose2 PushProblem::pose(StateId s) const {
  int ix, iy, k;
  coords(s, ix, iy, k);
  const double h = states_.resolution_m;
  return {states_.origin_x + ix * h, states_.origin_y + iy * h, lattice().angle(k)};
}

StateId PushProblem::nearestState(const Pose2& p) const {
  const double h = states_.resolution_m;
  const int ix = static_cast<int>(std::lround((p.x - states_.origin_x) / h));
  const int iy = static_cast<int>(std::lround((p.y - states_.origin_y) / h));
  if (!states_.contains(ix, iy)) return -1;
  double a = std::fmod(p.theta, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  int best = 0;
  double err = 1e9;
  for (int k = 0; k < numHeadings(); ++k) {
    const double e = std::abs(wrapAngle(a - lattice().angle(k)));
    if (e < err) err = e, best = k;
  }
  return state(ix, iy, best);
}

std::vector<StateId> PushProblem::startStates() const {
  const StateId s0 = nearestState(start_);
  if (s0 < 0) return {};
  std::vector<StateId> out;
  for (int j = 0; j < symmetry_; ++j)
    out.push_back(s0 - s0 % numHeadings() +
                  lattice().wrap(s0 % numHeadings() + j * numHeadings() / symmetry_));
  return out;
}

bool PushProblem::edgeValid(StateId s, int side, PrimitiveKind p, StateId* to) const {
  int ix, iy, k;
  coords(s, ix, iy, k);
  const StateId t = edgeTarget(ix, iy, k, side, p);
  if (t < 0 || !edgeClear(ix, iy, k, side, p)) return false;
  if (to) *to = t;
  return true;
}

StateId PushProblem::edgeTarget(int ix, int iy, int k, int side, PrimitiveKind p) const {
  const EdgeInfo& e = edgeInfo(k, side, p);
  if (e.length_m < 0) return -1;
  const int jx = ix + e.di, jy = iy + e.dj;
  if (!states_.contains(jx, jy)) return -1;
  return (jy * states_.nx + jx) * numHeadings() + e.k_to;
}

void PushProblem::setSideMask(std::vector<std::uint8_t> mask) {
  if (!mask.empty() && mask.size() != static_cast<std::size_t>(numStates()))
    throw std::invalid_argument("PushProblem::setSideMask: expected one entry per state");
  side_mask_ = std::move(mask);
}

bool PushProblem::edgeClear(int ix, int iy, int k, int side, PrimitiveKind p) const {
  if (!sideAllowed(state(ix, iy, k), side)) return false;
  const SweptRegion& r = swept(k, side, p);
  // Centre of mass inside the top face shrunk by the margin along the whole path.
  const double h = states_.resolution_m, m = options_.support_margin_m;
  const double x = states_.origin_x + ix * h, y = states_.origin_y + iy * h;
  if (x + r.com_min_x < support_.min.x() + m - 1e-9 ||
      x + r.com_max_x > support_.max.x() - m + 1e-9 ||
      y + r.com_min_y < support_.min.y() + m - 1e-9 ||
      y + r.com_max_y > support_.max.y() - m + 1e-9)
    return false;
  const SearchEdge& e = searchEdges(lattice().wrap(k))[side * kNumPrimitives + static_cast<int>(p)];
  return obstacleFree(obstacleIndex(ix, iy), e);
}

std::size_t PushProblem::bytes() const {
  std::size_t b = sizeof(*this);
  b += obstacles_.occupied.capacity() + obstacles_.free_run.capacity() * 2 +
       obstacles_.clearance_m.capacity() * 4;
  b += edges_.capacity() * sizeof(EdgeInfo) + search_edges_.capacity() * sizeof(SearchEdge) +
       search_rows_.capacity() * sizeof(SearchRow) +
       search_probes_.capacity() * sizeof(SearchProbe) + side_mask_.capacity();
  // The primitive set may be shared by several problems; counted here in full.
  return b + primitives_->bytes();
}

PushProblem fromScene(const Scene& scene, const PushOptions& options,
                      std::shared_ptr<const PrimitiveSet> primitives) {
  return PushProblem(options, scene.object.size, scene.object.symmetry, scene.object.start,
                     scene.support, scene.world, std::move(primitives));
}

}  // namespace pgb
