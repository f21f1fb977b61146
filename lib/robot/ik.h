// Numerical inverse kinematics: damped least squares with joint-limit clamping
// and seeded random restarts. Reports failure instead of returning a pose that
// misses the target.
#pragma once

#include "core/option_table.h"
#include "core/rng.h"
#include "robot/kinematics.h"

namespace pgb {

struct IkOptions {
  int max_iterations = 150;                 ///< per attempt
  int restarts = 30;                        ///< random restarts after the seeded attempt
  double position_tolerance_m = 1e-4;       ///< success threshold on the position error
  double orientation_tolerance_rad = 1e-3;  ///< success threshold on the rotation error
  double damping = 1e-2;                    ///< DLS damping lambda (dimensionless, squared in use)
  double max_step_rad = 0.3;                ///< cap on a joint step per iteration
  /// Axis of the target frame (in that frame) about which rotation is left free, e.g.
  /// (0, 0, 1) for a tool whose roll about its approach axis does not matter (a 5-D
  /// target). Zero: the full 6-D pose is matched.
  Vec3 free_axis = Vec3::Zero();
  /// The fields above but free_axis (set by the task), as the config's `context.ik` map
  /// names them (core/option_table.h).
  static const OptionTable<IkOptions>& fields();
  void validate() const;  ///< InputError "context.ik.<field>: ..." for a field out of bounds
};

struct IkResult {
  bool success = false;
  VecX q;  ///< solution (best attempt when not successful)
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int attempts = 0;
};

/// Finds q within joint limits with linkPose(link) * offset == target (world).
/// Starts from q_seed, then from uniform random configurations drawn from rng.
IkResult solveIk(const RobotModel& model, KinematicsData& data, int link, const Iso3& offset,
                 const Iso3& target, const VecX& q_seed, const IkOptions& options, Rng& rng);

}  // namespace pgb
