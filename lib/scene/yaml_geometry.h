// Geometric values in YAML input files: vectors, quaternions (x y z w) and poses,
// in the list form [x, y, z] or the MoveIt message form {x: .., y: .., z: ..}.
#pragma once

#include "core/geometry.h"
#include "scene/yaml_reader.h"

namespace pgb {

/// Tolerance on |norm(q) - 1| of a quaternion read from a file. Real files carry hand-typed
/// rotations such as (0.70, -0.70, 0, 0), norm 0.99: they are meant as rotations and are
/// normalised; a quaternion farther from unit length is taken for a mistake.
constexpr double kQuaternionNormTolerance = 0.02;

/// [x, y] or {x: .., y: ..}, finite.
Eigen::Vector2d readVec2(const YamlNode& n);
/// [x, y, z] or {x: .., y: .., z: ..}, finite.
Vec3 readVec3(const YamlNode& n);
/// [x, y, z, w] or {x: .., y: .., z: .., w: ..}; must be unit within
/// kQuaternionNormTolerance; returned normalised.
Eigen::Quaterniond readQuaternion(const YamlNode& n);
/// {position: vec3, orientation: quaternion}; position defaults to 0, orientation to
/// identity; no other keys.
Iso3 readPose(const YamlNode& n);

}  // namespace pgb
