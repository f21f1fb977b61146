// `pregrasp-bench push SCENE [--config FILE] [--to x,y,theta] [--out FILE.json]`: builds the
// scene's pushing cost map, extracts the push to a pose (default: the least-cost graspable
// pose on the constraint surface), checks that the arm can follow it, writes JSON. The scene
// is set up as `run` sets it up (bench::SceneSetup), with the config's options. Exit 0 when
// the arm can follow the push, 1 (the JSON still written) when the pose is not reachable by
// pushing or no arm can follow the push.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "core/error.h"
#include "experiment/algorithms.h"
#include "push/push_model.h"
#include "push/push_summary.h"
#include "records/runner_options.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"
#include "tasks/push_arm.h"
#include "tasks/reconfiguration.h"

namespace pgb::app {
namespace {

struct PushArgs {
  std::string scene;
  std::vector<double> to;
  std::string out;
  std::string config;
  std::uint64_t rng_seed = 1;
  bool rng_seed_given = false;
  bool arm_aware = false;
};

int runPush(const PushArgs& a) {
  // The scene as `run` sets it up (context, lattice, cost map, argmin, push arm), with the
  // config's options: the cost and push-arm verdict are those of the run records.
  bench::RunnerOptions options;
  if (!a.config.empty()) {
    if (a.arm_aware)
      throw InputError("--arm-aware: not with --config (the config's arm_aware_push decides)");
    options = bench::loadRunnerOptions(a.config);
  } else {
    // As the paper: the lattice knows nothing of the arm, the arm's motion is found after
    // and failing edges are removed. --arm-aware restricts the lattice beforehand.
    options.arm_aware_push = a.arm_aware;
  }
  if (a.rng_seed_given) options.master_seed = a.rng_seed;
  const auto setup =
      namingFile(a.scene, [&] { return std::make_unique<bench::SceneSetup>(a.scene, options); });
  // The reach map is the same for any thread count: use every core.
  setup->setPrecomputeThreads(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const TaskContext& ctx = setup->context();
  const Reconfiguration& rec = setup->reconfiguration();
  nlohmann::json j;
  j["scene"] = ctx.scene().name;
  Pose2 target;
  if (!a.to.empty()) {
    if (a.to.size() != 3)
      throw InputError("--to: expected x,y,theta, got " + std::to_string(a.to.size()) + " values");
    target = Pose2{a.to[0], a.to[1], a.to[2]};
    j["target_source"] = "--to";
  } else {
    const auto& best = setup->argmin();
    if (!best) {
      if (setup->surface().cells.empty())
        std::cerr << "error: the constraint surface has no edge piece to take o* from (a plane "
                     "piece, as the drill's): give the target with --to\n";
      else
        std::cerr << "error: no graspable pose on the constraint surface is reached by a push "
                     "the arm can follow\n";
      return kExitCheckFailed;
    }
    target = planarOf(best->pose);
    j["target_source"] = "argmin of u_R* on the constraint surface";
    j["grasp_configuration"] = std::vector<double>(best->q.data(), best->q.data() + best->q.size());
  }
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
  j["cost_m"] = setup->startCost().value(target, nullptr);
  j["lattice_cost_m"] = rec.costMap().value(target);
  j["reachable"] = sum.path_found;
  j["path_length_m"] = sum.path_length_m;
  for (const PushWaypoint& w : sum.path) j["push_path"].push_back({w.x, w.y, w.theta, w.side});
  bool arm_follows = false;
  std::string arm_message;
  if (sum.path_found) {
    const PushArmResult& arm = setup->pushArm(goal);
    arm_follows = arm.feasible;
    arm_message = arm.message;
    j["push_arm"] = {{"feasible", arm.feasible},
                     {"message", arm.message},
                     {"replans", arm.replans},
                     {"time_s", arm.time_s}};
    for (size_t i = 0; i < arm.arm.size(); ++i) {
      const VecX& q = arm.arm[i];
      j["push_arm"]["trajectory"].push_back(std::vector<double>(q.data(), q.data() + q.size()));
      j["push_arm"]["arm"].push_back(
          ctx.pushArms()[static_cast<size_t>(arm.arm_index[i])].tip_link);
    }
    if (arm.replans > 0) {
      j["push_arm"]["path"] = nlohmann::json::array();
      for (const PathSample& s : arm.samples)
        j["push_arm"]["path"].push_back({s.object.x, s.object.y, s.object.theta, toString(s.side)});
    }
  }
  writeJson(j, a.out);
  if (!a.out.empty())
    std::cerr << a.out << ": " << sum.reachable << " reachable states in " << rec.buildTime()
              << " s\n";
  // The verdict of the run records: a push the arm cannot follow is no push.
  if (!sum.path_found) {
    std::cerr << "no push path: the pose is not reachable by pushing\n";
  } else if (!arm_follows) {
    std::cerr << "push path found, but no arm can follow it: " << arm_message << "\n";
  } else {
    std::cerr << "push path found and followed by the arm\n";
  }
  return sum.path_found && arm_follows ? kExitOk : kExitCheckFailed;
}

const CommandRegistrar kRegistrar(
    "push", "Pushing cost map of a scene and the push path to a pose (JSON)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<PushArgs>();
      sub.add_option("scene", a->scene, "scene YAML file")->required();
      sub.add_option("--to", a->to,
                     "target object pose x,y,theta (m, m, rad); default: the "
                     "least-cost graspable pose on the constraint surface")
          ->delimiter(',')
          ->check(finiteNumber());
      sub.add_option("--out", a->out, "write the JSON here instead of stdout");
      sub.add_option("--config", a->config,
                     "runner options, as for run: the push, push_arm, context and "
                     "arm_aware_push settings of the runs");
      CLI::Option* rng = sub.add_option("--rng-seed", a->rng_seed,
                                        "master seed of the IK draws (overrides the config's)")
                             ->check(nonNegativeInteger());
      sub.add_flag("--arm-aware", a->arm_aware,
                   "without --config: restrict the lattice to sides the arm can push (tool "
                   "reach map)");
      return [a, rng] {
        a->rng_seed_given = rng->count() > 0;
        return runPush(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
