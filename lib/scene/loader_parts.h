// Internal to loader.cpp: readers of the scene file's sections. Each takes the
// section's node and throws InputError at the offending key.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/yaml_reader.h"

namespace pgb {
namespace scene_detail {

/// The frames a collision object's header.frame_id may name: the world ("world" or empty)
/// and every link of the robot's URDF joined to robot.base_link by fixed joints only (the
/// base link itself included), placed at robot.base_pose. The URDF is read on the first
/// link name asked for.
class FrameTable {
 public:
  explicit FrameTable(const RobotSpec& robot) : robot_(robot) {}
  /// world <- the frame named by the scalar `frame_id`; fails at it for a name that is not a
  /// link of the URDF or a link that a movable joint separates from robot.base_link.
  Iso3 worldFrom(const YamlNode& frame_id) const;
  /// world.frames: a map from a world file's frame names to the robot's (world, or a link
  /// fixed to robot.base_link). Each target is resolved here (failing at it); a name of the
  /// map then reads as its target wherever a frame_id names it, before the URDF's links.
  /// Aliases do not chain: a target must be a frame of the robot.
  void setAliases(const YamlNode& frames);

 private:
  struct Links {
    std::string error;                       ///< the URDF could not be read
    std::map<std::string, Iso3> fixed;       ///< base link <- link, for the fixed links
    std::map<std::string, std::string> via;  ///< other links: the first movable joint between
  };
  const RobotSpec& robot_;
  mutable std::shared_ptr<const Links> links_;
  std::map<std::string, Iso3> aliases_;  ///< world <- the frame of each alias
};

/// What the world section needs beyond its node: where relative include paths start and
/// the frames of header.frame_id.
struct WorldContext {
  std::string base_dir;
  const FrameTable* frames = nullptr;
  /// Set to stableHash of the included world file's bytes when there is one, the mesh files'
  /// hashes folded in when meshes are read from files.
  std::uint64_t* included_hash = nullptr;
};

/// world: {collision_objects: [...], file: PATH, offset: pose}; shape poses composed into
/// the world frame; the objects of the included file first, ids unique across both.
std::vector<CollisionObject> readWorld(const YamlNode& world, const WorldContext& context);

/// support: the id of a single-box collision object whose top face is level (rotated only
/// about z); fails at it otherwise. Returns the box's yaw reduced to (-pi/4, pi/4], 0 when it
/// is a multiple of 90 degrees (within 1e-6 in the rotation matrix): the yaw of the frame the
/// scene is expressed in (Scene::frame).
double supportYaw(const YamlNode& support, const std::vector<CollisionObject>& world);

/// support: as supportYaw(), in a frame where the box is turned by a multiple of 90 degrees;
/// its top face.
SupportSpec readSupport(const YamlNode& support, const std::vector<CollisionObject>& world);

/// constraint: {type: edge | plane, clearance, edges | sides, overhang, step, ik_attempts};
/// one surface per hand-entered edge, one for the plane, or the sides to compute the
/// surface on (conventions in scenes/README.md).
void readConstraint(const YamlNode& constraint, const SupportSpec& support,
                    const ObjectSpec& object, Scene& scene);

}  // namespace scene_detail
}  // namespace pgb
