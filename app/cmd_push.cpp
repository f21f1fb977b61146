// `pregrasp-bench push SCENE [--config FILE] [--to x,y,theta] [--out FILE.json]`: builds the
// scene's pushing cost map, extracts the push to a pose (default: the least-cost graspable
// pose on the constraint surface), checks that the arm can follow it, writes JSON. The scene
// is set up as `run` sets it up (bench::SceneSetup), with the config's options. Exit 0 when
// the arm can follow the push, 1 (the JSON still written) when the pose is not reachable by
// pushing or no arm can follow the push.
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "core/error.h"
#include "experiment/push_report.h"
#include "experiment/scene_setup.h"
#include "records/runner_options.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"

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
  nlohmann::json j;
  j["scene"] = setup->context().scene().name;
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
  const bench::PushVerdict v = bench::addPushReport(*setup, target, j);
  writeJson(j, a.out);
  if (!a.out.empty())
    std::cerr << a.out << ": " << v.reachable_states << " reachable states in "
              << setup->reconfiguration().buildTime() << " s\n";
  // The verdict of the run records: a push the arm cannot follow is no push.
  if (!v.reachable) {
    std::cerr << "no push path: the pose is not reachable by pushing\n";
  } else if (!v.arm_follows) {
    std::cerr << "push path found, but no arm can follow it: " << v.arm_message << "\n";
  } else {
    std::cerr << "push path found and followed by the arm\n";
  }
  return v.reachable && v.arm_follows ? kExitOk : kExitCheckFailed;
}

const CommandRegistrar kPushRegistrar(
    "push", "Pushing cost map of a scene and the push path to a pose (JSON)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<PushArgs>();
      sub.add_option("scene", a->scene, "scene YAML file")->required();
      sub.add_option("--to", a->to,
                     "target object pose x,y,theta (m, m, rad); default: the "
                     "least-cost graspable pose on the constraint surface")
          ->delimiter(',')
          ->check(finiteNumber());
      sub.add_option("--out", a->out, "write the JSON here instead of stdout")
          ->check(nonEmptyPath());
      sub.add_option("--config", a->config,
                     "runner options, as for run: the push, push_arm, context and "
                     "arm_aware_push settings of the runs")
          ->check(nonEmptyPath());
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
