// An arm's path along a push, checked independently of the planner that made it: FK puts
// the fingertips on the pushed face at every sample (at one of the allowed tilts), within
// the joint limits, free of collision, continuous along each segment, and the samples end
// at the goal state's pose.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tasks/push_arm.h"

namespace pgb::test {

inline void expectFollowedPush(const TaskContext& ctx, const PushProblem& pb,
                               const std::vector<PathSample>& samples,
                               const std::vector<VecX>& arm_q, const std::vector<int>& arm_index,
                               const PushArmOptions& options, StateId goal) {
  ASSERT_EQ(arm_q.size(), samples.size());
  ASSERT_EQ(arm_index.size(), samples.size());
  ASSERT_FALSE(samples.empty());
  std::vector<double> tilts{options.tilt_rad};
  tilts.insert(tilts.end(), options.tilt_alternatives_rad.begin(),
               options.tilt_alternatives_rad.end());
  for (size_t i = 0; i < arm_q.size(); ++i) {
    const auto& arm = ctx.pushArms()[static_cast<size_t>(arm_index[i])];
    KinematicsData d(arm.model);
    forwardKinematics(arm.model, d, arm_q[i]);
    const Iso3 tool = linkPose(arm.model, d, arm.model.tipLink());
    // Some allowed tilt puts the tool where this sample's push needs it.
    double best_err = 1e9;
    for (double t : tilts) {
      PushArmOptions o = options;
      o.tilt_rad = t;
      const Iso3 want = pushToolPose(pb, samples[i], o);
      best_err = std::min(best_err, (tool.translation() - want.translation()).norm() +
                                        (1 - tool.linear().col(2).dot(want.linear().col(2))));
    }
    EXPECT_LT(best_err, 2e-3) << "sample " << i;
    EXPECT_TRUE(arm.model.withinLimits(arm_q[i], 1e-9));
    EXPECT_FALSE(arm.checker->check(arm_q[i], d).collision);
    if (i > 0 && arm_index[i] == arm_index[i - 1] && samples[i].segment == samples[i - 1].segment) {
      EXPECT_LE((arm_q[i] - arm_q[i - 1]).cwiseAbs().maxCoeff(),
                options.max_joint_step_rad + 1e-12);
    }
  }
  const Pose2 end = samples.back().object, want = pb.pose(goal);
  EXPECT_NEAR(end.x, want.x, 1e-9);
  EXPECT_NEAR(end.y, want.y, 1e-9);
}

}  // namespace pgb::test
