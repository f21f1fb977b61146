// `pregrasp-bench validate FILE...`: loads and checks scenes, reports the robot's
// DOF, the obstacle count, whether the goal is reachable by IK and, when the goal has an
// approach, whether the straight insertion is feasible; with --surface, for a book scene,
// how much of the constraint surface is graspable and how much of that a push the arm can
// follow reaches (tasks/surface_feasibility.h; the push and push_arm options of --config);
// with --torque, for a drill scene, the static torques of holding the tool at the goal and
// at every seed's o_s (experiment/drill_torque_report.h). Writes nothing. Exit 2 when any file is
// malformed, 1 when a goal is unreachable, an insertion infeasible, no pose of the surface
// graspable or a world object inside the robot's fixed links (core/error.h WorldError), else 0.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli_checks.h"
#include "app/command.h"
#include "core/error.h"
#include "experiment/drill_torque_report.h"
#include "experiment/scene_report.h"
#include "records/runner_options.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"
#include "tasks/context.h"

namespace pgb::app {
namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  bool surface = false;
  bool stability = false;
  bool torque = false;
  bool torque_optimum = false;
  std::string config;
};

int runValidate(const ValidateArgs& a) {
  const std::vector<std::string>& files = a.files;
  bench::RunnerOptions options;
  if (!a.config.empty()) options = bench::loadRunnerOptions(a.config);
  // The config's context.surface: the constraint surface its runs would use.
  ContextOptions context;
  context.surface = options.context.surface;
  int rc = kExitOk;
  for (const std::string& file : files) {
    try {
      const TaskContext ctx =
          namingFile(file, [&] { return TaskContext(loadScene(file), context); });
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
      if (!s.frame.isApprox(Iso3::Identity())) {
        const double yaw = std::atan2(s.frame.linear()(1, 0), s.frame.linear()(0, 0));
        std::cout << "  the support is turned by " << formatNumber(yaw)
                  << " rad: poses (records, pictures, the seed file) are in its frame, the world "
                     "turned by that yaw about z\n";
      }
      if (s.task == TaskType::Book) bench::reportPieces(std::cout, ctx);
      if ((a.surface || a.stability) && s.task == TaskType::Book)
        bench::reportSurface(std::cout, ctx, options, a.stability);
      if ((a.torque || a.torque_optimum) && s.task == TaskType::Drill) {
        bench::DrillTorqueReportOptions t;
        t.optimum = a.torque_optimum;
        t.rng_seed = options.master_seed;
        bench::reportDrillTorques(std::cout, bench::SceneSetup(file, options), t);
      }
      if ((!g.collision_free || !ins.feasible) && rc == kExitOk) rc = kExitCheckFailed;
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      rc = kExitBadInput;
    } catch (const WorldError& e) {
      // A valid world in which the task cannot be done: a finding, like an unreachable goal.
      std::cerr << "error: " << e.what() << "\n";
      if (rc == kExitOk) rc = kExitCheckFailed;
    }
  }
  return rc;
}

const CommandRegistrar kValidateRegistrar(
    "validate", "Load and check scene files (exit 2: malformed, 1: goal unreachable)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<ValidateArgs>();
      sub.add_option("files", a->files, "scene YAML files")->required();
      sub.add_flag("--surface", a->surface,
                   "book scenes: the graspable surface and the part of it a push the arm "
                   "can follow reaches");
      sub.add_flag("--stability", a->stability,
                   "with --surface: how many of the pushes and actions the arm cannot follow "
                   "it follows with 10x the IK attempts or another seed");
      sub.add_flag("--torque", a->torque,
                   "drill scenes: the static torque of holding the drill at the goal and at "
                   "each seed's o_s against the effort limits");
      sub.add_flag("--torque-optimum", a->torque_optimum,
                   "with --torque: the brute-force pose of least torque cost for seed 0 (2 cm, "
                   "15 degrees) and the best pure rotation about its o_s");
      sub.add_option("--config", a->config,
                     "runner options, as for run: the push and push_arm settings of --surface, "
                     "and context.surface (which constraint surface is printed)")
          ->check(nonEmptyPath());
      return [a] { return runValidate(*a); };
    });

}  // namespace
}  // namespace pgb::app
