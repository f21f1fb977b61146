#include "experiment/algorithms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "baselines/ompl_baselines.h"
#include "chomp/joint_limits.h"
#include "chomp/optimizer.h"
#include "chomp/start_projection.h"
#include "core/error.h"
#include "experiment/run_checks.h"
#include "records/option_io.h"
#include "robot/kinematics.h"
#include "scene/loader.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"

namespace pgb::bench {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Share of U_T kept at alpha = 1 (header comment).
constexpr double kMinTransportShare = 1e-3;

}  // namespace

double transportShare(double alpha) { return std::max(1.0 - alpha, kMinTransportShare); }

double startCostWeight(double alpha, double scale) { return alpha * scale / transportShare(alpha); }

double totalCost(double alpha, double reconfiguration, double transport) {
  return alpha * reconfiguration + transportShare(alpha) * transport;
}

OptimizerTrace traceOf(const ChompResult& res) {
  OptimizerTrace t;
  t.converged = res.converged;
  t.backtracks = res.backtracks;
  const std::vector<double>& h = res.cost_history;
  if (h.empty()) return t;
  t.objective_seed = h.front();
  t.objective = h.back();
  t.objective_min = *std::min_element(h.begin(), h.end());
  for (size_t i = 1; i < h.size(); ++i) t.rises += h[i] > h[i - 1] ? 1 : 0;
  return t;
}

ContextOptions contextOptionsFor(TaskType task) {
  ContextOptions o;
  if (task == TaskType::Book) {
    // The links that do not move with the transport arm (the other arm, the torso) are
    // obstacles to it: a grasp at the table's near edge puts the elbow beside the other
    // arm's shoulder. The base's box, below both arms' shoulders, is left out: covered to
    // 2 cm it would add hundreds of spheres the arm does not approach over the table.
    o.spheres.include_static = true;
    o.spheres.overrides["herb_base"] = {};
  }
  if (task == TaskType::Drill) {
    o.spheres.include_static = true;
    // The pedestal's box below the arm bases, covered to 2 cm, would add some thousand
    // spheres (and self-collision pairs) that the arm does not approach.
    o.spheres.overrides["iiwa_base"] = {};
  }
  return o;
}

SceneSetup::SceneSetup(const std::string& scene_file, const RunnerOptions& options,
                       const std::string& seeds_file, const std::optional<ContextOptions>& context)
    : scene_file_(scene_file),
      master_seed_(options.master_seed),
      arm_aware_(options.arm_aware_push),
      push_(options.push),
      push_arm_options_(options.push_arm) {
  Scene scene = loadScene(scene_file);
  ContextOptions c = context ? *context : contextOptionsFor(scene.task);
  if (!context) {
    // The config's fields over the task's defaults (spheres' overrides, static links).
    copyFields(options.context, c, ContextOptions::fields());
    copyFields(options.context.spheres, c.spheres, SphereOptions::fields());
    copyFields(options.context.sdf, c.sdf, SdfOptions::fields());
    copyFields(options.context.ik, c.ik, IkOptions::fields());
  }
  ctx_ = std::make_unique<TaskContext>(std::move(scene), c);
  seeds_file_ = seeds_file.empty() ? (std::filesystem::path(scene_file).parent_path() / "seeds" /
                                      (ctx_->scene().name + ".yaml"))
                                         .string()
                                   : seeds_file;
  seeds_ = loadSeeds(seeds_file_, *ctx_);
  if (options.max_seeds > 0 && static_cast<int>(seeds_.seeds.size()) > options.max_seeds)
    seeds_.seeds.resize(static_cast<size_t>(options.max_seeds));
}

const Reconfiguration& SceneSetup::reconfiguration() {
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
  std::call_once(planner_once_, [&] {
    const Reconfiguration& rec = reconfiguration();
    planner_ = std::make_unique<ArmPushPlanner>(
        *ctx_, rec.problem(), rec.costToCome(), push_arm_options_,
        deriveSeed(master_seed_, "push_arm/" + ctx_->scene().name));
  });
  return *planner_;
}

