#include "push/primitive_set.h"

#include <algorithm>
#include <cstdlib>
#include <list>
#include <mutex>
#include <tuple>
#include <utility>

namespace pgb {
namespace {

auto tie(const PrimitiveKey& k) {
  return std::tie(k.resolution_m, k.num_headings, k.sample_spacing_m, k.radius_m, k.object_x,
                  k.object_y, k.hand_depth_m, k.hand_width_m);
}

// Most recently used first.
struct Cache {
  std::mutex mutex;
  std::list<std::pair<PrimitiveKey, std::shared_ptr<const PrimitiveSet>>> sets;
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

bool PrimitiveKey::operator==(const PrimitiveKey& o) const { return tie(*this) == tie(o); }
bool PrimitiveKey::operator<(const PrimitiveKey& o) const { return tie(*this) < tie(o); }

PrimitiveKey primitiveKey(const Vec3& size, const PushOptions& o) {
  PrimitiveKey k;
  k.resolution_m = o.resolution_m;
  k.num_headings = o.num_headings;
  k.sample_spacing_m = o.sample_spacing_m;
  k.radius_m = {turningRadius(size, PushSide::PosX, o), turningRadius(size, PushSide::PosY, o)};
  k.object_x = size.x(), k.object_y = size.y();
  if (o.handEnabled()) k.hand_depth_m = o.hand_depth_m, k.hand_width_m = o.hand_width_m;
  return k;
}

PrimitiveSet::PrimitiveSet(const PrimitiveKey& key)
    : key_(key), lattice_(key.resolution_m, key.num_headings, key.radius_m, key.sample_spacing_m) {
  const Vec3 size(key.object_x, key.object_y, 0.0);
  const Eigen::Vector2d hand(key.hand_depth_m, key.hand_width_m);
  const int K = lattice_.numHeadings();
  swept_.reserve(static_cast<std::size_t>(K) * kNumPushSides * kNumPrimitives);
  CellDistances distances;
  for (int k = 0; k < K; ++k)
    for (int s = 0; s < kNumPushSides; ++s)
      for (int p = 0; p < kNumPrimitives; ++p) {
        const Primitive& prim = lattice_.primitive(k, s, static_cast<PrimitiveKind>(p));
        swept_.push_back(
            sweepPrimitive(prim, lattice_.radius(s), s, size, hand, key.resolution_m, distances));
        for (const auto& row : swept_.back().rows)
          border_ = std::max({border_, std::abs(row.dy), std::abs(row.x0), std::abs(row.x1)});
      }
  border_ += 1;
}

std::shared_ptr<const PrimitiveSet> PrimitiveSet::build(const PrimitiveKey& key) {
  return std::make_shared<const PrimitiveSet>(key);
}

std::shared_ptr<const PrimitiveSet> PrimitiveSet::shared(const PrimitiveKey& key) {
  Cache& c = cache();
  // Built under the lock: concurrent callers with the same key wait for one build.
  std::lock_guard<std::mutex> lock(c.mutex);
  for (auto it = c.sets.begin(); it != c.sets.end(); ++it)
    if (it->first == key) {
      c.sets.splice(c.sets.begin(), c.sets, it);
      return c.sets.front().second;
    }
  c.sets.emplace_front(key, build(key));
  if (c.sets.size() > kCacheSize) c.sets.pop_back();
  return c.sets.front().second;
}

void PrimitiveSet::clearCache() {
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  c.sets.clear();
}

std::size_t PrimitiveSet::bytes() const {
  std::size_t b = sizeof(*this);
  for (const auto& r : swept_)
    b += sizeof(r) + r.rows.capacity() * sizeof(RowInterval) +
         r.discs.capacity() * sizeof(SweptRegion::Disc) +
         r.probes.capacity() * sizeof(SweptRegion::Probe) +
         r.residual.capacity() * sizeof(RowInterval);
  for (int k = 0; k < lattice_.numHeadings(); ++k)
    for (int s = 0; s < 2; ++s)
      for (int p = 0; p < kNumPrimitives; ++p)
        b += sizeof(Primitive) +
             lattice_.primitive(k, s, static_cast<PrimitiveKind>(p)).samples.capacity() *
                 sizeof(Eigen::Vector3d);
  return b;
}

}  // namespace pgb
