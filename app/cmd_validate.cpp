// `pregrasp-bench validate FILE...`: loads and checks scenes, reports the robot's
// DOF, the obstacle count, whether the goal is reachable by IK and, when the goal has an
// approach, whether the straight insertion is feasible. Writes nothing. Exit 2 when any
// file is malformed, 1 when a goal is unreachable or an insertion infeasible, else 0.
#include <iostream>

#include "app/command.h"
#include "core/error.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"
#include "tasks/context.h"

namespace pgb::app {
namespace {

int runValidate(const std::vector<std::string>& files) {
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
      auto files = std::make_shared<std::vector<std::string>>();
      sub.add_option("files", *files, "scene YAML files")->required();
      return [files] { return runValidate(*files); };
    });

}  // namespace
}  // namespace pgb::app
