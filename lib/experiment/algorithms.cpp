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
#include "core/clock.h"
#include "core/error.h"
#include "experiment/book_run_steps.h"
#include "experiment/restart_planner.h"
#include "experiment/run_checks.h"
#include "records/option_io.h"
#include "robot/kinematics.h"
#include "scene/loader.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"

namespace pgb::bench {

namespace {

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
  t.recoveries = res.recoveries;
  t.restarts = res.restarts;
  const std::vector<double>& h = res.cost_history;
  if (h.empty()) return t;
  // Up to the first recovery the history is U itself; each recovery starts a new objective.
  const size_t first_recovery =
      res.recovery_starts.empty() ? h.size() : static_cast<size_t>(res.recovery_starts.front());
  t.objective_seed = h.front();
  t.objective = res.costs.total();
  t.objective_min = *std::min_element(h.begin(), h.begin() + static_cast<long>(first_recovery));
  size_t next = 0;  // the next recovery start
  for (size_t i = 1; i < h.size(); ++i) {
    if (next < res.recovery_starts.size() && i == static_cast<size_t>(res.recovery_starts[next])) {
      ++next;
      continue;
    }
    t.rises += h[i] > h[i - 1] ? 1 : 0;
  }
  return t;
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

}  // namespace

void validateBookRun(SceneSetup& setup, const ChompResult& res, int surface,
                     const RunnerOptions& options, RunRecord& r) {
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
  InformedStart out;
  out.best = &*best;
  const StartConstraint constraint = startConstraint(ctx, best->point.surface);
  // Up to grasp_attempts IK problems in all (the first seeded with the seed's start): a grasp
  // is kept when, put on the constraint piece, it is still within the limits and free of
  // collision (the fixed start of Pre-Grasp CHOMP cannot move out of a collision).
  bool reached = false, projected = false;
  // The last candidate (after grasp_attempts IK problems): the collision-free grasp the
  // surface's own sampling found at o_tau, which made the pose graspable.
  for (int tried = 0; tried <= options.grasp_attempts; ++tried) {
    GoalSolution g;
    if (tried < options.grasp_attempts) {
      g = ctx.solveGrasp(best->pose, tried == 0 ? seed.start : VecX(), rng, data, 1);
    } else if (best->q.size() == ctx.model().dof()) {
      g.q = best->q;
      g.reachable = g.collision_free = true;
    } else {
      break;
    }
    reached |= g.reachable;
    if (!g.collision_free) continue;
    // IK meets o_tau to its own tolerance (0.1 mm); Newton steps of eq. 11c on q_tau alone
    // put the start on the constraint piece to CHOMP's tolerance.
    out.q = g.q.transpose();
    if (!correctOffsetWithinLimits(ctx.model(), data, constraint, chomp.constraint_tolerance,
                                   options.constraint_tolerance, out.q))
      continue;
    projected = true;
    if (!ctx.checker().check(out.q.row(0).transpose(), data).collision) {
      prepare_s += since(t0);
      return out;
    }
  }
  prepare_s += since(t0);
  if (!reached)
    failRun(r, RunStatus::Unreachable,
            "no collision-free grasp at o_tau: no IK solution within the joint limits");
  else if (!projected)
    failRun(r, RunStatus::Collision,
            "no collision-free grasp at o_tau that can be put on the surface within the joint "
            "limits");
  else
    failRun(r, RunStatus::Collision,
            "no collision-free grasp at o_tau: every IK solution put on the surface collides");
  return std::nullopt;
}

namespace {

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
  const auto optimizeAndValidate = [&](ChompProblem problem, const MatX& xi0, int surface) {
    problem.check_step_rad = options.check_step_rad;
    // The case's, not the algorithm's: every algorithm of a case draws the same perturbations.
    problem.recovery_seed = deriveSeed(options.master_seed, "recovery/" + start_key);
    problem.restart_path =
        restartPlanner(ctx, goal, options, chomp.n_points,
                       deriveSeed(options.master_seed, "restart/" + start_key), t_run, limit);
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
    validateBookRun(setup, res, surface, options, r);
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
    // o_tau fixed where the informed start holds it; the arm's configuration there is free
    // on the grasps of the object at that pose (its self-motion), no start cost.
    ChompProblem problem = transportProblem(ctx, -1, nullptr);
    KinematicsData data(ctx.model());
    problem.constraint = objectPoseConstraint(ctx, ctx.objectPose(start, data));
    optimizeAndValidate(std::move(problem), xi0, surface);
  } else if (which == Algorithm::ReconfigurationChomp) {
    if (charge_cost_map) r.time.cost_map_s = rec.buildTime() + setup.surfaceTime();
    chomp.start_cost_weight = startCostWeight(options.alpha, options.cost_scale_per_m);
    optimizeAndValidate(transportProblem(ctx, surface, &setup.startCost()), xi0, surface);
  } else {
    // startset_chomp: u_R* = 0 in eq. 5; charged alpha s u_R(o_tau) by validateBookRun().
    optimizeAndValidate(transportProblem(ctx, surface, nullptr), xi0, surface);
  }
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
  r.options[toString(Algorithm::BestOf)] = {
      {"of", {pregrasp.key, startset.key}},
      {"chosen", toString(use_startset ? Algorithm::StartsetChomp : Algorithm::PregraspChomp)}};
  return r;
}

}  // namespace pgb::bench
