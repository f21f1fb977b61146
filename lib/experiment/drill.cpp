#include "experiment/drill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "chomp/joint_limits.h"
#include "chomp/optimizer.h"
#include "core/clock.h"
#include "core/error.h"
#include "drill/drill_holding.h"
#include "experiment/restart_planner.h"
#include "experiment/run_checks.h"
#include "robot/kinematics.h"
#include "tasks/surface.h"
#include "tasks/transport.h"

namespace pgb::bench {

namespace {

nlohmann::json poseJson(const Pose2& p) { return {p.x, p.y, p.theta}; }

nlohmann::json partsJson(const DrillCostParts& p) {
  return {{"u_f", p.u_f}, {"u_d", p.u_d}, {"total", p.total}};
}

}  // namespace

DrillCostParams drillCostParams(const TaskContext& ctx, const DrillWeights& w, const Pose2& start,
                                const DrillSettings& settings) {
  DrillCostParams p = drillParamsOf(ctx, start);
  p.beta_f = w.beta_f;
  p.beta_d = w.beta_d;
  p.distance_smoothing_m = settings.distance_smoothing_m;
  p.fd_step_rad = settings.fd_step_rad;
  return p;
}

nlohmann::json toJson(const DrillTrace& t) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Pose2& p : t.steps) steps.push_back(poseJson(p));
  return {{"key", t.key},
          {"scene", t.scene},
          {"robot", t.robot},
          {"seed", t.seed},
          {"beta_f", t.weights.beta_f},
          {"beta_d", t.weights.beta_d},
          {"start", poseJson(t.start)},
          {"grasp", poseJson(t.grasp)},
          {"steps", steps},
          {"seed_parts", partsJson(t.seed_parts)},
          {"parts", partsJson(t.parts)},
          {"torque",
           {{"feasible", t.torque.feasible},
            {"max_ratio", t.torque.max_ratio},
            {"waypoint", t.torque.waypoint},
            {"joint", t.torque.joint},
            {"torque", t.torque.torque},
            {"limit", t.torque.limit}}},
          {"seed_lift_ratio", t.seed_lift_ratio},
          {"lift_ratio", t.lift_ratio},
          {"arm_base", {t.arm_base.x(), t.arm_base.y(), t.arm_base.z()}},
          {"success", t.success},
          {"status", t.status}};
}

bool isStartSet(const DrillWeights& w) { return w.beta_f == 0.0 && w.beta_d == 0.0; }

std::string drillAlgorithm(const DrillWeights& w) {
  // No start cost: the problem is Start-Set CHOMP's (a free start on the table plane).
  if (isStartSet(w)) return "startset_chomp";
  return "reconfiguration_chomp/beta_f=" + nlohmann::json(w.beta_f).dump() +
         "/beta_d=" + nlohmann::json(w.beta_d).dump();
}

