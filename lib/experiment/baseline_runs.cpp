#include <optional>
#include <string>
#include <vector>

#include "baselines/ompl_baselines.h"
#include "chomp/start_projection.h"
#include "core/clock.h"
#include "core/error.h"
#include "experiment/algorithms.h"
#include "experiment/book_run_steps.h"
#include "robot/kinematics.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"

namespace pgb::bench {

namespace {

// startset_rrtconnect's start states: the seed's start (with_seed) and then
// ompl.start_states - 1 drawn uniformly on the surface (Rng(deriveSeed(master_seed,
// "<key>/starts/<start_key>"))). Each is put on its piece of the surface (Newton steps of
// eq. 11c) and within the joint limits (the steps may leave them: clamped, then the residual
// checked again), and kept when collision-free with o_tau reachable by pushing.
void addStartSetStarts(SceneSetup& setup, const Seed& seed, const std::string& start_key,
                       const RunnerOptions& options, const ChompOptions& chomp, bool with_seed,
                       const std::string& key, std::vector<VecX>& starts,
                       std::vector<int>& surfaces) {
  const TaskContext& ctx = setup.context();
  const Reconfiguration& rec = setup.reconfiguration();
  const RobotModel& model = ctx.model();
  KinematicsData data(model);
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
  if (with_seed) add(seed.start, seed.point.surface);
  Rng rng(deriveSeed(options.master_seed, key + "/starts/" + start_key));
  const VecX home = ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(model.dof());
  for (int k = 1; k < options.ompl.start_states; ++k) {
    const std::optional<Seed> s = sampleSeed(ctx, rng, home, data, options.ompl.start_draws);
    if (s) add(s->start, s->point.surface);
  }
}

}  // namespace

// One run of an OMPL baseline (lib/baselines/ompl_baselines.h) from `seed`, scored and validated
// as runChomp's: the same validateBookRun(), the cost by transportCosts() (the terms CHOMP reports;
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
    addStartSetStarts(setup, seed, start_key, options, chomp, !informed, r.key, starts, surfaces);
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
  validateBookRun(setup, res, surface, options, r);
  finish();
}

}  // namespace pgb::bench
