#include <gtest/gtest.h>

#include "core/error.h"
#include "robot/ik.h"
#include "robot/spheres.h"
#include "test_urdfs.h"

namespace pgb {
namespace {

// Uniform samples inside a shape (rejection from its bounding box), parent frame.
std::vector<Vec3> samplesInside(const Shape& s, Rng& rng, int n) {
  std::vector<Vec3> out;
  const double r = s.boundingRadius();
  while (static_cast<int>(out.size()) < n) {
    const Vec3 p(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r));
    const Vec3 w = s.pose * p;
    if (signedDistance(s, w) <= 0) out.push_back(w);
  }
  return out;
}

const Shape kShapes[] = {
    Shape::box(Vec3(0.24, 0.18, 0.03), makePose(0.1, 0, 0.2, 0.2, 0.1, 0.5)),
    Shape::box(Vec3(0.5, 0.06, 0.06)),
    Shape::cylinder(0.06, 0.55, makePose(0, 0.1, 0.2, 1.0, 0.0, 0.0)),
    Shape::cylinder(0.045, 0.08),
    Shape::sphere(0.1, makePose(0.3, 0.2, 0.1)),
};

TEST(BodySpheres, CoverEveryPointOfTheirPrimitive) {
  Rng rng(1);
  for (double tol : {0.005, 0.02, 0.05}) {
    for (const Shape& s : kShapes) {
      const auto spheres = coverShape(s, tol);
      ASSERT_FALSE(spheres.empty());
      for (const Vec3& p : samplesInside(s, rng, 3000)) {
        bool inside = false;
        for (const auto& [c, r] : spheres) inside |= (p - c).norm() <= r + 1e-12;
        ASSERT_TRUE(inside) << toString(s.type) << " tol " << tol;
      }
      // Corners of boxes are the hardest points: check them explicitly.
      if (s.type == Shape::Type::Box) {
        for (int c = 0; c < 8; ++c) {
          const Vec3 corner =
              s.pose *
              (0.5 * s.box_size.cwiseProduct(Vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1)));
          bool inside = false;
          for (const auto& [cc, r] : spheres) inside |= (corner - cc).norm() <= r + 1e-12;
          EXPECT_TRUE(inside);
        }
      }
    }
  }
}

// No sphere reaches further than the tolerance outside a box or a cylinder's side.
TEST(BodySpheres, StayWithinTolerance) {
  Rng rng(2);
  for (double tol : {0.01, 0.03}) {
    for (const Shape& s : kShapes) {
      const auto spheres = coverShape(s, tol);
      double worst = 0;
      for (const auto& [c, r] : spheres) {
        for (int k = 0; k < 400; ++k) {
          Vec3 u(rng.normal(), rng.normal(), rng.normal());
          u.normalize();
          const Vec3 p = c + r * u;
          if (s.type == Shape::Type::Cylinder) {
            // Only the side: points beyond the caps are documented as looser.
            const Vec3 local = s.pose.inverse() * p;
            if (std::abs(local.z()) > 0.5 * s.height) continue;
          }
          worst = std::max(worst, signedDistance(s, p));
        }
      }
      EXPECT_LE(worst, tol + 1e-9) << toString(s.type);
    }
  }
  // Tighter tolerance means more spheres.
  EXPECT_GT(coverShape(kShapes[0], 0.005).size(), coverShape(kShapes[0], 0.03).size());
}

TEST(BodySpheres, GeneratedForMovingLinksWithOverrides) {
  const RobotModel m =
      RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
  SphereOptions opt;
  auto spheres = generateBodySpheres(m, opt);
  for (const auto& s : spheres) EXPECT_GT(s.frame, 0);  // the static mount is left out
  opt.include_static = true;
  EXPECT_GT(generateBodySpheres(m, opt).size(), spheres.size());
  opt.include_static = false;
  opt.overrides["link3"] = {{Vec3(0, 0, 0.1), 0.07}};
  spheres = generateBodySpheres(m, opt);
  int n3 = 0;
  for (const auto& s : spheres)
    if (s.link == m.linkIndex("link3")) {
      ++n3;
      EXPECT_DOUBLE_EQ(s.radius, 0.07);
    }
  EXPECT_EQ(n3, 1);
  opt.tolerance_m = 0;
  EXPECT_THROW(opt.validate(), InputError);
}

