// Loading and validating scene files (format: scenes/README.md) into a Scene.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"

namespace pgb {

/// Reads, parses and validates the scene file at `path`; relative paths inside it
/// resolve against the file's directory.
/// @throws InputError naming file:line:column, the key path, what was expected and
///         what was found.
Scene loadScene(const std::string& path);

/// As loadScene, from YAML text. `file_for_messages` is used in messages and as
/// Scene::file (its stem is the default name); relative paths resolve against
/// `base_dir`.
Scene parseScene(std::string yaml, const std::string& file_for_messages,
                 const std::string& base_dir);

/// The kinematic chain base_link -> tip_link of a URDF, as urdfChain() finds it.
struct UrdfChain {
  enum class Status {
    Ok,
    Unreadable,        ///< file missing or not a valid URDF
    NoBaseLink,        ///< base_link is not a link of the model
    NoTipLink,         ///< tip_link is not a link of the model
    TipNotBelowBase,   ///< tip_link is not a descendant of (or equal to) base_link
    UnsupportedJoint,  ///< a floating or planar joint lies on the chain
  };
  Status status = Status::Ok;
  std::string message;              ///< what went wrong; empty when Ok
  std::vector<std::string> joints;  ///< movable (revolute, continuous, prismatic), base to tip
  std::vector<std::string> links;   ///< every link of the model, sorted
  std::uint64_t hash = 0;           ///< stableHash of the URDF file's bytes (when readable)
};

/// Parses the URDF at `urdf_path` with urdfdom and finds the movable joints from
/// `base_link` down to `tip_link` (joints.size() is the chain's DOF). Never throws.
UrdfChain urdfChain(const std::string& urdf_path, const std::string& base_link,
                    const std::string& tip_link);

/// Joint names of urdfChain(), or InputError(message) if the chain is not Ok.
std::vector<std::string> urdfChainJointNames(const std::string& urdf_path,
                                             const std::string& base_link,
                                             const std::string& tip_link);

}  // namespace pgb
