// `pregrasp-bench optimize SCENE --seed K [--seeds FILE] [--mode M] [--out FILE.json]`:
// runs CHOMP on one seed trajectory of a scene and writes the trajectory and its costs.
//   --mode start-set        start free on the seed's piece of the constraint surface (default)
//   --mode reconfiguration  ... plus the pushing cost u_R* as the start cost (eq. 5)
//   --mode plain            single-goal CHOMP with the seed's start fixed
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command.h"
#include "app/json_output.h"
#include "chomp/optimizer.h"
#include "core/error.h"
#include "scene/loader.h"
#include "tasks/reconfiguration.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"

namespace pgb::app {
namespace {

struct OptimizeArgs {
  std::string scene, seeds, out, mode = "start-set";
  int seed = 0;
};

std::vector<std::vector<double>> rows(const MatX& m) {
  std::vector<std::vector<double>> out(static_cast<size_t>(m.rows()));
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) out[static_cast<size_t>(r)].push_back(m(r, c));
  return out;
}

int runOptimize(const OptimizeArgs& a) {
  if (a.mode != "start-set" && a.mode != "reconfiguration" && a.mode != "plain")
    throw InputError("--mode: expected start-set, reconfiguration or plain, got '" + a.mode + "'");
  const TaskContext ctx(loadScene(a.scene), ContextOptions{});
  const std::string seeds_file =
      a.seeds.empty()
          ? (std::filesystem::path(a.scene).parent_path() / "seeds" / (ctx.scene().name + ".yaml"))
                .string()
          : a.seeds;
  const SeedSet set = loadSeeds(seeds_file, ctx);
  if (a.seed < 0 || a.seed >= static_cast<int>(set.seeds.size()))
    throw InputError("--seed: expected an index in 0.." + std::to_string(set.seeds.size() - 1) +
                     " of " + seeds_file + ", got " + std::to_string(a.seed));
  const Seed& seed = set.seeds[static_cast<size_t>(a.seed)];
  std::unique_ptr<Reconfiguration> rec;
  std::unique_ptr<PushStartCost> cost;
  if (a.mode == "reconfiguration") {
    rec = std::make_unique<Reconfiguration>(ctx, PushOptions{});
    cost = std::make_unique<PushStartCost>(rec->costMap());
  }
  const int surface = a.mode == "plain" ? -1 : seed.point.surface;
  const ChompProblem problem = transportProblem(ctx, surface, cost.get());
  ChompOptions options;
  const MatX xi0 = straightLine(seed.start, set.goal, options.n_points);
  const ChompResult r = optimizeTrajectory(problem, options, xi0);

  KinematicsData data(ctx.model());
  const Pose2 grasp = planarOf(ctx.objectPose(r.trajectory.row(0).transpose(), data));
  int segment = -1;
  const CollisionReport coll = ctx.checker().checkTrajectory(r.trajectory, data, 0.04, &segment);
  nlohmann::json j;
  j["scene"] = ctx.scene().name;
  j["seed"] = a.seed;
  j["mode"] = a.mode;
  j["status"] = toString(r.status);
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["time_s"] = r.time_total_s;
  j["time_per_iteration_s"] = r.time_per_iteration_s;
  j["constraint_residual"] = r.constraint_residual;
  j["costs"] = {{"smoothness", r.costs.smoothness},
                {"obstacle", r.costs.obstacle},
                {"self", r.costs.self},
                {"start", r.costs.start},
                {"total", r.costs.total()}};
  j["grasp_pose"] = {{"x", grasp.x}, {"y", grasp.y}, {"theta", grasp.theta}};
  j["collision_free"] = !coll.collision;
  if (coll.collision) j["collision"] = {{"pair", coll.pair}, {"segment", segment}};
  if (rec) j["reconfiguration_cost_m"] = rec->costMap().value(grasp);
  j["cost_history"] = r.cost_history;
  j["trajectory"] = rows(r.trajectory);
  writeJson(j, a.out);
  std::cerr << ctx.scene().name << " seed " << a.seed << " (" << a.mode
            << "): " << toString(r.status) << ", " << r.iterations << " iterations, "
            << r.time_total_s << " s, cost " << r.costs.total()
            << (coll.collision ? ", IN COLLISION (" + coll.pair + ")" : ", collision-free") << "\n";
  return r.status == ChompStatus::Numerical ? kExitCheckFailed : kExitOk;
}

const CommandRegistrar kRegistrar(
    "optimize", "Run CHOMP on one seed of a scene; write the trajectory and its costs (JSON)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<OptimizeArgs>();
      sub.add_option("scene", a->scene, "scene YAML file")->required();
      sub.add_option("--seed", a->seed, "seed index in the seed file")->required();
      sub.add_option("--seeds", a->seeds, "seed file (default: scenes/seeds/<scene>.yaml)");
      sub.add_option("--mode", a->mode, "start-set | reconfiguration | plain");
      sub.add_option("--out", a->out, "write the JSON here instead of stdout");
      return [a] { return runOptimize(*a); };
    });

}  // namespace
}  // namespace pgb::app
