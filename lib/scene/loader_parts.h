// Internal to loader.cpp: readers of the scene file's sections. Each takes the
// section's node and throws InputError at the offending key.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "scene/yaml_reader.h"

namespace pgb {
namespace scene_detail {

/// world: {collision_objects: [...]}; shape poses composed into the world frame.
std::vector<CollisionObject> readWorld(const YamlNode& world);

/// support: the id of a single-box collision object, rotated only about z by a
/// multiple of 90 degrees; its top face.
SupportSpec readSupport(const YamlNode& support, const std::vector<CollisionObject>& world);

/// constraint: {type: edge | plane, clearance, edges}; one surface per edge or one
/// for the plane (conventions in scenes/README.md).
std::vector<ConstraintSurface> readConstraint(const YamlNode& constraint,
                                              const SupportSpec& support, const ObjectSpec& object);

}  // namespace scene_detail
}  // namespace pgb
