// Independent reference for the distance field: the signed distance of a point
// to a primitive computed by FCL, with a tiny sphere standing in for the point.
// Outside: fcl::distance. Inside: fcl::collide with contacts, whose penetration
// depth for a sphere centre inside a box, sphere or cylinder is the distance to
// the nearest face plus the sphere radius (FCL's specialised sphere-primitive
// intersection tests).
#pragma once

#include <fcl/fcl.h>

#include <memory>

#include "core/geometry.h"

namespace pgb::testing {

inline std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape& s) {
  switch (s.type) {
    case Shape::Type::Box:
      return std::make_shared<fcl::Boxd>(s.box_size.x(), s.box_size.y(), s.box_size.z());
    case Shape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case Shape::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.height);
    case Shape::Type::Mesh:
      break;  // the reference is for primitives
  }
  return nullptr;
}

inline fcl::Transform3d fclTransform(const Iso3& T) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = T.linear();
  X.translation() = T.translation();
  return X;
}

/// Signed distance from p to s according to FCL (probe sphere of radius 1e-7 m).
inline double fclSignedDistance(const Shape& s, const Vec3& p) {
  constexpr double r = 1e-7;
  const auto geom = fclGeometry(s);
  const fcl::Sphered probe(r);
  fcl::Transform3d X_probe = fcl::Transform3d::Identity();
  X_probe.translation() = p;
  const fcl::Transform3d X_shape = fclTransform(s.pose);

  fcl::CollisionRequestd creq(1, true);
  fcl::CollisionResultd cres;
  fcl::collide(&probe, X_probe, geom.get(), X_shape, creq, cres);
  if (cres.isCollision()) return -(cres.getContact(0).penetration_depth - r);

  fcl::DistanceRequestd dreq;
  fcl::DistanceResultd dres;
  fcl::distance(&probe, X_probe, geom.get(), X_shape, dreq, dres);
  return dres.min_distance + r;
}

}  // namespace pgb::testing
