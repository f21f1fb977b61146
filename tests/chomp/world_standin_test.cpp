// Stand-in for lib/world while it is not on this branch yet: the exact distance to the
// primitives (no grid) with a central-difference gradient, and a checker that never
// reports a collision. Removed once lib/world lands.
#include <memory>

#include "world/collision_checker.h"
#include "world/distance_field.h"

namespace pgb {

DistanceField DistanceField::build(const std::vector<CollisionObject>& objects,
                                   const SdfOptions& options) {
  DistanceField f;
  for (const auto& o : objects)
    for (const auto& s : o.shapes) f.shapes_.push_back(s);
  f.res_ = options.resolution_m;
  return f;
}

double DistanceField::exactDistance(const Vec3& p) const {
  double d = 1e9;
  for (const auto& s : shapes_) d = std::min(d, signedDistance(s, p));
  return d;
}

double DistanceField::distance(const Vec3& p, Vec3* gradient) const {
  if (gradient) {
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Vec3 a = p, b = p;
      a[i] += h;
      b[i] -= h;
      (*gradient)[i] = (exactDistance(a) - exactDistance(b)) / (2 * h);
    }
  }
  return exactDistance(p);
}

struct CollisionChecker::Impl {};
CollisionChecker::CollisionChecker(const RobotModel&, const std::vector<CollisionObject>&,
                                   std::optional<AttachedObject>,
                                   std::vector<std::pair<std::string, std::string>>)
    : impl_(std::make_unique<Impl>()) {}
CollisionChecker::~CollisionChecker() = default;
CollisionReport CollisionChecker::check(const VecX&, KinematicsData&, bool) const { return {}; }
CollisionReport CollisionChecker::checkTrajectory(const MatX&, KinematicsData&, double,
                                                  int*) const {
  return {};
}

}  // namespace pgb
