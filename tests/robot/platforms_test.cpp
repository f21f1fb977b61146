// The bundled robot platforms (scenes/robots/) against their published kinematics.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "robot/kinematics.h"
#include "robot/spheres.h"
#include "test_urdfs.h"

namespace pgb {
namespace {

const std::string kRobots = std::string(PGB_SOURCE_DIR) + "/scenes/robots/";

// KUKA LBR iiwa 7 R800 standard DH (a, alpha, d).
std::array<testing::DhRow, 7> iiwa7Dh() {
  return {{{0, -M_PI / 2, 0.34},
           {0, M_PI / 2, 0},
           {0, M_PI / 2, 0.40},
           {0, -M_PI / 2, 0},
           {0, -M_PI / 2, 0.40},
           {0, M_PI / 2, 0},
           {0, 0, 0.126}}};
}

struct Platform {
  const char* file;
  const char* base;
  const char* flange;
  std::array<testing::DhRow, 7> dh;
};

class PlatformTest : public ::testing::TestWithParam<Platform> {};

// Hand-computed standard DH of the arm against FK of the URDF at random configurations.
TEST_P(PlatformTest, FlangeMatchesPublishedDh) {
  const Platform& p = GetParam();
  const RobotModel m = RobotModel::fromUrdfFile(kRobots + p.file, p.base, p.flange);
  ASSERT_EQ(m.dof(), 7);
  KinematicsData d(m);
  Rng rng(11);
  for (int t = 0; t < 200; ++t) {
    VecX q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(m.lowerLimits()[i], m.upperLimits()[i]);
    forwardKinematics(m, d, q);
    const Iso3 fk = linkPose(m, d, m.tipLink());
    const Iso3 dh = testing::dhForward(p.dh, q);
    EXPECT_LT((fk.translation() - dh.translation()).norm(), 1e-9);
    EXPECT_LT((fk.linear() - dh.linear()).norm(), 1e-9);
  }
}

// Both arms of each platform have limits, efforts and masses from the URDF.
TEST_P(PlatformTest, LimitsEffortsAndMasses) {
  const Platform& p = GetParam();
  const RobotModel m = RobotModel::fromUrdfFile(kRobots + p.file, p.base, p.flange);
  for (const JointInfo& j : m.joints()) {
    EXPECT_LT(j.lower, j.upper) << j.name;
    EXPECT_GT(j.velocity, 0) << j.name;
    EXPECT_GT(j.effort, 0) << j.name;
  }
  double arm_mass = 0;
  for (const LinkInfo& l : m.links())
    if (l.frame > 0) arm_mass += l.mass;
  EXPECT_GT(arm_mass, 5.0);
  EXPECT_FALSE(generateBodySpheres(m, SphereOptions{}).empty());
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, PlatformTest,
    ::testing::Values(
        Platform{"herb.urdf", "right_wam_base", "right_wam_flange", testing::wamDh()},
        Platform{"herb.urdf", "left_wam_base", "left_wam_flange", testing::wamDh()},
        Platform{"iiwa_bimanual.urdf", "right_iiwa_base_link", "right_iiwa_flange", iiwa7Dh()},
        Platform{"iiwa_bimanual.urdf", "left_iiwa_base_link", "left_iiwa_flange", iiwa7Dh()}));

}  // namespace
}  // namespace pgb
