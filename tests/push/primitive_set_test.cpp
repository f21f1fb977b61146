#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "fixtures.h"
#include "push/cost_to_come.h"

namespace pgb {
namespace {

const Vec3 kBook(0.24, 0.18, 0.03);

TEST(PrimitiveSet, SharedPerKey) {
  PrimitiveSet::clearCache();
  const PushOptions o;
  const auto a = PrimitiveSet::shared(primitiveKey(kBook, o));
  EXPECT_EQ(a, PrimitiveSet::shared(primitiveKey(kBook, o)));
  // The height does not enter the key: same footprint, same set.
  EXPECT_EQ(a, PrimitiveSet::shared(primitiveKey(Vec3(0.24, 0.18, 0.05), o)));
  PushOptions narrow = o;
  narrow.hand_width_m = 0.06;
  EXPECT_NE(a, PrimitiveSet::shared(primitiveKey(kBook, narrow)));
  EXPECT_NE(a, PrimitiveSet::build(primitiveKey(kBook, o)));
  // Scenes with the same object share the set.
  const PushProblem p1 = fromScene(test::bookScene(), o);
  const PushProblem p2 = fromScene(test::tableScene(), o);
  EXPECT_EQ(p1.primitives(), p2.primitives());
  EXPECT_EQ(p1.primitives(), a);
}

TEST(PrimitiveSet, DisabledHandIsOneKey) {
  PushOptions a, b;
  a.hand_depth_m = 0.0;
  b.hand_width_m = 0.0;
  EXPECT_EQ(primitiveKey(kBook, a).hand_depth_m, 0.0);
  EXPECT_EQ(primitiveKey(kBook, a).hand_width_m, 0.0);
  EXPECT_FALSE(primitiveKey(kBook, a) == primitiveKey(kBook, PushOptions()));
}

TEST(PrimitiveSet, CacheIsBounded) {
  PrimitiveSet::clearCache();
  const auto first = PrimitiveSet::shared(primitiveKey(kBook, PushOptions()));
  for (std::size_t i = 0; i < PrimitiveSet::kCacheSize; ++i) {
    PushOptions o;
    o.turning_radius_m = 0.3 + 0.01 * static_cast<double>(i);
    PrimitiveSet::shared(primitiveKey(kBook, o));
  }
  // Evicted: a new set is built, the old one stays valid for its holders.
  const auto again = PrimitiveSet::shared(primitiveKey(kBook, PushOptions()));
  EXPECT_NE(first, again);
  EXPECT_EQ(first->border(), again->border());
}

TEST(PrimitiveSet, ConcurrentCallersGetOneSet) {
  PrimitiveSet::clearCache();
  const PrimitiveKey key = primitiveKey(kBook, PushOptions());
  std::vector<std::shared_ptr<const PrimitiveSet>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = PrimitiveSet::shared(key); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_EQ(g, got[0]);
}

TEST(PrimitiveSet, FreshAndSharedSetsGiveTheSameSearch) {
  const Scene scene = test::bookScene();
  const PushOptions o;
  const PushProblem shared = fromScene(scene, o);
  const PushProblem fresh = fromScene(scene, o, PrimitiveSet::build(primitiveKey(kBook, o)));
  EXPECT_NE(shared.primitives(), fresh.primitives());
  const CostToCome a = computeCostToCome(shared), b = computeCostToCome(fresh);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.parent_edge, b.parent_edge);
}

TEST(PrimitiveSet, WrongKeyIsRejected) {
  PushOptions other;
  other.num_headings = 24;
  EXPECT_THROW(
      fromScene(test::bookScene(), PushOptions(), PrimitiveSet::build(primitiveKey(kBook, other))),
      std::invalid_argument);
}

}  // namespace
}  // namespace pgb
