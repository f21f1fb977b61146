// `pregrasp-bench validate FILE...`: loads and checks scenes, reports the robot's
// DOF, the obstacle count, whether the goal is reachable by IK and, when the goal has an
// approach, whether the straight insertion is feasible; with --surface, for a book scene,
// how much of the constraint surface is graspable and how much of that a push the arm can
// follow reaches (tasks/surface_feasibility.h; the push and push_arm options of --config).
// Writes nothing. Exit 2 when any file is malformed, 1 when a goal is unreachable or an
// insertion infeasible, else 0.
#include <algorithm>
#include <iostream>
#include <thread>

#include "app/command.h"
#include "bench/runner_options.h"
#include "core/error.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"
#include "tasks/context.h"
#include "tasks/surface_feasibility.h"

namespace pgb::app {
namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  bool surface = false;
  std::string config;
};

void printSurface(const TaskContext& ctx, const bench::RunnerOptions& options) {
  // The lattice as the runs build it (bench::SceneSetup): restricted to the sides the arm can
  // push when the options say so.
  PushArmOptions arm = options.push_arm;
  arm.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Reconfiguration rec(ctx, options.push, options.arm_aware_push ? &arm : nullptr);
  const SurfaceFeasibility f =
      computeSurfaceFeasibility(ctx, rec, options.push_arm, options.master_seed);
  int graspable = 0, reachable = 0, feasible = 0;
  for (const SurfaceCell& c : f.cells) {
    graspable += c.graspable;
    reachable += c.graspable && c.reachable;
    feasible += c.arm_feasible;
  }
  std::cout << "  surface: " << f.cells.size() << " cells at " << formatNumber(f.step_m)
            << " m; graspable " << graspable << " (" << formatNumber(f.graspable_length_m)
            << " m of edge), of those reachable by pushing " << reachable
            << ", reachable by a push the arm follows " << feasible << " ("
            << formatNumber(f.feasible_length_m) << " m); " << f.searches
            << " searches after removals, " << formatNumber(f.time_s) << " s\n";
}

int runValidate(const ValidateArgs& a) {
  const std::vector<std::string>& files = a.files;
  bench::RunnerOptions options;
  if (!a.config.empty()) options = bench::loadRunnerOptions(a.config);
  int rc = kExitOk;
  for (const std::string& file : files) {
    try {
      const TaskContext ctx =
          namingFile(file, [&] { return TaskContext(loadScene(file), ContextOptions{}); });
      const Scene& s = ctx.scene();
      const GoalSolution& g = ctx.goal();
      std::cout << file << ": " << toString(s.task) << " scene '" << s.name << "', robot "
                << ctx.model().name() << " (" << ctx.model().dof() << " DOF), " << s.world.size()
                << " collision objects, " << s.constraint.size() << " constraint surface(s); goal "
                << (g.collision_free ? "reachable by IK, collision-free"
                                     : "NOT reachable: " + g.message);
      const InsertionPlan& ins = ctx.insertion();
      if (s.goal.approach) {
        std::cout << "; insertion of " << formatNumber(s.goal.approach->distance_m) << " m "
                  << (ins.feasible ? "feasible (" + std::to_string(ins.waypoints.rows() - 1) +
                                         " steps, collision-free)"
                                   : "NOT feasible: " + ins.message);
      }
      std::cout << "\n";
      if (a.surface && s.task == TaskType::Book) printSurface(ctx, options);
      if ((!g.collision_free || !ins.feasible) && rc == kExitOk) rc = kExitCheckFailed;
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      rc = kExitBadInput;
    }
  }
  return rc;
}

const CommandRegistrar kRegistrar(
    "validate", "Load and check scene files (exit 2: malformed, 1: goal unreachable)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<ValidateArgs>();
      sub.add_option("files", a->files, "scene YAML files")->required();
      sub.add_flag("--surface", a->surface,
                   "book scenes: the graspable surface and the part of it a push the arm "
                   "can follow reaches");
      sub.add_option("--config", a->config,
                     "runner options, as for run: the push and push_arm settings of --surface");
      return [a] { return runValidate(*a); };
    });

}  // namespace
}  // namespace pgb::app
