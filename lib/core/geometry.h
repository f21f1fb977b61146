// Small geometric types and helpers shared by every folder.
// Conventions: SI units, radians, world frame z up, quaternions written x y z w.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pgb {

struct TriangleMesh;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Iso3 = Eigen::Isometry3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Planar pose of an object on a support surface: position (m) and heading (rad).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// Pose from a position and a quaternion given as x y z w (normalised by the caller).
Iso3 makePose(const Vec3& position, const Eigen::Quaterniond& q);
Iso3 makePose(double x, double y, double z, double roll = 0, double pitch = 0, double yaw = 0);

/// Rotation about z by yaw, placed at (x, y, z).
Iso3 planarPose(const Pose2& p, double z);

/// Roll-pitch-yaw (extrinsic x-y-z, R = Rz(yaw) Ry(pitch) Rx(roll)).
Vec3 rpyFromRotation(const Mat3& R);

/// Rotation vector (axis * angle) of R, angle in [0, pi].
Vec3 rotationLog(const Mat3& R);

/// Skew-symmetric matrix of v: skew(v) * w = v x w.
Mat3 skew(const Vec3& v);

/// Primitive collision shape, posed in its parent frame (a link or the world).
/// Sizes follow MoveIt's SolidPrimitive: box = full extents (x, y, z);
/// sphere = (radius); cylinder = (height, radius), axis along local z. A mesh is a
/// TriangleMesh (core/mesh.h) in the shape's frame, shared between copies.
struct Shape {
  enum class Type { Box, Sphere, Cylinder, Mesh };
  Type type = Type::Box;
  Vec3 box_size = Vec3::Zero();              ///< full extents, m (box only)
  double radius = 0.0;                       ///< m (sphere, cylinder)
  double height = 0.0;                       ///< m (cylinder)
  std::shared_ptr<const TriangleMesh> mesh;  ///< mesh only
  Iso3 pose = Iso3::Identity();              ///< pose in the parent frame

  static Shape box(const Vec3& size, const Iso3& pose = Iso3::Identity());
  static Shape sphere(double radius, const Iso3& pose = Iso3::Identity());
  static Shape cylinder(double radius, double height, const Iso3& pose = Iso3::Identity());
  static Shape fromMesh(std::shared_ptr<const TriangleMesh> mesh,
                        const Iso3& pose = Iso3::Identity());

  /// Radius of the smallest sphere about the shape's origin that contains it.
  double boundingRadius() const;
};

const char* toString(Shape::Type t);

/// Exact signed distance from point p (in the shape's parent frame) to the shape:
/// negative inside, zero on the surface, positive outside.
double signedDistance(const Shape& s, const Vec3& p);

/// A named rigid body of the world made of primitives (MoveIt CollisionObject).
struct CollisionObject {
  std::string id;
  std::vector<Shape> shapes;  ///< poses in the world frame
};

}  // namespace pgb
