// `pregrasp-bench validate FILE...`: loads and checks scenes, reports the robot's
// DOF, the obstacle count, whether the goal is reachable by IK and, when the goal has an
// approach, whether the straight insertion is feasible; with --surface, for a book scene,
// how much of the constraint surface is graspable and how much of that a push the arm can
// follow reaches (tasks/surface_feasibility.h; the push and push_arm options of --config).
// Writes nothing. Exit 2 when any file is malformed, 1 when a goal is unreachable or an
// insertion infeasible, else 0.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "experiment/drill_torque_report.h"
#include "records/runner_options.h"
#include "scene/loader.h"
#include "scene/yaml_reader.h"
#include "tasks/context.h"
#include "tasks/surface_feasibility.h"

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

int medianOf(std::vector<int> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void printSurface(const TaskContext& ctx, const bench::RunnerOptions& options, bool stability) {
  // The lattice as the runs build it (bench::SceneSetup): restricted to the sides the arm can
  // push when the options say so.
  PushArmOptions arm = options.push_arm;
  arm.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Reconfiguration rec(ctx, options.push, options.arm_aware_push ? &arm : nullptr);
  const SurfaceFeasibility f =
      computeSurfaceFeasibility(ctx, rec, options.push_arm, options.master_seed);
  int graspable = 0, reachable = 0, feasible = 0, both = 0;
  std::vector<int> placements;
  int same_side = 0;
  for (const SurfaceCell& c : f.cells) {
    if (c.arm_feasible) placements.push_back(c.placements);
    same_side += c.same_side_placements;
    graspable += c.graspable;
    reachable += c.reachable;
    feasible += c.arm_feasible;
    both += c.graspable && c.arm_feasible;
  }
  std::cout << "  surface: " << f.cells.size() << " cells at " << formatNumber(f.step_m)
            << " m; reachable by pushing " << reachable << ", by a push the arm follows "
            << feasible << " (the arm cannot follow at " << reachable - feasible << "); graspable "
            << graspable << " (" << formatNumber(f.graspable_length_m)
            << " m of edge), of those followed " << both << " ("
            << formatNumber(f.feasible_length_m)
            << " m); hand placements per followed push: median "
            << (placements.empty() ? 0 : medianOf(placements)) << ", max "
            << (placements.empty() ? 0 : *std::max_element(placements.begin(), placements.end()))
            << " (" << same_side << " in all where the side does not change); " << f.actions
            << " actions checked, " << f.searches << " searches after removals, "
            << formatNumber(f.time_s) << " s\n";
  if (!stability) return;
  const FeasibilityStability st = checkStability(ctx, rec, options.push_arm, options.master_seed);
  std::cout << "  stability: cells the arm cannot follow " << st.infeasible_cells
            << ", followed with 10x the IK attempts " << st.cells_followed_with_effort
            << "; actions it cannot follow " << st.infeasible_actions
            << ", followed with 10x the IK attempts " << st.actions_followed_with_effort
            << ", with another seed " << st.actions_followed_with_other_seed << "\n";
}

// One line per scene: the surface's pieces, where they lie and how long they are.
void printPieces(const TaskContext& ctx) {
  const Scene& s = ctx.scene();
  const ComputedSurface& computed = ctx.computedSurface();
  const auto mm = [](double v) { return formatNumber(std::round(v * 1000.0) / 1000.0); };
  std::cout << "  constraint: ";
  if (s.computed_surface) {
    std::cout << "computed on " << s.computed_surface->sides.size() << " side(s) at "
              << formatNumber(s.computed_surface->step_m) << " m, graspable "
              << formatNumber(computed.length_m) << " m in " << s.constraint.size()
              << " piece(s) on " << computed.sides_used << " side(s):";
  } else {
    std::cout << "hand-entered, " << s.constraint.size() << " piece(s):";
  }
  for (const ConstraintSurface& c : s.constraint) {
    std::cout << " " << c.name;
    if (c.select[0] == c.select[1]) continue;  // a plane
    const Vec3 a = c.frame * Vec3(c.free_min.x(), 0, 0), b = c.frame * Vec3(c.free_max.x(), 0, 0);
    std::cout << " [" << mm(a.x()) << ", " << mm(a.y()) << "]-[" << mm(b.x()) << ", " << mm(b.y())
              << "] " << mm(c.free_max.x() - c.free_min.x()) << " m;";
  }
  std::cout << "\n";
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
      if (s.task == TaskType::Book) printPieces(ctx);
      if ((a.surface || a.stability) && s.task == TaskType::Book)
        printSurface(ctx, options, a.stability);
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
                     "runner options, as for run: the push and push_arm settings of --surface");
      return [a] { return runValidate(*a); };
    });

}  // namespace
}  // namespace pgb::app
