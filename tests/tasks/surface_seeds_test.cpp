// The constraint surface's samples, seed files, the push tool pose and the arm's reach
// bound, and the transport problem's free start, on book_01.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "book_context.h"
#include "chomp/start_constraint.h"
#include "core/error.h"
#include "robot/kinematics.h"
#include "tasks/push_arm.h"
#include "tasks/seeds.h"
#include "tasks/surface.h"
#include "tasks/transport.h"

namespace pgb {
namespace {

TEST(Surface, SamplesLieOnTheConstraintSurface) {
  // The loader's test scene has two edges of different lengths.
  const Scene scene = loadScene(std::string(PGB_SOURCE_DIR) + "/tests/scene/good/book.yaml");
  ASSERT_EQ(scene.constraint.size(), 2u);
  Rng rng(3);
  int counts[2] = {0, 0};
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const SurfacePoint p = sampleSurface(scene, rng);
    ++counts[p.surface];
    const ConstraintSurface& c = scene.constraint[static_cast<size_t>(p.surface)];
    const Vec6 e = pose6(c.frame.inverse() * surfacePose(scene, p));
    for (int k = 0; k < 6; ++k) {
      if (c.select[static_cast<size_t>(k)]) {
        EXPECT_NEAR(e[k], 0.0, 1e-12);
      }
    }
    EXPECT_GE(p.free.x(), c.free_min.x());
    EXPECT_LE(p.free.x(), c.free_max.x());
  }
  // Pieces are drawn in proportion to the length of their free range (binomial, 4 sigma).
  const double l0 = scene.constraint[0].free_max.x() - scene.constraint[0].free_min.x();
  const double l1 = scene.constraint[1].free_max.x() - scene.constraint[1].free_min.x();
  const double p0 = l0 / (l0 + l1);
  EXPECT_NEAR(counts[0] / double(n), p0, 4 * std::sqrt(p0 * (1 - p0) / n));
}

TEST(Surface, PlanarProjectionOfAFlatPose) {
  const Pose2 p = planarOf(makePose(0.3, -0.2, 0.9, 0, 0, 2.5));
  EXPECT_DOUBLE_EQ(p.x, 0.3);
  EXPECT_DOUBLE_EQ(p.y, -0.2);
  EXPECT_NEAR(p.theta, 2.5, 1e-12);
}

// Seeds start on the surface holding the object there, collision-free, and reload exactly.
TEST(Seeds, SampledStartsHoldTheObjectOnTheSurfaceAndRoundTrip) {
  const TaskContext& ctx = testing::bookContext();
  const SeedSet set = sampleSeeds(ctx, 3, 5);
  ASSERT_EQ(set.seeds.size(), 3u);
  KinematicsData data(ctx.model());
  for (const Seed& s : set.seeds) {
    const Iso3 o = ctx.objectPose(s.start, data);
    const Iso3 want = surfacePose(ctx.scene(), s.point);
    EXPECT_LT((o.translation() - want.translation()).norm(), 1e-3);
    EXPECT_FALSE(ctx.checker().check(s.start, data).collision);
    EXPECT_TRUE(ctx.model().withinLimits(s.start));
  }
  const std::string path = std::string(PGB_BINARY_DIR) + "/seeds_roundtrip.yaml";
  writeSeeds(set, path);
  const SeedSet back = loadSeeds(path, ctx);
  ASSERT_EQ(back.seeds.size(), set.seeds.size());
  for (size_t i = 0; i < set.seeds.size(); ++i) {
    EXPECT_EQ(back.seeds[i].start, set.seeds[i].start);
    EXPECT_EQ(back.seeds[i].point.free, set.seeds[i].point.free);
  }
  EXPECT_EQ(back.goal, set.goal);
  // Same master seed, same seeds.
  EXPECT_EQ(sampleSeeds(ctx, 3, 5).seeds[2].start, set.seeds[2].start);
  std::remove(path.c_str());
}

TEST(Seeds, MalformedSeedFileIsNamed) {
  const TaskContext& ctx = testing::bookContext();
  const std::string path = std::string(PGB_BINARY_DIR) + "/seeds_bad.yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("scene: book_01\ngoal: [0, 0, 0]\nseeds: []\n", f);
    std::fclose(f);
  }
  try {
    loadSeeds(path, ctx);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path +
                                         ":2:7: goal: expected a list of 7 numbers, got [0, 0, 0]"),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(Seeds, StraightLine) {
  VecX a(2), b(2);
  a << 0, 1;
  b << 2, -1;
  const MatX xi = straightLine(a, b, 5);
  ASSERT_EQ(xi.rows(), 5);
  EXPECT_DOUBLE_EQ(xi(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(xi(2, 1), 0.0);
  EXPECT_EQ(VecX(xi.row(4).transpose()), b);
}

// The pushing tool pose: fingertips (tool_offset along the approach) on the pushed face's
// centre, the approach pitched down by tilt_rad from the push direction.
TEST(PushArm, ToolPoseTouchesThePushedFace) {
  PushArmOptions o;
  const Vec3 contact(0.7, 0.1, 0.755), d(std::cos(0.3), std::sin(0.3), 0);
  const Iso3 T = pushToolPoseAt(contact, d, o);
  const Vec3 approach = T.linear().col(2);
  EXPECT_NEAR((T.translation() + o.tool_offset_m * approach - contact).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::asin(-approach.z()), o.tilt_rad, 1e-12);
  EXPECT_NEAR(approach.head<2>().normalized().dot(d.head<2>()), 1.0, 1e-12);
  EXPECT_NEAR((T.linear().transpose() * T.linear() - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

// The reach bound holds at every sampled configuration of each push arm, and is not loose:
// straightening the arm comes within a few percent of it.
TEST(PushArm, ReachBoundHoldsAtRandomConfigurations) {
  Rng rng(7);
  for (const TaskContext::PushArm& arm : testing::bookContext().pushArms()) {
    const RobotModel& m = arm.model;
    const double bound = armReachBound(m, arm.home);
    ASSERT_TRUE(std::isfinite(bound));
    // The same from any configuration: the distances are constant.
    EXPECT_NEAR(armReachBound(m, VecX::Zero(m.dof()).cwiseMax(m.lowerLimits())), bound, 1e-9);
    KinematicsData data(m);
    double farthest = 0.0;
    for (int i = 0; i < 20000; ++i) {
      VecX q(m.dof());
      for (int k = 0; k < m.dof(); ++k) q[k] = rng.uniform(m.lowerLimits()[k], m.upperLimits()[k]);
      forwardKinematics(m, data, q);
      const double r =
          (linkPose(m, data, m.tipLink()).translation() - data.origins_world[0]).norm();
      ASSERT_LE(r, bound + 1e-9) << arm.tip_link;
      farthest = std::max(farthest, r);
    }
    EXPECT_GT(farthest, 0.85 * bound) << arm.tip_link;
  }
}

TEST(Transport, ProblemFreesTheStartOnlyWithASurface) {
  const TaskContext& ctx = testing::bookContext();
  EXPECT_FALSE(transportProblem(ctx, -1, nullptr).startFree());
  const ChompProblem p = transportProblem(ctx, 0, nullptr);
  ASSERT_TRUE(p.startFree());
  EXPECT_EQ(p.goal, ctx.goal().q);
  EXPECT_EQ(p.constraint->frame.matrix(), ctx.scene().constraint[0].frame.matrix());
}

}  // namespace
}  // namespace pgb