const SurfaceFeasibility& SceneSetup::surface() {
  std::call_once(surface_once_, [&] {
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

RunRecord newRecord(const SceneSetup& setup, int seed, const std::string& algorithm,
                    Protocol protocol, const RunnerOptions& options) {
  RunnerOptions echoed = options;
  echoed.chomp = options.chompFor(protocol);
  echoed.algorithms = {algorithm};
  RunRecord r;
  r.options = toJson(echoed);
  r.options.erase("drill");  // not read by the book runs: their keys do not depend on it
  if (algorithmFromName(algorithm) == Algorithm::ReconfigurationChomp)
    r.options["chomp"]["start_cost_weight"] =
        startCostWeight(options.alpha, options.cost_scale_per_m);
  r.scene = setup.context().scene().name;
  r.task = setup.context().scene().task;
  r.seed = seed;
  r.algorithm = algorithm;
  r.protocol = protocol;
  r.alpha = options.alpha;
  r.key = runKey(r.scene, seed, algorithm, protocol, options.alpha, configHash(r.options));
  return r;
}

void failRun(RunRecord& r, RunStatus s, const std::string& message) {
  r.success = false;
  r.status = s;
  r.message = message;
}

void finishRun(RunRecord& r, double prepare_s, std::chrono::steady_clock::time_point t_run,
               double limit_s) {
  const auto part = [](double v) { return std::isfinite(v) ? v : 0.0; };
  r.time_s =
      part(r.time.cost_map_s) + prepare_s + part(r.time.optimize_s) + part(r.time.validate_s);
  const double own_s = since(t_run);
  if (limit_s > 0 && own_s > limit_s && r.status != RunStatus::Numerical &&
      r.status != RunStatus::Timeout)
    failRun(r, RunStatus::Timeout,
            "the run took " + formatNumber(own_s) + " s, over run_time_limit_s " +
                formatNumber(limit_s));
}

namespace {

std::vector<Pose2> pathPoses(const PushProblem& pb, const PushPath& path) {
  std::vector<Pose2> out;
  for (size_t i = 0; i < path.segments.size(); ++i) {
    if (i == 0) out.push_back(pb.pose(path.segments[i].from));
    out.push_back(pb.pose(path.segments[i].to));
  }
  return out;
}

// Fills cost, grasp pose, push path and status of an optimised trajectory (success
// criteria of the runner's header; the first failure found sets the status).
void validate(SceneSetup& setup, const ChompResult& res, int surface, const RunnerOptions& options,
              RunRecord& r) {
  const auto t0 = Clock::now();
  const TaskContext& ctx = setup.context();
  const Reconfiguration& rec = setup.reconfiguration();
  r.trajectory = res.trajectory;
  r.iterations = res.iterations;
  // Every algorithm's transport is scored by the one function (tasks/transport.h), whatever
  // its optimiser reported; for CHOMP the two agree (the optimiser's objective is it).
  const double transport = res.trajectory.rows() >= 3 && res.trajectory.allFinite()
                               ? transportCosts(ctx, options.chomp, res.trajectory).total()
                               : std::numeric_limits<double>::quiet_NaN();
  double push_arm_s = 0.0;
  const auto finish = [&] { r.time.validate_s = since(t0) + push_arm_s; };
  if (!passesNumericalCheck(res, transport, r)) {
    // A non-finite trajectory cannot be written (records hold finite numbers only).
    r.trajectory = MatX();
    return finish();
  }
  KinematicsData data(ctx.model());
  const VecX q0 = res.trajectory.row(0).transpose();
  r.grasp_pose = planarOf(ctx.objectPose(q0, data));
  const double u = setup.startCost().value(r.grasp_pose, nullptr);
  r.cost.reconfiguration = options.cost_scale_per_m * u;
  r.cost.transport = transport;
  r.cost.total = totalCost(options.alpha, r.cost.reconfiguration, r.cost.transport);
  if (!passesTrajectoryChecks(ctx, res, surface, options, data, r)) return finish();
  if (!ctx.insertion().feasible) {
    failRun(r, RunStatus::Goal, "insertion: " + ctx.insertion().message);
    return finish();
  }
  const PushProblem& pb = rec.problem();
  const StateId state = pb.nearestState(r.grasp_pose);
  if (!rec.costMap().reachable(r.grasp_pose)) {
    failRun(r, RunStatus::Unreachable, "o_tau is not reachable by pushing");
    return finish();
  }
  const PushArmResult& arm = setup.pushArm(state);
  push_arm_s = arm.time_s;
  r.push_path = pathPoses(pb, arm.path.found ? arm.path : extractPath(pb, rec.costToCome(), state));
  if (!arm.feasible) {
    failRun(r, RunStatus::PushArm, "push arm: " + arm.message);
    return finish();
  }
  r.success = true;
  r.status = RunStatus::Ok;
  r.message.clear();
  finish();
}

// The start of Pre-Grasp CHOMP, and of every algorithm in the alpha_sweep protocol (paper
// §VI-A2, H2: the cases whose seed starts at the optimal reconfiguration pose): the hand
// holding the object at o* = argmin u_R* on the surface, by IK seeded with the seed's start
// (then restarts from Rng(deriveSeed(master_seed, "informed_start/<start_key>")), with
// start_key "<scene>/<seed>" for a case's first run, so all algorithms of a case get the same
// configuration), put on the constraint piece by Newton steps. On failure fills r and returns
// nullopt.
struct InformedStart {
  MatX q;  ///< 1 x dof
  const Reconfiguration::Best* best = nullptr;
};
std::optional<InformedStart> informedStart(SceneSetup& setup, const std::string& start_key,
                                           const Seed& seed, const RunnerOptions& options,
                                           const ChompOptions& chomp, RunRecord& r,
                                           double& prepare_s) {
  const TaskContext& ctx = setup.context();
  const auto& best = setup.argmin();
  if (!best) {
    bool reachable = false;  // some graspable cell the lattice reaches, where the arm fails
    for (const SurfaceCell& c : setup.surface().cells) reachable |= c.graspable && c.reachable;
    if (reachable)
      failRun(r, RunStatus::PushArm,
              "no graspable pose on the surface is reached by a push the arm can follow");
    else
      failRun(r, RunStatus::Unreachable,
              "no graspable pose on the surface is reachable by pushing");
    return std::nullopt;
  }
  r.grasp_pose = planarOf(best->pose);
  const auto t0 = Clock::now();
  Rng rng(deriveSeed(options.master_seed, "informed_start/" + start_key));
  KinematicsData data(ctx.model());
  const GoalSolution g = ctx.solveGrasp(best->pose, seed.start, rng, data, options.grasp_attempts);
  if (!g.collision_free) {
    prepare_s += since(t0);
    failRun(r, g.reachable ? RunStatus::Collision : RunStatus::Unreachable,
            "no collision-free grasp at o_tau: " + g.message);
    return std::nullopt;
  }
  // IK meets o_tau to its own tolerance (0.1 mm); Newton steps of eq. 11c on q_tau alone
  // put the start on the constraint piece to CHOMP's tolerance.
  InformedStart out;
  out.q = g.q.transpose();
  out.best = &*best;
  const StartConstraint constraint = startConstraint(ctx, best->point.surface);
  if (!correctOffsetWithinLimits(ctx.model(), data, constraint, chomp.constraint_tolerance,
                                 options.constraint_tolerance, out.q)) {
    prepare_s += since(t0);
    failRun(r, RunStatus::Unreachable,
            "the grasp at o* cannot be put on the surface within the joint limits");
    return std::nullopt;
  }
  prepare_s += since(t0);
  return out;
}

// One CHOMP run from `seed`. charge_cost_map: the cost map's build time is part of this
// run's time (a first run; not a restart, which reuses it).
void runChomp(SceneSetup& setup, const Seed& seed, const std::string& start_key,
              const std::string& algorithm, Protocol protocol, const RunnerOptions& options,
              bool charge_cost_map, RunRecord& r) {
  const TaskContext& ctx = setup.context();
  const VecX& goal = setup.seeds().goal;
  ChompOptions chomp = options.chompFor(protocol);
  double prepare_s = 0.0;  // argmin and IK of the informed start
  r.time.cost_map_s = 0.0;
  const std::optional<Algorithm> which = algorithmFromName(algorithm);
  if (!which || !isChompVariant(*which)) throw InputError("unknown algorithm '" + algorithm + "'");
  // The seed trajectory's start: the sampled seed, or (pregrasp_chomp, and everything in
  // alpha_sweep) the optimal reconfiguration pose.
  const bool informed = which == Algorithm::PregraspChomp || protocol == Protocol::AlphaSweep;
  // The scene's shared data (built once per scene, perhaps by another thread) first: the run
  // time limit counts from when they are ready.
  setup.reconfiguration();
  setup.surface();
  const auto t_run = Clock::now();
  const double limit = options.run_time_limit_s;
  const auto optimizeAndValidate = [&](const ChompProblem& problem, const MatX& xi0, int surface) {
    if (limit > 0) {
      const double left = limit - since(t_run);
      if (!(left > 0))
        return failRun(r, RunStatus::Timeout,
                       "run_time_limit_s " + formatNumber(limit) + " reached before CHOMP");
      chomp.time_limit_s = std::min(chomp.time_limit_s, left);
    }
    const ChompResult res = optimizeTrajectory(problem, chomp, xi0);
    r.time.optimize_s = res.time_total_s;
    r.optimizer = traceOf(res);
    validate(setup, res, surface, options, r);
  };
  const auto finish = [&] { finishRun(r, prepare_s, t_run, limit); };
  VecX start = seed.start;
  int surface = seed.point.surface;
  const Reconfiguration& rec = setup.reconfiguration();
  if (informed) {
    if (which == Algorithm::PregraspChomp && charge_cost_map)
      r.time.cost_map_s = rec.buildTime() + setup.surfaceTime();
    const auto s = informedStart(setup, start_key, seed, options, chomp, r, prepare_s);
    if (!s) return finish();
    start = s->q.row(0).transpose();
    surface = s->best->point.surface;
  }
  const MatX xi0 = straightLine(start, goal, chomp.n_points);
  if (which == Algorithm::PregraspChomp) {
    // o_tau fixed: no free start.
    optimizeAndValidate(transportProblem(ctx, -1, nullptr), xi0, surface);
  } else if (which == Algorithm::ReconfigurationChomp) {
    if (charge_cost_map) r.time.cost_map_s = rec.buildTime() + setup.surfaceTime();
    chomp.start_cost_weight = startCostWeight(options.alpha, options.cost_scale_per_m);
    optimizeAndValidate(transportProblem(ctx, surface, &setup.startCost()), xi0, surface);
  } else {
    // startset_chomp: u_R* = 0 in eq. 5; charged alpha s u_R(o_tau) by validate().
    optimizeAndValidate(transportProblem(ctx, surface, nullptr), xi0, surface);
  }
  finish();
}

// One run of an OMPL baseline (lib/baselines/ompl_baselines.h) from `seed`, scored and validated
// as runChomp's: the same validate(), the cost by transportCosts() (the terms CHOMP reports;
// waypoint 0 charged as its CHOMP counterpart charges it), the same time accounting.
//   pregrasp_rrtconnect, pregrasp_rrtstar: the start is Pre-Grasp CHOMP's (the IK solution at
//     o* = argmin u_R*, informedStart), one start state.
//   startset_rrtconnect: the seed's start (in alpha_sweep the informed start) plus
//     ompl.start_states - 1 starts drawn uniformly on the surface
//     (Rng(deriveSeed(master_seed, "<key>/starts/<start_key>"))); each is put on its
//     constraint piece by Newton steps and kept when collision-free with o_tau reachable by
//     pushing. The start the planner reached is charged alpha s u_R(o_tau).
// The planner draws from deriveSeed(master_seed, "<key>/plan/<start_key>").
void runBaseline(SceneSetup& setup, const Seed& seed, const std::string& start_key,
                 const std::string& algorithm, Protocol protocol, const RunnerOptions& options,
                 bool charge_cost_map, RunRecord& r) {
  const TaskContext& ctx = setup.context();
  const VecX& goal = setup.seeds().goal;
  const ChompOptions chomp = options.chompFor(protocol);
  double prepare_s = 0.0;  // argmin, IK and the start states
  r.time.cost_map_s = 0.0;
  const bool startset = algorithmFromName(algorithm) == Algorithm::StartsetRrtConnect;
  const bool informed = !startset || protocol == Protocol::AlphaSweep;
  const Reconfiguration& rec = setup.reconfiguration();
  setup.surface();
  const auto t_run = Clock::now();
  const double limit = options.run_time_limit_s;
  const auto finish = [&] { finishRun(r, prepare_s, t_run, limit); };
  // Both kinds use the cost map: Pre-Grasp for o*, Start-Set to keep reachable starts.
  if (charge_cost_map) r.time.cost_map_s = rec.buildTime() + setup.surfaceTime();
  std::vector<VecX> starts;
  std::vector<int> surfaces;
  KinematicsData data(ctx.model());
  if (informed) {
    const auto s = informedStart(setup, start_key, seed, options, chomp, r, prepare_s);
    if (!s) return finish();
    starts.push_back(s->q.row(0).transpose());
    surfaces.push_back(s->best->point.surface);
  }
  if (startset) {
    const auto t0 = Clock::now();
    // A start on its piece of the surface (Newton steps of eq. 11c) and within the joint
    // limits (the steps may leave them: clamped, then the residual checked again),
    // collision-free, with o_tau reachable by pushing.
    const RobotModel& model = ctx.model();
    const auto add = [&](const VecX& q, int surface) {
      MatX row = q.transpose();
      const StartConstraint constraint = startConstraint(ctx, surface);
      correctOffset(model, data, constraint, VecX::Ones(1), row, chomp.constraint_tolerance, 10);
      const VecX p =
          row.row(0).transpose().cwiseMax(model.lowerLimits()).cwiseMin(model.upperLimits());
      forwardKinematics(model, data, p);
      if (!(constraintResidual(model, data, constraint) <= options.constraint_tolerance)) return;
      if (ctx.checker().check(p, data).collision) return;
      if (!rec.costMap().reachable(planarOf(ctx.objectPose(p, data)))) return;
      starts.push_back(p);
      surfaces.push_back(surface);
    };
    if (!informed) add(seed.start, seed.point.surface);
    Rng rng(deriveSeed(options.master_seed, r.key + "/starts/" + start_key));
    const VecX home =
        ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(ctx.model().dof());
    for (int k = 1; k < options.ompl.start_states; ++k) {
      const std::optional<Seed> s = sampleSeed(ctx, rng, home, data, options.ompl.start_draws);
      if (s) add(s->start, s->point.surface);
    }
    prepare_s += since(t0);
    if (starts.empty()) {
      failRun(r, RunStatus::Unreachable,
              "no collision-free start with o_tau reachable by pushing among " +
                  std::to_string(options.ompl.start_states) + " drawn");
      return finish();
    }
  }
  r.grasp_pose = planarOf(ctx.objectPose(starts.front(), data));
  double left = 1e300;
  if (limit > 0) {
    left = limit - since(t_run);
    if (!(left > 0)) {
      failRun(r, RunStatus::Timeout,
              "run_time_limit_s " + formatNumber(limit) + " reached before planning");
      return finish();
    }
  }
  const OmplPlanner planner = algorithmFromName(algorithm) == Algorithm::PregraspRrtStar
                                  ? OmplPlanner::RrtStar
                                  : OmplPlanner::RrtConnect;
  const OmplPlanResult plan =
      planOmpl(ctx, starts, goal, planner, options.ompl, chomp.n_points, options.check_step_rad,
               left, deriveSeed(options.master_seed, r.key + "/plan/" + start_key));
  r.time.optimize_s = plan.plan_s + plan.simplify_s;
  r.iterations = plan.iterations;
  r.options["ompl_run"] = {{"starts", starts.size()},
                           {"start_reached", plan.start_index},
                           {"raw_states", plan.raw_states},
                           {"simplified_states", plan.simplified_states}};
  if (!plan.found) {
    // No valid start: unreachable; out of iterations or time: timeout; a path lost by the
    // resampling: collision.
    failRun(r,
            plan.invalid_start    ? RunStatus::Unreachable
            : plan.raw_states > 0 ? RunStatus::Collision
                                  : RunStatus::Timeout,
            plan.message);
    return finish();
  }
  const int surface = surfaces.at(static_cast<size_t>(plan.start_index));
  ChompResult res;
  res.status = ChompStatus::Converged;
  res.trajectory = plan.trajectory;
  res.iterations = plan.iterations;
  validate(setup, res, surface, options, r);
  finish();
}

// runChomp or runBaseline, by the algorithm's name.
void runOne(SceneSetup& setup, const Seed& seed, const std::string& start_key,
            const std::string& algorithm, Protocol protocol, const RunnerOptions& options,
            bool charge_cost_map, RunRecord& r) {
  if (isOmplBaseline(algorithm))
    runBaseline(setup, seed, start_key, algorithm, protocol, options, charge_cost_map, r);
  else
    runChomp(setup, seed, start_key, algorithm, protocol, options, charge_cost_map, r);
}

}  // namespace

RunRecord runAlgorithm(SceneSetup& setup, int seed, const std::string& algorithm, Protocol protocol,
                       const RunnerOptions& options) {
  RunRecord r = newRecord(setup, seed, algorithm, protocol, options);
  try {
    runOne(setup, setup.seeds().seeds.at(static_cast<size_t>(seed)),
           setup.context().scene().name + "/" + std::to_string(seed), algorithm, protocol, options,
           true, r);
  } catch (const std::logic_error&) {
    throw;  // a bug: it stops the batch, it is no run's result
  } catch (const std::exception& e) {
    failRun(r, RunStatus::Error, e.what());
  }
  return r;
}

bool betterRun(const RunRecord& a, const RunRecord& b) {
  if (a.success != b.success) return a.success;
  if (!a.success) return false;
  return a.cost.total < b.cost.total;
}

RunRecord runTimeMatched(SceneSetup& setup, int seed, const std::string& algorithm,
                         const RunnerOptions& options, const RunRecord& first, double budget_s) {
  RunRecord best = first;
  double used = first.time_s;
  int iterations = first.iterations, restarts = 0;
  const TaskContext& ctx = setup.context();
  Rng rng(deriveSeed(options.master_seed, first.key + "/restarts"));
  KinematicsData data(ctx.model());
  const VecX home =
      ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(ctx.model().dof());
  while (used < budget_s) {
    ++restarts;
    RunRecord r = newRecord(setup, seed, algorithm, Protocol::TimeMatched, options);
    const auto t0 = Clock::now();
    try {
      const std::optional<Seed> start = sampleSeed(ctx, rng, home, data);
      if (!start) throw std::runtime_error("no collision-free start found on the surface");
      const double sample_s = since(t0);
      runOne(setup, *start, first.key + "/" + std::to_string(restarts), algorithm,
             Protocol::TimeMatched, options, false, r);
      r.time_s += sample_s;
    } catch (const std::logic_error&) {
      throw;  // a bug, as in runAlgorithm
    } catch (const std::exception& e) {
      failRun(r, RunStatus::Error, e.what());
      r.time_s = since(t0);
    }
    used += r.time_s;
    iterations += r.iterations;
    if (betterRun(r, best)) best = std::move(r);
  }
  // The record is the best run's, with the whole time-matched effort.
  best.key = first.key;
  best.time_s = used;
  best.iterations = iterations;
  best.restarts = restarts;
  best.time.cost_map_s = first.time.cost_map_s;
  return best;
}

RunRecord bestOf(const SceneSetup& setup, int seed, Protocol protocol, const RunnerOptions& options,
                 const RunRecord& pregrasp, const RunRecord& startset) {
  RunRecord r = newRecord(setup, seed, toString(Algorithm::BestOf), protocol, options);
  const bool use_startset =
      startset.success && (!pregrasp.success || startset.cost.total < pregrasp.cost.total);
  const RunRecord& chosen = use_startset ? startset : pregrasp;
  r.success = chosen.success;
  r.status = chosen.status;
  r.message = chosen.success
                  ? ""
                  : std::string(toString(Algorithm::PregraspChomp)) + ": " + pregrasp.message +
                        "; " + toString(Algorithm::StartsetChomp) + ": " + startset.message;
  r.cost = chosen.cost;
  r.grasp_pose = chosen.grasp_pose;
  r.trajectory = chosen.trajectory;
  r.push_path = chosen.push_path;
  r.optimizer = chosen.optimizer;
  r.iterations = pregrasp.iterations + startset.iterations;
  r.time_s = pregrasp.time_s + startset.time_s;
  const auto sum = [](double a, double b) {
    return std::isfinite(a) || std::isfinite(b)
               ? (std::isfinite(a) ? a : 0.0) + (std::isfinite(b) ? b : 0.0)
               : std::numeric_limits<double>::quiet_NaN();
  };
  r.time.optimize_s = sum(pregrasp.time.optimize_s, startset.time.optimize_s);
  r.time.cost_map_s = sum(pregrasp.time.cost_map_s, startset.time.cost_map_s);
  r.time.validate_s = sum(pregrasp.time.validate_s, startset.time.validate_s);
  r.options["best_of"] = {
      {"of", {pregrasp.key, startset.key}},
      {"chosen", toString(use_startset ? Algorithm::StartsetChomp : Algorithm::PregraspChomp)}};
  return r;
}

}  // namespace pgb::bench
