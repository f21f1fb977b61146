// Paths checked against FCL, independently of the lattice's own cell tests.
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <memory>

#include "fixtures.h"
#include "push/cost_to_come.h"

namespace pgb {
namespace {

using Box = fcl::Boxd;

std::shared_ptr<fcl::CollisionObjectd> boxObject(const Vec3& size, const Iso3& pose) {
  auto o = std::make_shared<fcl::CollisionObjectd>(std::make_shared<Box>(size));
  o->setTransform(pose);
  return o;
}

struct FclWorld {
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> obstacles;
  explicit FclWorld(const Scene& s) {
    for (const auto& obj : s.world) {
      if (obj.id == s.support.id) continue;
      for (const auto& sh : obj.shapes) obstacles.push_back(boxObject(sh.box_size, sh.pose));
    }
  }
  bool collides(const fcl::CollisionObjectd& body) const {
    for (const auto& o : obstacles) {
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      if (fcl::collide(&body, o.get(), req, res) > 0) return true;
    }
    return false;
  }
};

TEST(FclCheck, ExtractedPathsAndHandsNeverCollide) {
  const Scene s = test::bookScene();
  const PushOptions o;
  const PushProblem pb = fromScene(s, o);
  const CostToCome ctc = computeCostToCome(pb);
  const FclWorld world(s);
  const double z = s.support.top_z + 0.5 * s.object.size.z();
  const Vec3 hand_size(o.hand_depth_m, o.hand_width_m, s.object.size.z());
  int paths = 0, switches = 0;
  for (StateId v = 0; v < pb.numStates(); v += 211) {
    const PushPath path = extractPath(pb, ctc, v);
    if (!path.found) continue;
    ++paths;
    const std::vector<PathSample> samples = samplePath(pb, path);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const PathSample& p = samples[i];
      ASSERT_FALSE(world.collides(*boxObject(s.object.size, planarPose(p.object, z))))
          << "object at sample " << i << " of the path to " << v;
      ASSERT_FALSE(world.collides(*boxObject(hand_size, planarPose(p.hand, z))))
          << "hand at sample " << i << " of the path to " << v;
      // The centre of mass stays over the table.
      ASSERT_GE(p.object.x, s.support.min.x());
      ASSERT_LE(p.object.x, s.support.max.x());
      if (i > 0 && samples[i - 1].side != p.side) ++switches;
    }
  }
  EXPECT_GT(paths, 200);
  EXPECT_GT(switches, 10);  // side switches were exercised
}

TEST(FclCheck, HandFitsWhereverAnEdgeStarts) {
  // Switching to side s at a state is allowed only with the hand free behind face s.
  const Scene s = test::bookScene();
  const PushOptions o;
  const PushProblem pb = fromScene(s, o);
  const FclWorld world(s);
  const double z = s.support.top_z + 0.5 * s.object.size.z();
  const Vec3 hand_size(o.hand_depth_m, o.hand_width_m, s.object.size.z());
  int checked = 0;
  for (StateId u = 0; u < pb.numStates(); u += 37)
    for (int side = 0; side < kNumPushSides; ++side)
      for (int p = 0; p < kNumPrimitives; ++p) {
        if (!pb.edgeValid(u, side, static_cast<PrimitiveKind>(p), nullptr)) continue;
        const Pose2 hp =
            handPose(pb.pose(u), s.object.size, static_cast<PushSide>(side), o.hand_depth_m);
        ASSERT_FALSE(world.collides(*boxObject(hand_size, planarPose(hp, z))));
        ++checked;
      }
  EXPECT_GT(checked, 10000);
}

}  // namespace
}  // namespace pgb
