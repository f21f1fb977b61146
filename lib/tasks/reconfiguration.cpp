#include "tasks/reconfiguration.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pgb {

Reconfiguration::Reconfiguration(const TaskContext& ctx, const PushOptions& options,
                                 const PushArmOptions* push_arm) {
  const auto t0 = std::chrono::steady_clock::now();
  problem_ = std::make_unique<PushProblem>(fromScene(ctx.scene(), options));
  if (push_arm) reach_map_time_s_ = restrictToArmReach(ctx, *problem_, *push_arm);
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

std::optional<Reconfiguration::Best> Reconfiguration::argminOnSurface(const TaskContext& ctx,
                                                                      Rng& rng,
                                                                      double step_m) const {
  const Scene& scene = ctx.scene();
  struct Candidate {
    double cost;
    SurfacePoint p;
  };
  std::vector<Candidate> cands;
  for (const SurfacePoint& p : surfaceGrid(scene, step_m, 2 * M_PI / problem_->numHeadings())) {
    const Iso3 pose = surfacePose(scene, p);
    if (!reachable(pose)) continue;
    cands.push_back({cost(pose), p});
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.p.free.x() < b.p.free.x());
  });
  KinematicsData data(ctx.model());
  const VecX home = scene.robot.home ? *scene.robot.home : VecX::Zero(ctx.model().dof());
  for (const Candidate& c : cands) {
    const Iso3 pose = surfacePose(scene, c.p);
    const GoalSolution g = ctx.solveGrasp(pose, home, rng, data, 4);
    if (g.collision_free) return Best{c.p, pose, c.cost, g.q};
  }
  return std::nullopt;
}

}  // namespace pgb
