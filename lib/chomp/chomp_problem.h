// ChompProblem: what one optimization needs, by const pointer to shared immutable data
// (model, distance fields, spheres, checker, start cost) plus small values. It holds no
// mutable state, so any number of threads may optimise problems sharing these objects,
// each with its own ChompWorkspace.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "chomp/start_constraint.h"
#include "chomp/start_cost.h"
#include "robot/spheres.h"

namespace pgb {

class DistanceField;
class CollisionChecker;

/// The object carried during transport: a box of `size` at FK_link(q) * grasp.
struct CarriedObject {
  Vec3 size = Vec3::Zero();       ///< full extents, m
  Iso3 grasp = Iso3::Identity();  ///< T_g: object pose in the holding link's frame
  int link = -1;                  ///< holding link; -1 = the model's tip
  /// Links allowed to touch the object (excluded from its self-collision pairs);
  /// empty = every link that moves with the holding link (the hand and its fingers).
  std::vector<int> touch_links;
};

struct ChompProblem {
  const RobotModel* model = nullptr;                 ///< required
  const std::vector<BodySphere>* spheres = nullptr;  ///< robot body spheres; required
  const DistanceField* sdf = nullptr;                ///< obstacles; null = no obstacle cost
  /// The same world without the object's support, and the support alone, on the same grid:
  /// with both, the object's spheres measure their clearance to the support from its resting
  /// face (ObstacleTermConfig). Null: the object's spheres see sdf like the robot's.
  const DistanceField* sdf_without_support = nullptr;
  const DistanceField* sdf_support = nullptr;
  VecX goal;                                  ///< fixed last waypoint (dof)
  std::optional<StartConstraint> constraint;  ///< start constraint (eqs. 13-15); frees the start
  const StartCost* start_cost = nullptr;      ///< u on the surface (eq. 12); frees the start
  const CollisionChecker* checker = nullptr;  ///< exact check every few iterations; optional
  /// The checker's largest joint step between two checked configurations, rad.
  double check_step_rad = 0.04;
  /// Seed of the collision recovery's perturbations (ChompOptions::recovery_perturbation_rad).
  std::uint64_t recovery_seed = 1;
  std::optional<CarriedObject> object;  ///< carried object; optional
  /// A collision-free path from `start` to the goal, n_points x dof with row 0 = start (a
  /// sampling planner's), or nothing: the collision recovery's last resort
  /// (ChompOptions::planner_restarts). Empty = none.
  std::function<std::optional<MatX>(const VecX& start)> restart_path;

  /// Plain CHOMP (both ends fixed) when neither a constraint nor a start cost is given.
  bool startFree() const { return constraint.has_value() || start_cost != nullptr; }
};

}  // namespace pgb
