// The start-constraint surface of a task (paper §IV-C): object poses on the
// support (the drill) or overhanging a table edge (the book), as
// Scene::constraint lists them. Sampling, projection and the object pose of a
// point of the surface.
#pragma once

#include <vector>

#include "core/rng.h"
#include "scene/scene.h"

namespace pgb {

/// A point of the surface: which piece, and the free coordinates (x, y, yaw) in its frame.
struct SurfacePoint {
  int surface = 0;
  Vec3 free = Vec3::Zero();
};

/// World pose of the object at a surface point: frame * pose(x, y, 0, 0, 0, yaw).
Iso3 surfacePose(const Scene& scene, const SurfacePoint& p);

/// Draws a point uniformly over the surface: a piece with probability proportional to
/// its measure (edge length; plane area), then uniform free coordinates within bounds.
SurfacePoint sampleSurface(const Scene& scene, Rng& rng);

/// Every piece's free coordinates on a grid: `step_m` along x and y and `yaw_step_rad` in
/// yaw (each range divided evenly, both bounds included; a constrained coordinate at 0),
/// pieces in order, then x, y, yaw.
std::vector<SurfacePoint> surfaceGrid(const Scene& scene, double step_m, double yaw_step_rad);

/// Planar pose (world x, y, heading) of an object pose: what the start cost reads.
Pose2 planarOf(const Iso3& object_pose);

}  // namespace pgb
