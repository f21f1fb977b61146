#include "core/geometry.h"

#include <algorithm>
#include <cmath>

#include "core/enum_names.h"
#include "core/mesh.h"

namespace pgb {

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

Iso3 makePose(const Vec3& position, const Eigen::Quaterniond& q) {
  Iso3 T = Iso3::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = position;
  return T;
}

Iso3 makePose(double x, double y, double z, double roll, double pitch, double yaw) {
  Iso3 T = Iso3::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                Eigen::AngleAxisd(roll, Vec3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vec3(x, y, z);
  return T;
}

Iso3 planarPose(const Pose2& p, double z) { return makePose(p.x, p.y, z, 0, 0, p.theta); }

Vec3 rpyFromRotation(const Mat3& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Vec3(roll, pitch, yaw);
}

Vec3 rotationLog(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Shape Shape::box(const Vec3& size, const Iso3& pose) {
  Shape s;
  s.type = Type::Box;
  s.box_size = size;
  s.pose = pose;
  return s;
}

Shape Shape::sphere(double r, const Iso3& pose) {
  Shape s;
  s.type = Type::Sphere;
  s.radius = r;
  s.pose = pose;
  return s;
}

Shape Shape::fromMesh(std::shared_ptr<const TriangleMesh> mesh, const Iso3& pose) {
  Shape s;
  s.type = Type::Mesh;
  s.mesh = std::move(mesh);
  s.pose = pose;
  return s;
}

Shape Shape::cylinder(double r, double h, const Iso3& pose) {
  Shape s;
  s.type = Type::Cylinder;
  s.radius = r;
  s.height = h;
  s.pose = pose;
  return s;
}

double Shape::boundingRadius() const {
  switch (type) {
    case Type::Box:
      return 0.5 * box_size.norm();
    case Type::Sphere:
      return radius;
    case Type::Cylinder:
      return std::hypot(radius, 0.5 * height);
    case Type::Mesh: {
      double r = 0.0;
      for (const Vec3& v : mesh->vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0.0;
}

namespace {
constexpr EnumName<Shape::Type> kShapeNames[] = {{Shape::Type::Box, "box"},
                                                 {Shape::Type::Sphere, "sphere"},
                                                 {Shape::Type::Cylinder, "cylinder"},
                                                 {Shape::Type::Mesh, "mesh"}};
}  // namespace

const char* toString(Shape::Type t) { return nameIn(kShapeNames, t); }

namespace {
// Signed distance of a point to an axis-aligned box centred at the origin.
double boxDistance(const Vec3& half, const Vec3& p) {
  const Vec3 q = p.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}
}  // namespace

double signedDistance(const Shape& s, const Vec3& p_parent) {
  const Vec3 p = s.pose.inverse() * p_parent;
  switch (s.type) {
    case Shape::Type::Box:
      return boxDistance(0.5 * s.box_size, p);
    case Shape::Type::Sphere:
      return p.norm() - s.radius;
    case Shape::Type::Cylinder: {
      // 2-D box distance in (radial, axial) coordinates.
      const double dr = std::hypot(p.x(), p.y()) - s.radius;
      const double dz = std::abs(p.z()) - 0.5 * s.height;
      const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
      const double inside = std::min(std::max(dr, dz), 0.0);
      return outside + inside;
    }
    case Shape::Type::Mesh:
      return meshSignedDistance(*s.mesh, p);
  }
  return 0.0;
}

}  // namespace pgb
