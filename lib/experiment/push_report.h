// What `pregrasp-bench push` writes of a scene's push to a pose, set up as the runs set it up:
// the cost map's summary, u_R as the runs score it (the least-cost push the arm follows) and
// the lattice's own cost, the push path with its pushed sides, and the push arm's verdict,
// trajectory and (when it re-planned) the path it followed.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "experiment/scene_setup.h"

namespace pgb::bench {

struct PushVerdict {
  bool reachable = false;    ///< a push path to the pose exists on the lattice
  bool arm_follows = false;  ///< ... and an arm follows it
  std::string arm_message;   ///< why not, when it does not
  std::size_t reachable_states = 0;
};

/// Adds the push's fields to j (target, cost_map, cost_m, lattice_cost_m, reachable,
/// path_length_m, push_path, push_arm) and returns the verdict.
PushVerdict addPushReport(SceneSetup& setup, const Pose2& target, nlohmann::json& j);

}  // namespace pgb::bench
