// Body spheres: the sphere approximation of the robot used by CHOMP's obstacle
// and self-collision costs, generated from the links' collision primitives.
#pragma once

#include <map>
#include <vector>

#include "core/option_table.h"
#include "robot/kinematics.h"

namespace pgb {

struct BodySphere {
  int link = 0;                ///< link index
  int frame = 0;               ///< frame it moves with (0 = static)
  Vec3 center = Vec3::Zero();  ///< centre in the frame
  double radius = 0.0;         ///< m
};

struct SphereOptions {
  /// Largest distance (m) any sphere may reach outside its primitive; smaller means
  /// more, tighter spheres. Must be > 0.
  double tolerance_m = 0.02;
  /// Links whose spheres are given explicitly (centre and radius in the link frame).
  std::map<std::string, std::vector<std::pair<Vec3, double>>> overrides;
  /// Generate spheres for links attached to frame 0 (static links) too.
  bool include_static = false;
  /// tolerance_m, as the config's `context.spheres` map names it (overrides and
  /// include_static are set for every run: experiment/scene_setup.h runContextOptions).
  static const OptionTable<SphereOptions>& fields();
  /// Throws InputError naming the field when an option is out of range.
  void validate() const;
};

/// Spheres covering one primitive (every point of the shape lies inside a sphere),
/// centres in the shape's parent frame, each reaching at most tolerance_m outside.
std::vector<std::pair<Vec3, double>> coverShape(const Shape& s, double tolerance_m);

/// Spheres for every link of the model with collision geometry (static links only
/// when options.include_static), overrides applied.
std::vector<BodySphere> generateBodySpheres(const RobotModel& model, const SphereOptions& options);

/// World centres of spheres at the current kinematics (data after forwardKinematics).
void sphereCenters(const KinematicsData& data, const std::vector<BodySphere>& spheres,
                   std::vector<Vec3>& centers);

}  // namespace pgb
