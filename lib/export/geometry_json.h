// The pieces of `pregrasp-bench geometry`'s JSON, in world coordinates (lib/export/README.md
// lists the fields): a scene (support, obstacles' primitives, the robot's fixed links, the
// object's start, the goal, the constraint surface), a push path with its contacts and the push
// arm's hands, the start-cost map u_R* as a grid, and a trajectory's object poses and link
// primitives at a few snapshots. scripts/pgb/render draws them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiment/scene_setup.h"
#include "push/push_model.h"
#include "robot/kinematics.h"
#include "tasks/context.h"

namespace pgb::bench {

/// [x, y, theta].
nlohmann::json poseJson(const Pose2& p);

/// A primitive at its world pose: type, position, rotation (rows), and its size, radius or
/// radius and height.
nlohmann::json shapeJson(const Shape& s, const Iso3& world);

/// The primitives of the robot's links at `data`'s kinematics: the moving links (those on a
/// joint), or the fixed ones; each names its link.
nlohmann::json linkShapes(const RobotModel& model, const KinematicsData& data, bool moving);

/// The scene: support, world, object, goal, constraint surfaces (the polygon of the object
/// centre's positions, a segment for an edge) and the robot with its fixed links, at the goal
/// configuration (q = 0 when the goal is unreachable).
nlohmann::json sceneJson(const TaskContext& ctx);

/// The contact segment (world) of side s on the object at p: the middle of the face opposite
/// to the motion, as wide as the hand touches it.
nlohmann::json contactSegment(const Pose2& p, const Vec3& size, PushSide s, double hand_width_m);

/// The push to `target` as the runs make it: the scene's push arm follows the lattice path to
/// target's nearest state, re-planning around actions it cannot follow, from the removals made
/// for the surface; the path written is the one it followed (the lattice's when it follows
/// none). Segments, path samples with their contacts, the arm's hand positions; "reachable"
/// false (and nothing else) when the lattice does not reach the target.
nlohmann::json pushJson(SceneSetup& setup, const Pose2& target);

/// The start-cost map u_R*: per cell the least value over the reached headings (null where
/// none is reached), the number of reached headings, the obstacle cells, and the least-cost
/// graspable pose a followed push reaches (null when there is none).
nlohmann::json mapJson(SceneSetup& setup);

/// The object's pose and the tip's position at every waypoint of `traj`, the moving links'
/// primitives at `snapshots` waypoints spread evenly (first and last included), and the
/// object along the context's insertion.
nlohmann::json trajectoryJson(const TaskContext& ctx, const MatX& traj, int snapshots,
                              const std::string& source);

/// The trajectory of a JSON value (a list of joint vectors, or an object with "trajectory", as
/// `optimize --out` writes); an InputError naming `file` and the waypoint otherwise.
MatX trajectoryFromJson(const nlohmann::json& j, const std::string& file, int dof);

}  // namespace pgb::bench
