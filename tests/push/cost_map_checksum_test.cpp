// Regression guard for the reconfiguration cost map: a 64-bit FNV-1a digest of everything
// the search produces (cost-to-come bits, parents, parent edges, reachable count, largest
// cost), of the start-cost map's lattice values and of sampled interpolated values and
// gradients, of every edge's validity from every state, and of the primitives and swept
// regions, for the nine bundled book scenes and variants of the benchmark scene.
//
// Where the expected digests come from. The benchmark scene's variants ("bench*") were
// recorded by the implementation before the search, the swept regions and the
// rasterisation were optimised (commit 70b688d), so for them the test compares the optimised
// code with that earlier one. The nine book scenes' digests were recorded again by the
// optimised search each time the scenes were remade (book_04 and book_08 in ceaa4da by the
// earlier search; all nine in 3333cb6 and 28b3cef by the current one): for them the test is
// a regression guard of the code as it is, not a check against another implementation. Any
// change of a result, however small, changes them.
// A change that is meant to alter results must update the table (the test prints the
// actual digests; PGB_PRINT_CHECKSUMS=1 prints them all).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "fixtures.h"
#include "push/cost_to_come.h"
#include "push/start_cost_map.h"
#include "scene/loader.h"

namespace pgb {
namespace {

struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const T& v) {
    bytes(&v, sizeof(v));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    add(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
};

struct Digests {
  std::uint64_t search, map, edges, swept;
};

Digests digestOf(const PushProblem& pb) {
  Digests out{};
  const CostToCome ctc = computeCostToCome(pb);
  Digest s;
  s.add(static_cast<int>(ctc.status));
  s.vec(ctc.cost);
  s.vec(ctc.parent);
  s.vec(ctc.parent_edge);
  s.add(ctc.reachable);
  s.add(ctc.max_cost);
  out.search = s.h;

  const StartCostMap map(pb, ctc);
  Digest m;
  const GridFrame& g = pb.states();
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      for (int k = 0; k < pb.numHeadings(); ++k) m.add(map.latticeValue(ix, iy, k));
  for (int i = 0; i < 4000; ++i) {
    // Deterministic poses over and around the lattice, at arbitrary headings.
    const double fx = -0.1 + 1.2 * ((i * 7919) % 4001) / 4000.0;
    const double fy = -0.1 + 1.2 * ((i * 104729) % 3989) / 3988.0;
    const Pose2 p{g.origin_x + fx * (g.nx - 1) * g.resolution_m,
                  g.origin_y + fy * (g.ny - 1) * g.resolution_m, -7.0 + 0.0037 * i};
    Eigen::Vector3d grad;
    m.add(map.value(p, &grad));
    m.add(grad.x()), m.add(grad.y()), m.add(grad.z());
    m.add(map.reachable(p));
  }
  out.map = m.h;

  Digest e;
  for (StateId u = 0; u < pb.numStates(); ++u)
    for (int side = 0; side < kNumPushSides; ++side)
      for (int p = 0; p < kNumPrimitives; ++p) {
        StateId v = -2;
        const bool ok = pb.edgeValid(u, side, static_cast<PrimitiveKind>(p), &v);
        e.add(ok);
        if (ok) e.add(v);
      }
  out.edges = e.h;

  Digest w;
  for (int k = 0; k < pb.numHeadings(); ++k)
    for (int side = 0; side < kNumPushSides; ++side)
      for (int p = 0; p < kNumPrimitives; ++p) {
        const PrimitiveKind kind = static_cast<PrimitiveKind>(p);
        const Primitive& prim = pb.lattice().primitive(k, side, kind);
        w.add(prim.di), w.add(prim.dj), w.add(prim.dk), w.add(prim.length_m);
        for (const auto& q : prim.samples) w.add(q.x()), w.add(q.y()), w.add(q.z());
        const SweptRegion& r = pb.swept(k, side, kind);
        for (const auto& row : r.rows) w.add(row.dy), w.add(row.x0), w.add(row.x1);
        w.add(r.reach_m);
        for (const auto& d : r.discs) w.add(d.dx), w.add(d.dy), w.add(d.radius_m);
        w.add(r.com_min_x), w.add(r.com_max_x), w.add(r.com_min_y), w.add(r.com_max_y);
        const PushProblem::EdgeInfo& info = pb.edgeInfo(k, side, kind);
        w.add(info.di), w.add(info.dj), w.add(info.k_to), w.add(info.length_m);
      }
  out.swept = w.h;
  return out;
}

// The provenance of each entry is in the header comment.
const std::map<std::string, Digests>& expected() {
  static const std::map<std::string, Digests> table = {
      {"bench",
       {0x3df8f1b72faf0947ull, 0x81f99aeff83f5506ull, 0xb83935dd0f49c50full,
        0x0a7ff5d80bc22393ull}},
      {"bench_k24",
       {0x8325179b4ccf97afull, 0x7df55a520a740dfbull, 0x0e4e12037d476689ull,
        0x7e6fc94c01ab6587ull}},
      {"bench_no_hand",
       {0x2a81f6c39f514952ull, 0x09f7a83cbc580f9dull, 0x6e899478c4cf0f67ull,
        0x3781d8d1fcf4207full}},
      {"bench_side_mask",
       {0xcaed03aeb0a922a6ull, 0xaba87dbec60f44c6ull, 0x88a91d4db6fe30ddull,
        0x0a7ff5d80bc22393ull}},
      {"bench_symmetry2",
       {0xc2d5aba373e6bdceull, 0x99364f7920f0fc75ull, 0xb83935dd0f49c50full,
        0x0a7ff5d80bc22393ull}},
      {"bench_two_sides_r025",
       {0x6da2acb1888bc652ull, 0x4c9615c1e4d997dcull, 0x5b5ae8ee66aadc63ull,
        0x54fc95bceefb48b3ull}},
      {"book_01",
       {0x60a1af83eccadf80ull, 0xe4065ac3a0b8b444ull, 0xfa7d06b49d628eb3ull,
        0x68e835a0247eeff7ull}},
      {"book_02",
       {0x92d936d07792a144ull, 0xcc83dc11abcc371eull, 0xfa7d06b49d628eb3ull,
        0x68e835a0247eeff7ull}},
      {"book_03",
       {0x2031554dda4af6fdull, 0x56b88c357d42f716ull, 0xc9fd65ebca883d6full,
        0x68e835a0247eeff7ull}},
      {"book_04",
       {0x16040152d6a4a51dull, 0x4c2ce3cf3a269d6aull, 0x98c732e083126867ull,
        0x68e835a0247eeff7ull}},
      {"book_05",
       {0xa2ca339803b8af95ull, 0x7ec8a1565085e761ull, 0xb9d0a297d8491dc7ull,
        0x68e835a0247eeff7ull}},
      {"book_06",
       {0x4aa13b44fc9eebd5ull, 0x0883fe4660773e61ull, 0x47556d39eea32fa3ull,
        0x68e835a0247eeff7ull}},
      {"book_07",
       {0xd1bd7d6eda180a66ull, 0x3ac8b7532ac55a59ull, 0x8c9b13ee317f51d7ull,
        0x68e835a0247eeff7ull}},
      {"book_08",
       {0x2a9162a08c32e207ull, 0xd81d8ef913b8994aull, 0x3a3a0d9524f88dfbull,
        0x68e835a0247eeff7ull}},
      {"book_09",
       {0x610f0e57667873e9ull, 0x6f19c67dc2a701daull, 0xde30668903f65223ull,
        0x68e835a0247eeff7ull}},
  };
  return table;
}

void check(const std::string& name, const PushProblem& pb) {
  const Digests d = digestOf(pb);
  const bool print = std::getenv("PGB_PRINT_CHECKSUMS") != nullptr;
  char line[256];
  std::snprintf(line, sizeof line,
                "      {\"%s\", {0x%016llxull, 0x%016llxull, 0x%016llxull, 0x%016llxull}},",
                name.c_str(), static_cast<unsigned long long>(d.search),
                static_cast<unsigned long long>(d.map), static_cast<unsigned long long>(d.edges),
                static_cast<unsigned long long>(d.swept));
  if (print) std::printf("%s\n", line);
  const auto it = expected().find(name);
  ASSERT_NE(it, expected().end()) << "no expected digests for " << name << "; actual:\n" << line;
  EXPECT_EQ(d.search, it->second.search) << name << " (search); actual:\n" << line;
  EXPECT_EQ(d.map, it->second.map) << name << " (start-cost map); actual:\n" << line;
  EXPECT_EQ(d.edges, it->second.edges) << name << " (edge validity); actual:\n" << line;
  EXPECT_EQ(d.swept, it->second.swept) << name << " (primitives, swept cells); actual:\n" << line;
}

class BookSceneChecksum : public ::testing::TestWithParam<int> {};

TEST_P(BookSceneChecksum, Unchanged) {
  char file[64];
  std::snprintf(file, sizeof file, "book_%02d", GetParam());
  const Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/" + file + ".yaml");
  check(file, fromScene(scene, PushOptions()));
}

INSTANTIATE_TEST_SUITE_P(Scenes, BookSceneChecksum, ::testing::Range(1, 10));

TEST(CostMapChecksum, BenchmarkSceneVariants) {
  const Scene book = test::bookScene();
  check("bench", fromScene(book, PushOptions()));
  PushOptions no_hand;
  no_hand.hand_depth_m = no_hand.hand_width_m = 0.0;
  check("bench_no_hand", fromScene(book, no_hand));
  PushOptions two_sides;
  two_sides.sides = {true, false, true, false};
  two_sides.turning_radius_m = 0.25;
  check("bench_two_sides_r025", fromScene(book, two_sides));
  PushOptions k24;
  k24.num_headings = 24;
  check("bench_k24", fromScene(book, k24));
  Scene sym = book;
  sym.object.symmetry = 2;
  check("bench_symmetry2", fromScene(sym, PushOptions()));
  PushProblem masked = fromScene(book, PushOptions());
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(masked.numStates()));
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = static_cast<std::uint8_t>((i * 37) % 16);
  masked.setSideMask(mask);
  check("bench_side_mask", masked);
}

}  // namespace
}  // namespace pgb
