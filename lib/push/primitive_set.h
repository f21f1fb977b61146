// PrimitiveSet: the scene-independent part of a pushing lattice — headings, motion
// primitives and their swept cells per (object heading, side, primitive). It depends
// only on PrimitiveKey (object footprint, hand box, turning radii, cell size, number of
// headings, path sampling step), so every PushProblem with the same key shares one set.
//
// A set is immutable once built, so any number of threads may read it. shared() keeps a
// process-wide cache of recently used sets (mutex-guarded; a set is built at most once
// per key while it stays cached); build() always builds a fresh one.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "push/lattice.h"
#include "push/push_model.h"
#include "push/push_options.h"
#include "push/swept_region.h"

namespace pgb {

/// Everything the primitives and swept cells depend on. Compared exactly (bitwise equal
/// doubles): a key either matches or the set is built anew.
struct PrimitiveKey {
  double resolution_m = 0.0;
  int num_headings = 0;
  double sample_spacing_m = 0.0;
  std::array<double, 2> radius_m = {0.0, 0.0};    ///< +-x sides, +-y sides
  double object_x = 0.0, object_y = 0.0;          ///< footprint extents
  double hand_depth_m = 0.0, hand_width_m = 0.0;  ///< both 0 when the hand check is off
  bool operator==(const PrimitiveKey& o) const;
  bool operator<(const PrimitiveKey& o) const;
};

/// The key of an object of `object_size` under `options` (validated beforehand).
PrimitiveKey primitiveKey(const Vec3& object_size, const PushOptions& options);

class PrimitiveSet {
 public:
  explicit PrimitiveSet(const PrimitiveKey& key);

  /// A new set, never cached.
  static std::shared_ptr<const PrimitiveSet> build(const PrimitiveKey& key);
  /// The cached set of `key`, built on first use. The cache holds the most recently used
  /// kCacheSize keys.
  static std::shared_ptr<const PrimitiveSet> shared(const PrimitiveKey& key);
  static constexpr std::size_t kCacheSize = 8;
  /// Drops every cached set (sets still held elsewhere stay valid).
  static void clearCache();

  const PrimitiveKey& key() const { return key_; }
  const Lattice& lattice() const { return lattice_; }
  const SweptRegion& swept(int k, int side, PrimitiveKind p) const {
    return swept_[(lattice_.wrap(k) * kNumPushSides + side) * kNumPrimitives + static_cast<int>(p)];
  }
  /// Largest |offset| of any swept cell from its start cell, + 1: the obstacle grid's
  /// margin around the state grid.
  int border() const { return border_; }
  /// Bytes held by the primitives and swept regions.
  std::size_t bytes() const;

 private:
  PrimitiveKey key_;
  Lattice lattice_;
  std::vector<SweptRegion> swept_;
  int border_ = 0;
};

}  // namespace pgb
