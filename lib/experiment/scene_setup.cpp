#include "experiment/scene_setup.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/clock.h"
#include "core/error.h"
#include "records/option_io.h"
#include "scene/loader.h"

namespace pgb::bench {

ContextOptions runContextOptions() {
  // The same for both tasks, by the robot's structure: the links that do not move with the
  // working arm are obstacles to it (the other arm: a grasp at the table's near edge puts the
  // elbow beside the other arm's shoulder), but the base links below both arms' shoulders
  // (HERB's base, with its base box, torso block and post; the iiwa's pedestal) are left out:
  // covered to 2 cm they would add hundreds to thousands of spheres, and self-collision pairs,
  // that the arm does not approach (HERB's drill runs: 2 561 spheres and 906 k pairs with them,
  // 434 and 48 k without, every bundled record the same). The exact checker still checks them.
  ContextOptions o;
  o.spheres.include_static = true;
  o.spheres.overrides["herb_base"] = {};
  o.spheres.overrides["iiwa_base"] = {};
  return o;
}

namespace {

// The scene's task context: `context`, or runContextOptions() with the config's fields over
// them (spheres' overrides, static links).
std::unique_ptr<TaskContext> makeContext(const std::string& scene_file,
                                         const RunnerOptions& options,
                                         const std::optional<ContextOptions>& context) {
  Scene scene = loadScene(scene_file);
  ContextOptions c = context ? *context : runContextOptions();
  if (!context) {
    copyFields(options.context, c, ContextOptions::fields());
    copyFields(options.context.spheres, c.spheres, SphereOptions::fields());
    copyFields(options.context.sdf, c.sdf, SdfOptions::fields());
    copyFields(options.context.ik, c.ik, IkOptions::fields());
    c.surface = options.context.surface;
  }
  return std::make_unique<TaskContext>(std::move(scene), c);
}

}  // namespace

SceneSetup::SceneSetup(const std::string& scene_file, const RunnerOptions& options, NoSeeds)
    : scene_file_(scene_file),
      master_seed_(options.master_seed),
      arm_aware_(options.arm_aware_push),
      push_(options.push),
      push_arm_options_(options.push_arm),
      ctx_(makeContext(scene_file, options, std::nullopt)) {}

SceneSetup::SceneSetup(const std::string& scene_file, const RunnerOptions& options,
                       const std::string& seeds_file, const std::optional<ContextOptions>& context)
    : scene_file_(scene_file),
      master_seed_(options.master_seed),
      arm_aware_(options.arm_aware_push),
      push_(options.push),
      push_arm_options_(options.push_arm),
      ctx_(makeContext(scene_file, options, context)) {
  seeds_file_ = seeds_file.empty() ? (std::filesystem::path(scene_file).parent_path() / "seeds" /
                                      (ctx_->scene().name + ".yaml"))
                                         .string()
                                   : seeds_file;
  seeds_ = loadSeeds(seeds_file_, *ctx_);
  if (options.max_seeds > 0 && static_cast<int>(seeds_.seeds.size()) > options.max_seeds)
    seeds_.seeds.resize(static_cast<size_t>(options.max_seeds));
}

void SceneSetup::requireNotReleased(const char* what) const {
  if (released_)
    throw std::logic_error(std::string("SceneSetup::") + what + ": scene " + ctx_->scene().name +
                           " was released (releaseComputed)");
}

void SceneSetup::releaseComputed() {
  released_ = true;
  push_arm_.clear();
  start_cost_.reset();
  surface_ = SurfaceFeasibility{};
  argmin_.reset();
  planner_.reset();
  rec_.reset();
  ctx_->releaseDistanceFields();
}

const Reconfiguration& SceneSetup::reconfiguration() {
  requireNotReleased("reconfiguration");
  // arm_aware_push false, as the paper: the lattice knows nothing of the arm, which is
  // checked afterwards along the push. (A throwing build leaves the flag unset: the next
  // caller tries again.)
  std::call_once(rec_once_, [&] {
    PushArmOptions arm = push_arm_options_;
    arm.threads = precompute_threads_;
    rec_ = std::make_unique<Reconfiguration>(*ctx_, push_, arm_aware_ ? &arm : nullptr);
  });
  return *rec_;
}

ArmPushPlanner& SceneSetup::planner() {
  requireNotReleased("planner");
  std::call_once(planner_once_, [&] {
    const Reconfiguration& rec = reconfiguration();
    planner_ = std::make_unique<ArmPushPlanner>(
        *ctx_, rec.problem(), rec.costToCome(), push_arm_options_,
        deriveSeed(master_seed_, "push_arm/" + ctx_->scene().name));
  });
  return *planner_;
}

const SurfaceFeasibility& SceneSetup::surface() {
  requireNotReleased("surface");
  std::call_once(surface_once_, [&] {
    // The transport's distance fields too: every run asks for the surface before its clock
    // starts, so that no run's time includes building them.
    ctx_->sdf();
    const Reconfiguration& rec = reconfiguration();
    ArmPushPlanner& p = planner();
    const auto t0 = Clock::now();
    surface_ = computeSurfaceFeasibility(*ctx_, rec, p, master_seed_);
    start_cost_ = std::make_unique<ArmFeasibleStartCost>(
        ctx_->scene(), surface_, rec.costMap(), rec.problem().options().unreachable_penalty_per_m);
    if (const SurfaceCell* c = leastCostFeasibleCell(surface_)) {
      Reconfiguration::Best b;
      b.point = c->point;
      b.pose = surfacePose(ctx_->scene(), c->point);
      b.cost = c->feasible_cost_m;
      b.q = c->grasp;
      argmin_ = b;
    }
    surface_time_s_ = since(t0);
  });
  return surface_;
}

const StartCost& SceneSetup::startCost() {
  surface();
  return *start_cost_;
}

const std::optional<Reconfiguration::Best>& SceneSetup::argmin() {
  surface();
  return argmin_;
}

const PushArmResult& SceneSetup::pushArm(StateId goal) {
  ArmPushPlanner& p = planner();
  PushArmEntry* entry = nullptr;
  {
    const std::lock_guard<std::mutex> lock(push_arm_mutex_);
    auto& slot = push_arm_[goal];
    if (!slot) slot = std::make_unique<PushArmEntry>();
    entry = slot.get();  // stable: entries are never removed
  }
  std::call_once(entry->once, [&] { entry->result = p.plan(goal); });
  return entry->result;
}

}  // namespace pgb::bench