namespace {

// The CHOMP options of a drill run: options.drill's, as RunnerOptions::chompFor() makes them
// for the protocol, with start_cost_weight 1 (the betas weigh the start cost).
ChompOptions drillChomp(const RunnerOptions& options, Protocol protocol) {
  RunnerOptions o = options;
  o.chomp = options.drill.chomp;
  ChompOptions chomp = o.chompFor(protocol);
  chomp.start_cost_weight = 1.0;
  return chomp;
}

void runOne(SceneSetup& setup, int seed_index, const DrillWeights& w, const RunnerOptions& options,
            Protocol protocol, DrillRun& out) {
  RunRecord& r = out.record;
  DrillTrace& tr = out.trace;
  const TaskContext& ctx = setup.context();
  const RobotModel& model = ctx.model();
  const Seed& seed = setup.seeds().seeds.at(static_cast<size_t>(seed_index));
  const DrillCostParams params = drillCostParams(ctx, w, seed.object, options.drill);
  const DrillStartCost cost(params);
  ChompOptions chomp = drillChomp(options, protocol);
  // CHOMP stops at the run's time limit (runDrill() times out a run that ends past it).
  if (options.run_time_limit_s > 0)
    chomp.time_limit_s = std::min(chomp.time_limit_s, options.run_time_limit_s);
  chomp.validate();
  ChompProblem problem = transportProblem(ctx, seed.point.surface, isStartSet(w) ? nullptr : &cost);
  problem.check_step_rad = options.check_step_rad;
  const std::string case_key = ctx.scene().name + "/" + std::to_string(seed_index);
  problem.recovery_seed = deriveSeed(options.master_seed, "recovery/" + case_key);
  problem.restart_path = restartPlanner(ctx, setup.seeds().goal, options, chomp.n_points,
                                        deriveSeed(options.master_seed, "restart/" + case_key),
                                        Clock::now(), options.run_time_limit_s);
  const MatX xi0 = straightLine(seed.start, setup.seeds().goal, chomp.n_points);

  tr.start = seed.object;
  KinematicsData data(model);
  forwardKinematics(model, data, seed.start);
  tr.arm_base = data.origins_world[0];
  r.push_path = {seed.object};

  ChompWorkspace ws(problem, chomp);
  KinematicsData probe(model);
  const auto observe = [&](int it, const MatX& xi, const ChompCosts&) {
    forwardKinematics(model, probe, xi.row(0).transpose());
    tr.steps.push_back(planarOf(linkPose(model, probe, ctx.tipLink()) * ctx.grasp()));
    if (it == 0) tr.seed_parts = cost.parts(model, probe, ctx.grasp());
  };
  const ChompResult res = optimizeTrajectory(ws, xi0, observe);
  r.time.optimize_s = res.time_total_s;
  r.time.cost_map_s = 0.0;
  r.iterations = res.iterations;
  const auto t0 = Clock::now();
  const auto finish = [&] { r.time.validate_s = since(t0); };

  r.optimizer = traceOf(res);
  // Scored by the one transport function (tasks/transport.h), as the book runs are.
  const double transport = res.trajectory.allFinite()
                               ? transportCosts(ctx, chomp, res.trajectory).total()
                               : std::numeric_limits<double>::quiet_NaN();
  if (!passesNumericalCheck(res, transport, r)) return finish();
  r.trajectory = res.trajectory;
  const VecX q0 = res.trajectory.row(0).transpose();
  forwardKinematics(model, data, q0);
  tr.parts = cost.parts(model, data, ctx.grasp());
  tr.grasp = planarOf(linkPose(model, data, ctx.tipLink()) * ctx.grasp());
  r.grasp_pose = tr.grasp;
  r.push_path.push_back(tr.grasp);
  r.cost.reconfiguration = tr.parts.total;
  r.cost.transport = transport;
  r.cost.total = transport + tr.parts.total;
  tr.torque =
      checkLiftTorques(model, data, res.trajectory, params, options.drill.torque_limit_fraction);
  tr.lift_ratio = checkLiftTorques(model, data, res.trajectory.topRows(1), params).max_ratio;
  tr.seed_lift_ratio = checkLiftTorques(model, data, seed.start.transpose(), params).max_ratio;

  if (!passesTrajectoryChecks(ctx, res, seed.point.surface, options, data, r)) return finish();
  if (!tr.torque.feasible) {
    failRun(r, RunStatus::Torque,
            "joint " + std::to_string(tr.torque.joint + 1) + " needs " +
                formatNumber(tr.torque.torque) + " N m at waypoint " +
                std::to_string(tr.torque.waypoint) + ", limit " + formatNumber(tr.torque.limit) +
                " N m");
    return finish();
  }
  r.success = true;
  r.status = RunStatus::Ok;
  r.message.clear();
  finish();
}

}  // namespace

RunRecord newDrillRecord(const SceneSetup& setup, int seed, const DrillWeights& w,
                         const RunnerOptions& options, Protocol protocol) {
  const DrillSettings& d = options.drill;
  RunRecord r;
  const std::string algorithm = drillAlgorithm(w);
  r.options = {{"chomp", toJson(drillChomp(options, protocol))},
               {"drill",
                {{"beta_f", w.beta_f},
                 {"beta_d", w.beta_d},
                 {"sweep", d.sweep},
                 {"torque_limit_fraction", d.torque_limit_fraction},
                 {"distance_smoothing_m", d.distance_smoothing_m},
                 {"fd_step_rad", d.fd_step_rad}}},
               {"check_step_rad", options.check_step_rad},
               {"joint_tolerance_rad", options.joint_tolerance_rad},
               {"constraint_tolerance", options.constraint_tolerance},
               {"master_seed", options.master_seed}};
  if (options.run_time_limit_s > 0) r.options["run_time_limit_s"] = options.run_time_limit_s;
  r.scene = setup.context().scene().name;
  r.task = setup.context().scene().task;
  r.seed = seed;
  r.algorithm = algorithm;
  r.protocol = protocol;
  r.alpha = kDrillRecordAlpha;
  r.key = runKey(r.scene, seed, algorithm, r.protocol, r.alpha, configHash(r.options),
                 setup.context().scene().contentHash());
  return r;
}

std::vector<std::string> drillAlgorithms(const RunnerOptions& options) {
  std::vector<std::string> out;
  for (const DrillWeights& w : options.drill.weights()) out.push_back(drillAlgorithm(w));
  return out;
}

DrillRun runDrill(SceneSetup& setup, int seed, const DrillWeights& w, const RunnerOptions& options,
                  Protocol protocol) {
  DrillRun out;
  RunRecord& r = out.record;
  r = newDrillRecord(setup, seed, w, options, protocol);
  out.trace.key = r.key;
  out.trace.scene = r.scene;
  out.trace.robot = setup.context().model().name();
  out.trace.seed = seed;
  out.trace.weights = w;
  const auto t_run = Clock::now();
  try {
    runOne(setup, seed, w, options, protocol, out);
  } catch (const std::logic_error&) {
    throw;  // a bug: it stops the batch, it is no run's result
  } catch (const std::exception& e) {
    failRun(r, RunStatus::Error, e.what());
  }
  finishRun(r, 0.0, t_run, options.run_time_limit_s);
  out.trace.success = r.success;
  out.trace.status = toString(r.status);
  r.drill = toJson(out.trace);
  return out;
}

}  // namespace pgb::bench
