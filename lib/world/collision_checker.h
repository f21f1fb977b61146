// Exact collision checking with FCL, used to validate results (CHOMP itself
// works on spheres and the distance field). Immutable after construction and
// safe to share between threads: transforms are passed per query.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "robot/kinematics.h"

namespace pgb {

/// An object held by the robot: shapes in the object frame, the object frame
/// rigidly attached to link `link` at `offset` (link -> object).
struct AttachedObject {
  std::string name = "object";
  int link = 0;
  Iso3 offset = Iso3::Identity();
  std::vector<Shape> shapes;
  /// Robot links the object may touch (the hand holding it).
  std::set<int> touch_links;
};

struct CollisionReport {
  bool collision = false;
  /// Smallest distance between checked pairs, m. Computed only with distance=true
  /// (then minus the deepest penetration when colliding); otherwise 0 when colliding
  /// and +infinity when free.
  double min_clearance_m = 0.0;
  std::string pair;  ///< the first colliding pair, or (distance=true) the closest pair, "a|b"
  /// The first colliding pair is the robot against itself (two links, or the held object
  /// and a link), not against the world.
  bool self = false;
};

class CollisionChecker {
 public:
  /// world: obstacles; allowed: extra pairs of names (link names, object ids, the
  /// attached object's name) that are never checked. The model is copied, base pose
  /// included. Throws InputError when attached->link is not a link index.
  CollisionChecker(const RobotModel& model, const std::vector<CollisionObject>& world,
                   std::optional<AttachedObject> attached = std::nullopt,
                   std::vector<std::pair<std::string, std::string>> allowed = {});
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  /// Robot (moving links and static links), attached object, world, and self
  /// collision (adjacent links and pairs of static links excluded) at q (size dof,
  /// else std::invalid_argument). With distance=true also the min clearance.
  CollisionReport check(const VecX& q, KinematicsData& data, bool distance = false) const;

  /// Checks a trajectory (rows = waypoints), interpolating so that consecutive
  /// checked configurations are at most max_step_rad apart in every joint.
  /// Returns the first colliding report, with the index t of the segment t -> t+1 in
  /// *segment (0 for a collision at waypoint 0; -1 when free). Throws InputError when
  /// max_step_rad <= 0.
  /// The links that no joint moves (frame 0) against the world, in the report order of
  /// check(): what collides at every configuration.
  CollisionReport checkFixedLinks() const;
  /// The world bodies (ids, in the world's order) the attached object collides with at q,
  /// the allowed pairs left out; empty without an attached object.
  std::vector<std::string> attachedContacts(const VecX& q, KinematicsData& data) const;
  CollisionReport checkTrajectory(const MatX& waypoints, KinematicsData& data,
                                  double max_step_rad = 0.04, int* segment = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pgb
