#include "tasks/reconfiguration.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pgb {

Reconfiguration::Reconfiguration(const TaskContext& ctx, const PushOptions& options,
                                 const PushArmOptions* push_arm) {
  const auto t0 = std::chrono::steady_clock::now();
  problem_ = std::make_unique<PushProblem>(fromScene(ctx.scene(), options));
  if (push_arm)
    reach_map_time_s_ =
        restrictToArmReach(ctx, *problem_, *push_arm, push_arm->reach_map_resolution_m);
  ctc_ = computeCostToCome(*problem_);
  map_ = std::make_unique<StartCostMap>(*problem_, ctc_);
  build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
                  reach_map_time_s_;
}

double Reconfiguration::cost(const Iso3& object_pose) const {
  return map_->value(planarOf(object_pose));
}

bool Reconfiguration::reachable(const Iso3& object_pose) const {
  return map_->reachable(planarOf(object_pose));
}

}  // namespace pgb
