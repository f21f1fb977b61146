#include "tasks/surface.h"

#include <cmath>

namespace pgb {

namespace {
// The free coordinates of a piece: those not selected by the constraint.
bool freeX(const ConstraintSurface& c) { return !c.select[0]; }
bool freeY(const ConstraintSurface& c) { return !c.select[1]; }
bool freeYaw(const ConstraintSurface& c) { return !c.select[5]; }

double measure(const ConstraintSurface& c) {
  double m = 1.0;
  if (freeX(c)) m *= std::max(0.0, c.free_max.x() - c.free_min.x());
  if (freeY(c)) m *= std::max(0.0, c.free_max.y() - c.free_min.y());
  return m;
}
}  // namespace

Iso3 surfacePose(const Scene& scene, const SurfacePoint& p) {
  const ConstraintSurface& c = scene.constraint.at(static_cast<size_t>(p.surface));
  return c.frame * makePose(p.free.x(), p.free.y(), 0, 0, 0, p.free.z());
}

SurfacePoint sampleSurface(const Scene& scene, Rng& rng) {
  double total = 0;
  for (const auto& c : scene.constraint) total += measure(c);
  double pick = rng.uniform(0, total);
  SurfacePoint p;
  for (size_t i = 0; i < scene.constraint.size(); ++i) {
    p.surface = static_cast<int>(i);
    pick -= measure(scene.constraint[i]);
    if (pick < 0) break;
  }
  const ConstraintSurface& c = scene.constraint[static_cast<size_t>(p.surface)];
  p.free.x() = freeX(c) ? rng.uniform(c.free_min.x(), c.free_max.x()) : 0.0;
  p.free.y() = freeY(c) ? rng.uniform(c.free_min.y(), c.free_max.y()) : 0.0;
  p.free.z() = freeYaw(c) ? rng.uniform(c.free_min.z(), c.free_max.z()) : 0.0;
  return p;
}

Pose2 planarOf(const Iso3& o) {
  // Heading of the object's x axis projected on the plane (exact for a flat object).
  const Vec3 x = o.linear().col(0);
  return Pose2{o.translation().x(), o.translation().y(), std::atan2(x.y(), x.x())};
}

std::vector<SurfacePoint> surfaceGrid(const Scene& scene, double step_m, double yaw_step_rad) {
  std::vector<SurfacePoint> out;
  for (size_t i = 0; i < scene.constraint.size(); ++i) {
    const ConstraintSurface& c = scene.constraint[i];
    const auto range = [&](int axis, double step) {
      std::vector<double> v;
      if (c.select[static_cast<size_t>(axis == 2 ? 5 : axis)]) return std::vector<double>{0.0};
      const double lo = c.free_min[axis], hi = c.free_max[axis];
      if (!(hi - lo > 1e-12)) return std::vector<double>{lo};  // a piece of one sample
      // (a whole number of steps, up to rounding, is that many cells apart)
      const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / step - 1e-9)));
      for (int k = 0; k <= n; ++k) v.push_back(lo + (hi - lo) * k / n);
      return v;
    };
    for (double x : range(0, step_m))
      for (double y : range(1, step_m))
        for (double yaw : range(2, yaw_step_rad))
          out.push_back(SurfacePoint{static_cast<int>(i), Vec3(x, y, yaw)});
  }
  return out;
}

}  // namespace pgb
