// `validate --torque` for a drill scene: whether the arm can hold the drill at its goal and at
// each seed's initial pose o_s within the URDF's effort limits (drill/drill_holding.h), and,
// with `optimum`, the brute-force pose of least torque for the first seed beside the best pure
// rotation about o_s.
#pragma once

#include <cstdint>
#include <ostream>

#include "experiment/algorithms.h"

namespace pgb::bench {

struct DrillTorqueReportOptions {
  bool optimum = false;          ///< also the brute-force optimum (seed 0)
  double step_m = 0.02;          ///< its grid in x and y
  double yaw_step_rad = 0.2618;  ///< its grid in heading (15 degrees)
  std::uint64_t rng_seed = 1;    ///< seeds every IK generator
};

/// Writes indented lines "  torque: ..." (and "  torque optimum: ...") to out. Returns the
/// number of seeds whose grasp at o_s exceeds the limits.
int reportDrillTorques(std::ostream& out, const SceneSetup& setup,
                       const DrillTorqueReportOptions& options);

}  // namespace pgb::bench
