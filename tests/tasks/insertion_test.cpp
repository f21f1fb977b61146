// The straight insertion of a book scene into its shelf slot.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "book_context.h"
#include "robot/kinematics.h"
#include "scene/loader.h"

namespace pgb {
namespace {

// The insertion of a book scene: starts at the transport's goal, ends with the book at
// goal.object_pose, and every waypoint holds the book on the straight approach line, with
// small joint steps; an approach blocked by an obstacle is reported infeasible.
TEST(Insertion, FollowsTheStraightApproachIntoTheSlot) {
  const TaskContext& ctx = testing::bookContext();
  const Scene& s = ctx.scene();
  ASSERT_TRUE(s.goal.approach.has_value());
  const InsertionPlan& ins = ctx.insertion();
  ASSERT_TRUE(ins.feasible) << ins.message;
  const MatX& w = ins.waypoints;
  ASSERT_GE(w.rows(), 2);
  EXPECT_EQ((w.row(0).transpose() - ctx.goal().q).norm(), 0.0);
  KinematicsData data(ctx.model());
  const Vec3 end = s.goal.object_pose.translation();
  const Vec3 dir = s.goal.approach->direction;
  for (int k = 0; k < w.rows(); ++k) {
    const Iso3 o = ctx.objectPose(w.row(k).transpose(), data);
    const Vec3 off = o.translation() - end;
    // Distance from the line through the goal along the approach.
    EXPECT_LT((off - off.dot(dir) * dir).norm(), 2e-4) << "waypoint " << k;
    EXPECT_LT(rotationLog(o.linear() * s.goal.object_pose.linear().transpose()).norm(), 2e-3);
    if (k > 0) {
      EXPECT_LE((w.row(k) - w.row(k - 1)).cwiseAbs().maxCoeff(),
                TaskContext::kInsertionJointStepRad);
    }
  }
  EXPECT_NEAR((ctx.objectPose(w.row(0).transpose(), data).translation() - end).norm(),
              s.goal.approach->distance_m, 2e-4);
  EXPECT_NEAR((ctx.objectPose(w.row(w.rows() - 1).transpose(), data).translation() - end).norm(),
              0.0, 2e-4);
  EXPECT_FALSE(ctx.checker().checkTrajectory(w, data).collision);

  // A box across the approach, between the pre-insertion pose and the slot.
  Scene blocked = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml");
  Iso3 at = Iso3::Identity();
  at.translation() = end + 0.5 * s.goal.approach->distance_m * dir;
  CollisionObject wall;
  wall.id = "wall";
  wall.shapes.push_back(Shape::box(Vec3(0.3, 0.01, 0.3), at));
  blocked.world.push_back(wall);
  // The insertion does not depend on the constraint surface: the good scene's pieces, as if
  // hand-entered, spare the IK search of computing it again (minutes under the sanitizers).
  blocked.computed_surface.reset();
  blocked.constraint = s.constraint;
  const TaskContext bad(blocked, ContextOptions{});
  EXPECT_FALSE(bad.insertion().feasible);
  EXPECT_FALSE(bad.insertion().message.empty());
}

// A scene's goal.configuration is the transport's goal only when it is within the joint limits
// and holds the object at the goal pose; else the goal is unreachable (validate exits 1, no
// run starts) with the reason.
TEST(GoalConfiguration, IsCheckedAgainstTheLimitsAndTheGoalPose) {
  const TaskContext& ctx = testing::bookContext();
  const auto contextWith = [&](const VecX& q) {
    Scene s = loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml");
    s.computed_surface.reset();  // as above: no IK search for the surface
    s.constraint = ctx.scene().constraint;
    s.goal.configuration = q;
    return std::make_unique<TaskContext>(std::move(s), ContextOptions{});
  };
  // The IK goal given as the configuration: the same goal.
  const auto same = contextWith(ctx.goal().q);
  EXPECT_TRUE(same->goal().reachable);
  EXPECT_TRUE(same->goal().collision_free);
  EXPECT_TRUE(same->goal().q == ctx.goal().q);

  VecX out = ctx.goal().q;
  out[3] = 100.0;
  const auto beyond = contextWith(out);
  EXPECT_FALSE(beyond->goal().reachable);
  EXPECT_FALSE(beyond->goal().collision_free);
  EXPECT_NE(beyond->goal().message.find("outside the joint limits: joint 4"), std::string::npos)
      << beyond->goal().message;

  // Within the limits, the hand elsewhere (0.75 m and 1.6 rad from the goal pose).
  VecX elsewhere(7);
  elsewhere << 0.2, 1.0, 0.0, 1.5, 0.0, 0.3, 0.0;
  ASSERT_TRUE(ctx.model().withinLimits(elsewhere));
  const auto away = contextWith(elsewhere);
  EXPECT_FALSE(away->goal().reachable);
  EXPECT_FALSE(away->goal().collision_free);
  EXPECT_NE(away->goal().message.find("does not hold the object at the goal pose"),
            std::string::npos)
      << away->goal().message;
  EXPECT_FALSE(away->insertion().feasible);
}

}  // namespace
}  // namespace pgb
