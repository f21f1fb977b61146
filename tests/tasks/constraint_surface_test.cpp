// The computed constraint surface (tasks/constraint_surface.h) against brute force: on a
// hand-made scene, every side sampled on a grid 2.5 times finer, each sample with many IK
// restarts from its own generator and no continuation from its neighbour. The graspable
// stretches found so must be the pieces the scene's context computed, within 1 cm; on a
// reachable surface (the paper's), by the checker that lets the held object overlap the world,
// and its occupied stretches must be where the geometry puts the obstacle.
#include "tasks/constraint_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/rng.h"
#include "scene/loader.h"
#include "tasks/context.h"

namespace pgb {
namespace {

const std::string kScene =
    std::string(PGB_SOURCE_DIR) + "/tests/tasks/computed_surface/corner.yaml";

struct Stretch {
  int side = 0;
  double lo = 0.0, hi = 0.0;
};

// Brute force: samples every step_m along each side, attempts IK problems each, kept when a
// solution passes `checker` (nullptr: the context's own, whole robot and held object).
std::vector<Stretch> bruteForce(const TaskContext& ctx, double step_m, int attempts,
                                const CollisionChecker* checker = nullptr) {
  const ComputedSurfaceSpec& spec = *ctx.scene().computed_surface;
  const VecX home = *ctx.scene().robot.home;
  KinematicsData data(ctx.model());
  std::vector<Stretch> out;
  for (size_t s = 0; s < spec.sides.size(); ++s) {
    const ConstraintSurface& side = spec.sides[s];
    bool open = false;
    for (double x = side.free_min.x(); x <= side.free_max.x() + 1e-9; x += step_m) {
      Iso3 pose = side.frame;
      pose.translation() += x * side.frame.linear().col(0);
      Rng rng(deriveSeed(77, "brute/" + side.name + "/" + std::to_string(x)));
      const bool ok = ctx.solveGrasp(pose, home, rng, data, attempts, checker).collision_free;
      if (ok && !open) out.push_back({static_cast<int>(s), x, x});
      if (ok) out.back().hi = x;
      open = ok;
    }
  }
  return out;
}

// The computed pieces of c against brute-force stretches: each piece is one stretch (ends
// within 1 cm), and each stretch at least 2 cm long is a piece.
void expectPiecesAreStretches(const ComputedSurface& c, const std::vector<Stretch>& brute) {
  const double tol = 0.01;
  std::vector<Stretch> wide;  // stretches at least 2 cm long: the grid cannot miss them
  for (const Stretch& b : brute)
    if (b.hi - b.lo >= 0.02) wide.push_back(b);
  ASSERT_FALSE(wide.empty());
  // Each computed piece is one brute-force stretch, ends within 1 cm ...
  for (size_t p = 0; p < c.pieces.size(); ++p) {
    const ConstraintSurface& piece = c.pieces[p];
    const auto it = std::find_if(brute.begin(), brute.end(), [&](const Stretch& b) {
      return b.side == c.piece_side[p] && std::abs(b.lo - piece.free_min.x()) <= tol &&
             std::abs(b.hi - piece.free_max.x()) <= tol;
    });
    EXPECT_NE(it, brute.end()) << piece.name << " [" << piece.free_min.x() << ", "
                               << piece.free_max.x() << "]";
  }
  // ... and each wide brute-force stretch is a computed piece.
  for (const Stretch& b : wide) {
    bool found = false;
    for (size_t p = 0; p < c.pieces.size(); ++p)
      found |= c.piece_side[p] == b.side && std::abs(b.lo - c.pieces[p].free_min.x()) <= tol &&
               std::abs(b.hi - c.pieces[p].free_max.x()) <= tol;
    EXPECT_TRUE(found) << "side " << b.side << " [" << b.lo << ", " << b.hi << "]";
  }
  // The summed length is the pieces' sample count times the step.
  double length = 0.0;
  for (const ConstraintSurface& piece : c.pieces) length += pieceLength(piece, 0.01);
  EXPECT_NEAR(c.length_m, length, 1e-9);
}

TEST(ComputedSurface, EqualsTheEdgeStretchesFoundByBruteForceIk) {
  const TaskContext ctx(loadScene(kScene), ContextOptions{});
  const ComputedSurface& c = ctx.computedSurface();
  ASSERT_FALSE(c.pieces.empty());
  EXPECT_EQ(c.kind, SurfaceKind::Graspable);  // the scene does not say
  EXPECT_TRUE(c.occupied().empty());
  // The scene's constraint is the computed pieces.
  ASSERT_EQ(ctx.scene().constraint.size(), c.pieces.size());
  // The mug splits the near edge: two pieces there; the left edge is out of reach.
  EXPECT_EQ(std::count(c.piece_side.begin(), c.piece_side.end(), 0), 2);
  EXPECT_EQ(std::count(c.piece_side.begin(), c.piece_side.end(), 2), 0);
  expectPiecesAreStretches(c, bruteForce(ctx, 0.004, 24));
}

// near_box.yaml: a box on the near edge, over free coordinates (0.23, 0.57) m of it (the
// scene file's comment gives the geometry).
TEST(ComputedSurface, AReachableSurfaceRunsThroughTheBoxAGraspableOneDoesNot) {
  const Scene scene =
      loadScene(std::string(PGB_SOURCE_DIR) + "/tests/tasks/computed_surface/near_box.yaml");
  ASSERT_TRUE(scene.computed_surface);
  EXPECT_EQ(scene.computed_surface->kind, SurfaceKind::Reachable);  // the scene's own
  const TaskContext reach(scene, ContextOptions{});
  ContextOptions graspable_options;
  graspable_options.surface = SurfaceKind::Graspable;  // a config's override
  const TaskContext grasp(scene, graspable_options);
  ASSERT_NE(reach.reachChecker(), nullptr);
  EXPECT_EQ(grasp.reachChecker(), nullptr);
  EXPECT_EQ(reach.surfaceKind(), SurfaceKind::Reachable);
  EXPECT_EQ(grasp.surfaceKind(), SurfaceKind::Graspable);
  const ComputedSurface& r = reach.computedSurface();
  const ComputedSurface& g = grasp.computedSurface();

  constexpr double kBoxLo = 0.23, kBoxHi = 0.57, kTol = 0.01;
  // Along the near side (side 0), sample by sample: where the book meets the box, a
  // reachable sample is occupied by the box and no graspable sample exists; away from it,
  // nothing is occupied.
  int inside = 0, inside_reachable = 0;
  for (const SideSample& s : r.samples) {
    if (s.side != 0) continue;
    if (s.free > kBoxLo + kTol && s.free < kBoxHi - kTol) {
      ++inside;
      if (!s.on_surface) continue;
      ++inside_reachable;
      EXPECT_EQ(s.occupied_by, std::vector<std::string>{"box"}) << "free " << s.free;
      EXPECT_FALSE(s.graspable());
    } else if (s.free < kBoxLo - kTol || s.free > kBoxHi + kTol) {
      EXPECT_TRUE(s.occupied_by.empty()) << "free " << s.free;
    }
  }
  for (const SideSample& s : g.samples)
    if (s.side == 0 && s.free > kBoxLo + kTol && s.free < kBoxHi - kTol) {
      EXPECT_FALSE(s.on_surface) << "free " << s.free;
    }
  // The arm reaches over the whole stretch: the reachable surface has it (one stretch, its
  // ends within 1 cm of the geometry's), the graspable one is cut there.
  EXPECT_EQ(inside_reachable, inside);
  const std::vector<OccupiedStretch> occupied = r.occupied();
  ASSERT_EQ(occupied.size(), 1u);
  EXPECT_EQ(r.piece_side[occupied[0].piece], 0);
  EXPECT_NEAR(occupied[0].free_min, kBoxLo, kTol);
  EXPECT_NEAR(occupied[0].free_max, kBoxHi, kTol);
  EXPECT_EQ(occupied[0].bodies, std::vector<std::string>{"box"});
  EXPECT_GT(r.length_m, g.length_m + (kBoxHi - kBoxLo) - 2 * kTol);
  EXPECT_EQ(std::count(g.piece_side.begin(), g.piece_side.end(), 0), 2);
  EXPECT_EQ(std::count(r.piece_side.begin(), r.piece_side.end(), 0), 1);

  // Each kind's pieces are what brute-force IK finds with that kind's checker.
  expectPiecesAreStretches(r, bruteForce(reach, 0.004, 24, reach.reachChecker()));
  expectPiecesAreStretches(g, bruteForce(grasp, 0.004, 24));
}

// The gap search: the same scene without it (gap_ik_attempts 0: each sample continued from
// the previous one along the side, then ik_attempts restarts) and with the default 64. The
// search only adds samples, and on book_06 it closes the two 1 cm gaps of the near edge that
// IK noise made: every sample left between two pieces of one side is then blocked by a body
// of the world (the mug), not by the robot against itself.
TEST(ComputedSurface, TheGapSearchKeepsEverySampleAndLeavesOnlyGapsTheWorldMakes) {
  Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_06.yaml");
  ASSERT_TRUE(scene.computed_surface);
  ASSERT_EQ(scene.computed_surface->gap_ik_attempts, 64);
  Scene little = scene;
  little.computed_surface->gap_ik_attempts = 0;
  const TaskContext full(scene, ContextOptions{});
  const TaskContext less(little, ContextOptions{});
  const ComputedSurface& a = full.computedSurface();
  const ComputedSurface& b = less.computedSurface();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  int added = 0;
  for (size_t i = 0; i < a.samples.size(); ++i) {
    if (b.samples[i].on_surface) {
      EXPECT_TRUE(a.samples[i].on_surface) << i;
    }
    added += a.samples[i].on_surface && !b.samples[i].on_surface;
  }
  EXPECT_GT(added, 0);
  EXPECT_LT(a.pieces.size(), b.pieces.size());
  std::vector<std::string> bodies;
  for (const CollisionObject& o : scene.world) bodies.push_back(o.id);
  for (size_t p = 0; p + 1 < a.pieces.size(); ++p) {
    if (a.piece_side[p] != a.piece_side[p + 1]) continue;
    for (const SideSample& s : a.samples) {
      if (s.side != a.piece_side[p] || s.free <= a.pieces[p].free_max.x() + 1e-9 ||
          s.free >= a.pieces[p + 1].free_min.x() - 1e-9)
        continue;
      ASSERT_FALSE(s.on_surface);
      bool world = false;
      for (const std::string& pair : s.blocking)
        for (const std::string& id : bodies) world |= pair.find(id) != std::string::npos;
      EXPECT_TRUE(world) << "side " << s.side << " at " << s.free;
    }
  }
}

TEST(ComputedSurface, AHandEnteredSurfaceIsKeptAsWritten) {
  const Scene scene =
      loadScene(std::string(PGB_SOURCE_DIR) + "/tests/tasks/bad_seeds/scene/book_01.yaml");
  ASSERT_FALSE(scene.computed_surface);
  const TaskContext ctx(scene, ContextOptions{});
  EXPECT_TRUE(ctx.computedSurface().pieces.empty());
  ASSERT_EQ(ctx.scene().constraint.size(), 1u);
  EXPECT_EQ(ctx.scene().constraint[0].name, "edge_0");
}

}  // namespace
}  // namespace pgb