TEST(Ik, RoundTripsFromRandomSeeds) {
  const RobotModel m =
      RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
  KinematicsData d(m);
  Rng rng(7);
  IkOptions opt;
  const int tip = m.linkIndex("flange");
  int solved = 0;
  for (int t = 0; t < 30; ++t) {
    VecX q(m.dof());
    for (int i = 0; i < m.dof(); ++i)
      q[i] = rng.uniform(m.lowerLimits()[i] * 0.9, m.upperLimits()[i] * 0.9);
    forwardKinematics(m, d, q);
    const Iso3 target = linkPose(m, d, tip);
    const VecX seed = VecX::Zero(m.dof());
    const IkResult r = solveIk(m, d, tip, Iso3::Identity(), target, seed, opt, rng);
    if (!r.success) continue;
    ++solved;
    EXPECT_TRUE(m.withinLimits(r.q));
    forwardKinematics(m, d, r.q);
    const Iso3 got = linkPose(m, d, tip);
    EXPECT_LE((got.translation() - target.translation()).norm(), opt.position_tolerance_m);
    EXPECT_LE(rotationLog(got.linear() * target.linear().transpose()).norm(),
              opt.orientation_tolerance_rad);
  }
  EXPECT_GE(solved, 27);  // reachable by construction; restarts make failures rare
}

TEST(Ik, ReportsFailureForUnreachableTarget) {
  const RobotModel m =
      RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
  KinematicsData d(m);
  Rng rng(8);
  IkOptions opt;
  opt.restarts = 3;
  const IkResult r = solveIk(m, d, m.linkIndex("flange"), Iso3::Identity(), makePose(2.0, 0, 0),
                             VecX::Zero(7), opt, rng);
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.position_error_m, 1.0);
  EXPECT_EQ(r.attempts, 4);
  EXPECT_TRUE(m.withinLimits(r.q));
}

}  // namespace
}  // namespace pgb

namespace pgb {
namespace {

// A 5-D target: position and the tool's z axis; rotation about z is free.
TEST(Ik, FreeAxisMatchesPositionAndAxisOnly) {
  const RobotModel m =
      RobotModel::fromUrdfString(testing::dhArmUrdf(testing::wamDh()), "mount", "flange");
  KinematicsData d(m);
  Rng rng(9);
  IkOptions opt;
  opt.free_axis = Vec3::UnitZ();
  const int tip = m.linkIndex("flange");
  int solved = 0;
  for (int t = 0; t < 20; ++t) {
    VecX q(m.dof());
    for (int i = 0; i < m.dof(); ++i)
      q[i] = rng.uniform(m.lowerLimits()[i] * 0.8, m.upperLimits()[i] * 0.8);
    forwardKinematics(m, d, q);
    // Reachable position and axis, but the roll about the axis turned by 1 rad.
    const Iso3 target = linkPose(m, d, tip) * Eigen::AngleAxisd(1.0, Vec3::UnitZ());
    const IkResult r = solveIk(m, d, tip, Iso3::Identity(), target, VecX::Zero(7), opt, rng);
    if (!r.success) continue;
    ++solved;
    forwardKinematics(m, d, r.q);
    const Iso3 got = linkPose(m, d, tip);
    EXPECT_LE((got.translation() - target.translation()).norm(), opt.position_tolerance_m);
    EXPECT_LE(std::acos(std::min(1.0, got.linear().col(2).dot(target.linear().col(2)))),
              2 * opt.orientation_tolerance_rad);
  }
  EXPECT_GE(solved, 18);
}

}  // namespace
}  // namespace pgb
