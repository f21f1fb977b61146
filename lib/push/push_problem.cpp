#include "push/push_problem.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace pgb {
namespace {

std::array<double, 2> radii(const Vec3& size, const PushOptions& o) {
  return {turningRadius(size, PushSide::PosX, o), turningRadius(size, PushSide::PosY, o)};
}

const PushOptions& validated(const PushOptions& o) {
  o.validate();
  return o;
}

// Checked before the lattice is built: its radii come from the size.
const Vec3& validatedSize(const Vec3& size) {
  if (!(size.x() > 0 && size.y() > 0 && size.z() > 0) || !size.allFinite())
    throw InputError("object.size: expected 3 positive numbers");
  return size;
}

}  // namespace

PushProblem::PushProblem(const PushOptions& options, const Vec3& size, int symmetry,
                         const Pose2& start, const SupportSpec& support,
                         const std::vector<CollisionObject>& world)
    : options_(validated(options)),
      object_size_(validatedSize(size)),
      symmetry_(symmetry),
      start_(start),
      support_(support),
      lattice_(options.resolution_m, options.num_headings, radii(size, options),
               options.sample_spacing_m) {
  if (symmetry != 1 && symmetry != 2 && symmetry != 4)
    throw InputError("object.symmetry: expected 1, 2 or 4, got " + std::to_string(symmetry));
  if (symmetry == 4 && std::abs(size.x() - size.y()) > 1e-9)
    throw InputError("object.symmetry: 4 needs a square footprint");
  const double h = options_.resolution_m, m = options_.support_margin_m;
  const Eigen::Vector2d lo = support.min + Eigen::Vector2d(m, m);
  const Eigen::Vector2d hi = support.max - Eigen::Vector2d(m, m);
  if (!(hi.x() > lo.x() && hi.y() > lo.y()))
    throw InputError("support: top face smaller than twice support_margin_m");
  states_.resolution_m = h;
  states_.origin_x = lo.x(), states_.origin_y = lo.y();
  states_.nx = static_cast<int>(std::floor((hi.x() - lo.x()) / h + 1e-9)) + 1;
  states_.ny = static_cast<int>(std::floor((hi.y() - lo.y()) / h + 1e-9)) + 1;

  const Eigen::Vector2d hand = options_.handEnabled()
                                   ? Eigen::Vector2d(options_.hand_depth_m, options_.hand_width_m)
                                   : Eigen::Vector2d::Zero();
  const int K = lattice_.numHeadings();
  swept_.resize(static_cast<std::size_t>(K) * kNumPushSides * kNumPrimitives);
  edges_.reserve(swept_.size());
  for (int k = 0; k < K; ++k)
    for (int s = 0; s < kNumPushSides; ++s)
      for (int p = 0; p < kNumPrimitives; ++p) {
        SweptRegion& r = swept_[(k * kNumPushSides + s) * kNumPrimitives + p];
        const Primitive& prim = lattice_.primitive(k, s, static_cast<PrimitiveKind>(p));
        r = sweepPrimitive(prim, lattice_.radius(s), s, size, hand, h);
        edges_.push_back({prim.di, prim.dj, lattice_.wrap(k + prim.dk),
                          options_.sides[s] ? prim.length_m : -1.0});
        for (const auto& row : r.rows)
          border_ = std::max({border_, std::abs(row.dy), std::abs(row.x0), std::abs(row.x1)});
      }
  border_ += 1;
  GridFrame occ;
  occ.resolution_m = h;
  occ.origin_x = states_.origin_x - border_ * h, occ.origin_y = states_.origin_y - border_ * h;
  occ.nx = states_.nx + 2 * border_, occ.ny = states_.ny + 2 * border_;
  obstacles_ = rasterizeObstacles(world, support.id, support.top_z,
                                  support.top_z + size.z() + options_.layer_margin_m, occ);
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
  return {states_.origin_x + ix * h, states_.origin_y + iy * h, lattice_.angle(k)};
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
    const double e = std::abs(wrapAngle(a - lattice_.angle(k)));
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
                  lattice_.wrap(s0 % numHeadings() + j * numHeadings() / symmetry_));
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
  const GridFrame& g = obstacles_.frame;
  const int ox = ix + border_, oy = iy + border_;
  if (obstacles_.clearance_m[g.index(ox, oy)] > r.reach_m + 1e-6) return true;
  bool clear = true;
  for (const SweptRegion::Disc& d : r.discs)
    clear = clear && obstacles_.clearance_m[g.index(ox + d.dx, oy + d.dy)] > d.radius_m + 1e-6;
  if (clear) return true;
  const std::uint16_t* run = obstacles_.free_run.data() + g.index(ox, oy);
  for (const RowInterval& row : r.rows)
    if (run[row.dy * g.nx + row.x0] < row.x1 - row.x0 + 1) return false;
  return true;
}

std::size_t PushProblem::bytes() const {
  std::size_t b = sizeof(*this);
  b += obstacles_.occupied.capacity() + obstacles_.free_run.capacity() * 2 +
       obstacles_.clearance_m.capacity() * 4;
  for (const auto& r : swept_) b += sizeof(r) + r.rows.capacity() * sizeof(RowInterval);
  for (int k = 0; k < numHeadings(); ++k)
    for (int s = 0; s < 2; ++s)
      for (int p = 0; p < kNumPrimitives; ++p)
        b += sizeof(Primitive) +
             lattice_.primitive(k, s, static_cast<PrimitiveKind>(p)).samples.capacity() *
                 sizeof(Eigen::Vector3d);
  return b;
}

PushProblem fromScene(const Scene& scene, const PushOptions& options) {
  return PushProblem(options, scene.object.size, scene.object.symmetry, scene.object.start,
                     scene.support, scene.world);
}

}  // namespace pgb
