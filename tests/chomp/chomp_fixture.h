// Shared setup of the CHOMP tests: the 7-DOF WAM-like test arm hanging from a mount at
// the origin (it points up at q = 0), its body spheres and a small world of boxes.
#pragma once

#include <gtest/gtest.h>

#include "../robot/test_urdfs.h"
#include "chomp/optimizer.h"
#include "world/distance_field.h"

namespace pgb::testing {

/// A 7-vector from its entries.
inline VecX vec7(double a, double b, double c, double d, double e, double f, double g) {
  VecX v(7);
  v << a, b, c, d, e, f, g;
  return v;
}

inline RobotModel chompArm() {
  return RobotModel::fromUrdfString(dhArmUrdf(wamDh()), "mount", "flange");
}

inline std::vector<BodySphere> armSpheres(const RobotModel& m) {
  SphereOptions o;
  o.tolerance_m = 0.02;
  return generateBodySpheres(m, o);
}

inline CollisionObject boxObject(const std::string& id, const Vec3& size, const Vec3& center) {
  CollisionObject o;
  o.id = id;
  o.shapes.push_back(Shape::box(size, makePose(center.x(), center.y(), center.z())));
  return o;
}

inline DistanceField fieldOf(const std::vector<CollisionObject>& objects) {
  SdfOptions o;
  o.resolution_m = 0.02;
  o.bounds = Eigen::AlignedBox3d(Vec3(-1.2, -1.2, -0.6), Vec3(1.2, 1.2, 1.6));
  return DistanceField::build(objects, o);
}

/// Central-difference gradient of f over the free rows [first, N-2] of xi.
template <class F>
MatX numericGradient(F f, MatX xi, int first, double h = 1e-6) {
  MatX g = MatX::Zero(xi.rows(), xi.cols());
  for (int t = first; t + 1 < xi.rows(); ++t)
    for (int j = 0; j < xi.cols(); ++j) {
      const double v = xi(t, j);
      xi(t, j) = v + h;
      const double a = f(xi);
      xi(t, j) = v - h;
      const double b = f(xi);
      xi(t, j) = v;
      g(t, j) = (a - b) / (2 * h);
    }
  return g;
}

/// A smooth curved trajectory (not a straight line) between two configurations.
inline MatX curvedTrajectory(const VecX& a, const VecX& b, int n, double bulge) {
  MatX xi = straightLineTrajectory(a, b, n);
  for (int t = 0; t < n; ++t) {
    const double s = static_cast<double>(t) / (n - 1);
    for (int j = 0; j < xi.cols(); ++j) xi(t, j) += bulge * std::sin(M_PI * s) * (j % 2 ? 1 : -1);
  }
  return xi;
}

}  // namespace pgb::testing
