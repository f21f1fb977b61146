// Scene: everything one experiment case needs, loaded from YAML (see
// scenes/README.md for the format). Plain data; no behaviour.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

enum class TaskType { Book, Drill };
const char* toString(TaskType t);

struct RobotSpec {
  std::string urdf;                   ///< absolute path (resolved against the scene file)
  Iso3 base_pose = Iso3::Identity();  ///< world <- URDF base link
  std::string base_link;              ///< chain base
  std::string tip_link;               ///< chain tip (the hand frame)
  /// Optional configuration used as the first IK seed (size dof), rad.
  std::optional<VecX> home;
  /// Hands that may push the object (chain tips below base_link); empty: tip_link only.
  std::vector<std::string> push_tip_links;
};

/// The manipulated object (book, drill): a box of the given size resting flat on the
/// support; its frame is at the box centre.
struct ObjectSpec {
  std::string name = "object";
  Vec3 size = Vec3::Zero();  ///< full extents, m
  double mass_kg = 0.0;
  Pose2 start;                    ///< start pose on the support (world x, y, heading)
  Iso3 grasp = Iso3::Identity();  ///< T_g: object pose in the tip frame (eq. 13)
  /// Heading symmetry order: 1 (none), 2 (pi), 4 (pi/2). A book whose spine is grasped has 1.
  int symmetry = 1;
};

/// The support surface: the top face of a box collision object.
struct SupportSpec {
  std::string id;                                 ///< collision object id
  double top_z = 0.0;                             ///< world height of the top face, m
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  ///< top face extent (world, axis aligned), m
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

/// One piece of the start-constraint surface: object poses o with
/// S * pose6(frame^-1 * o) = 0 (pose6 = x, y, z, roll, pitch, yaw),
/// the free coordinates bounded by [free_min, free_max] (in the frame).
struct ConstraintSurface {
  std::string name;
  Iso3 frame = Iso3::Identity();  ///< T_c
  std::array<bool, 6> select{};   ///< constrained components of (x, y, z, roll, pitch, yaw)
  Vec3 free_min = Vec3::Zero();   ///< bounds of the free (x, y, yaw) in the frame
  Vec3 free_max = Vec3::Zero();
};

/// A straight final approach to the goal (a book slid into its shelf slot): the transport
/// ends at the pre-insertion pose, object_pose translated by distance_m along direction
/// (world frame, unit length), and a straight Cartesian insertion common to every run
/// carries the object from there to object_pose (TaskContext::insertion()).
/// Which poses along the sides a computed surface keeps (constraint.surface in the scene file,
/// context.surface in a runner config, which overrides it).
enum class SurfaceKind {
  /// Where the transport hand holds the object with the whole robot and the held object free
  /// of collision: poses an obstacle occupies are not on the surface.
  Graspable,
  /// The paper's (§VI-A, "reachable poses of the book which lie on edges of the table"): where
  /// the hand holds the object with the robot free of collision with itself and the world and
  /// the object clear of the robot; the object's overlap with the world's bodies is not asked
  /// about, so the surface runs through poses an obstacle occupies.
  Reachable,
};
const char* toString(SurfaceKind k);
/// nullopt for a name other than graspable, reachable.
std::optional<SurfaceKind> surfaceKindFromString(const std::string& s);

/// A start-constraint surface computed from the robot (constraint.sides in the scene file):
/// the object along whole sides of the support's top face, overhanging by the same amount,
/// spine outward. TaskContext keeps, as Scene::constraint, the stretches of these sides that
/// are on the surface of the kind asked for (tasks/constraint_surface.h).
struct ComputedSurfaceSpec {
  /// One edge surface per side asked for (the whole side, as a hand-entered edge would be),
  /// named by the side: x_min, x_max, y_min, y_max.
  std::vector<ConstraintSurface> sides;
  double step_m = 0.01;  ///< sampling step along each side
  int ik_attempts = 8;   ///< IK solutions tried per sample (the neighbour's first)
  /// IK problems in all before a sample next to a kept one is dropped (continuation from both
  /// kept neighbours first, then restarts); 0: no gap search (the samples along each side
  /// only, continued from the previous one).
  int gap_ik_attempts = 64;
  SurfaceKind kind = SurfaceKind::Graspable;
};

struct ApproachSpec {
  Vec3 direction = Vec3::UnitZ();
  double distance_m = 0.0;
};

struct GoalSpec {
  Iso3 object_pose = Iso3::Identity();  ///< object pose at the goal (world)
  std::optional<ApproachSpec> approach;
  /// Transport goal configuration (at the pre-insertion pose when there is an approach);
  /// else solved by IK.
  std::optional<VecX> configuration;
  /// Where the transport ends: object_pose, moved back along the approach if there is one.
  Iso3 transportPose() const {
    Iso3 p = object_pose;
    if (approach) p.translation() += approach->distance_m * approach->direction;
    return p;
  }
};

struct Scene {
  /// Names files (seeds/<name>.yaml, pictures): never holds '/' or control characters.
  std::string name;
  std::string file;  ///< the YAML file it came from
  /// stableHash (core/rng.h) of the scene file's bytes and of its URDF file's bytes.
  std::uint64_t file_hash = 0;
  std::uint64_t urdf_hash = 0;
  /// stableHash of the world file the scene includes (world.file); 0 when it includes none.
  /// When mesh files are read (`resource` meshes), the stableHash of that value and theirs
  /// (world_reader.cpp), so that an edit of a mesh file changes the run keys too.
  std::uint64_t world_hash = 0;
  /// The run keys' scene hash: 16 hex digits of stableHash over "pgb-scene-v1", file_hash and
  /// urdf_hash (each as 16 hex digits), and world_hash when nonzero, joined with '\x1f'. Any
  /// edit of the scene file, its URDF or its included world file changes it.
  std::string contentHash() const;
  TaskType task = TaskType::Book;
  /// world <- the frame every pose of the scene is expressed in: the identity, or, for a
  /// support turned about z by a yaw that is not a multiple of 90 degrees, that yaw (reduced
  /// to (-pi/4, pi/4]) about the world's z axis, so that the support's sides are the frame's x
  /// and y axes (the lattice, the computed sides and the pictures are in it). The robot's
  /// base pose, the world, the object's start, the goal and hand-entered edges are read in
  /// the world and turned into it; joint values are the same in both.
  Iso3 frame = Iso3::Identity();
  RobotSpec robot;
  std::vector<CollisionObject> world;
  SupportSpec support;
  ObjectSpec object;
  GoalSpec goal;
  /// The start-constraint surface: hand-entered pieces, or, when computed_surface is set, the
  /// graspable stretches TaskContext finds on its sides (empty until then).
  std::vector<ConstraintSurface> constraint;
  std::optional<ComputedSurfaceSpec> computed_surface;
  std::vector<std::pair<std::string, std::string>> allowed_collisions;
};

}  // namespace pgb
