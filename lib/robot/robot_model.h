// RobotModel: the immutable description of one kinematic chain of a URDF robot
// (loaded with urdfdom), plus every other link of the URDF as rigid geometry.
//
// Frames: frame 0 is the chain's base link; frame k (1..dof) is the child link
// of the k-th movable joint of the chain. Every URDF link is attached to exactly
// one frame with a constant offset: links of the chain, links hanging from them
// through joints that are not part of the chain (held at position 0, e.g. hand
// fingers), and links elsewhere in the tree (torso, other arm) attached to frame 0.
// The whole model is placed in the world by base_pose (world <- base link).
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

struct JointInfo {
  enum class Type { Revolute, Prismatic };
  std::string name;
  Type type = Type::Revolute;
  Iso3 origin = Iso3::Identity();  ///< previous frame -> this joint's frame at q = 0
  Vec3 axis = Vec3::UnitZ();       ///< unit axis in the joint frame
  double lower = 0.0;              ///< rad or m
  double upper = 0.0;              ///< rad or m
  double velocity = 0.0;           ///< rad/s or m/s (URDF <limit velocity>)
  double effort = 0.0;             ///< N·m or N (URDF <limit effort>)
  bool continuous = false;         ///< URDF "continuous": limits set to ±pi
};

struct LinkInfo {
  std::string name;
  int frame = 0;                   ///< frame the link moves with (0 = base)
  Iso3 offset = Iso3::Identity();  ///< frame -> link
  std::vector<Shape> collision;    ///< collision primitives, poses in the link frame
  double mass = 0.0;               ///< kg
  Vec3 com = Vec3::Zero();         ///< centre of mass in the link frame, m
  int parent = -1;                 ///< parent link index in the URDF tree (-1 for the root)
};

class RobotModel {
 public:
  /// Loads a URDF file and selects the chain base_link -> tip_link.
  /// Throws InputError naming the file when it cannot be read or parsed, when a link
  /// is missing, when tip is not below base, or when a mesh is the only collision geometry.
  static RobotModel fromUrdfFile(const std::string& path, const std::string& base_link,
                                 const std::string& tip_link);
  /// Same from a URDF string; source_name is used in error messages.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& base_link,
                                   const std::string& tip_link,
                                   const std::string& source_name = "<string>");

  const std::string& name() const { return name_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<JointInfo>& joints() const { return joints_; }
  const std::vector<LinkInfo>& links() const { return links_; }
  const LinkInfo& link(int i) const { return links_.at(static_cast<size_t>(i)); }
  /// Index of a link by name, -1 when there is none.
  int linkIndex(const std::string& name) const;
  int baseLink() const { return base_link_; }
  int tipLink() const { return tip_link_; }

  /// The joints' limits (built once with the model: reading them allocates nothing).
  const VecX& lowerLimits() const { return lower_; }
  const VecX& upperLimits() const { return upper_; }
  VecX velocityLimits() const;
  VecX effortLimits() const;
  /// True when every joint of q lies within its limits (tolerance tol).
  bool withinLimits(const VecX& q, double tol = 0.0) const;

  /// World pose of the base link.
  const Iso3& basePose() const { return base_pose_; }
  void setBasePose(const Iso3& T) { base_pose_ = T; }

  /// True when links a and b are joined by one URDF joint or move with the same frame
  /// and touch by construction; such pairs are not checked for self collision.
  bool adjacent(int a, int b) const;

 private:
  std::string name_;
  std::vector<JointInfo> joints_;
  VecX lower_, upper_;  ///< joints_' limits
  std::vector<LinkInfo> links_;
  int base_link_ = 0;
  int tip_link_ = 0;
  Iso3 base_pose_ = Iso3::Identity();
};

}  // namespace pgb
