#include "experiment/push_report.h"

#include <vector>

#include "push/push_model.h"
#include "push/push_summary.h"
#include "tasks/push_arm.h"
#include "tasks/reconfiguration.h"

namespace pgb::bench {

namespace {

nlohmann::json armJson(const TaskContext& ctx, const PushArmResult& arm) {
  nlohmann::json out = {{"feasible", arm.feasible},
                        {"message", arm.message},
                        {"replans", arm.replans},
                        {"time_s", arm.time_s}};
  for (size_t i = 0; i < arm.arm.size(); ++i) {
    const VecX& q = arm.arm[i];
    out["trajectory"].push_back(std::vector<double>(q.data(), q.data() + q.size()));
    out["arm"].push_back(ctx.pushArms()[static_cast<size_t>(arm.arm_index[i])].tip_link);
  }
  if (arm.replans > 0) {
    out["path"] = nlohmann::json::array();
    for (const PathSample& s : arm.samples)
      out["path"].push_back({s.object.x, s.object.y, s.object.theta, toString(s.side)});
  }
  return out;
}

}  // namespace

PushVerdict addPushReport(SceneSetup& setup, const Pose2& target, nlohmann::json& j) {
  const Reconfiguration& rec = setup.reconfiguration();
  const PushProblem& pb = rec.problem();
  const StateId goal = pb.nearestState(target);
  const PushSummary sum = summarize(pb, rec.costToCome(), goal);
  j["target"] = {{"x", target.x}, {"y", target.y}, {"theta", target.theta}};
  j["cost_map"] = {{"status", sum.status},
                   {"states", sum.states},
                   {"reachable", sum.reachable},
                   {"max_cost_m", sum.max_cost_m},
                   {"search_time_s", sum.time_s},
                   {"build_time_s", rec.buildTime()},
                   {"reach_map_time_s", rec.reachMapTime()},
                   {"turning_radius_m", sum.turning_radius_m}};
  // u_R as the runs score it (the least-cost push the arm follows), and the lattice's own.
  j["cost_m"] = setup.startCost().value(target, nullptr);
  j["lattice_cost_m"] = rec.costMap().value(target);
  j["reachable"] = sum.path_found;
  j["path_length_m"] = sum.path_length_m;
  for (const PushWaypoint& w : sum.path) j["push_path"].push_back({w.x, w.y, w.theta, w.side});
  PushVerdict v;
  v.reachable = sum.path_found;
  v.reachable_states = sum.reachable;
  if (sum.path_found) {
    const PushArmResult& arm = setup.pushArm(goal);
    v.arm_follows = arm.feasible;
    v.arm_message = arm.message;
    j["push_arm"] = armJson(setup.context(), arm);
  }
  return v;
}

}  // namespace pgb::bench
