// One CHOMP iteration on a book-like scene: HERB's right WAM (scenes/robots/herb.urdf, chain
// herb_base -> right_hand_grasp, 7 DOF), all its moving body spheres, the book carried,
// 101 waypoints, distance field at 2 cm. "plain" is single-goal CHOMP (fixed start);
// "start_constrained" adds the free start on a table edge (eqs. 11b-c) and a start cost.
// The drill variants (below) run on scenes/drill_01.yaml.
#include <benchmark/benchmark.h>

#include <vector>

#include "chomp/optimizer.h"
#include "drill/drill_cost.h"
#include "experiment/drill.h"
#include "records/runner_options.h"
#include "scene/loader.h"
#include "tasks/seeds.h"
#include "tasks/transport.h"
#include "world/distance_field.h"

namespace {

using pgb::makePose;
using pgb::Shape;
using pgb::Vec3;

std::vector<pgb::CollisionObject> chompBookScene() {
  std::vector<pgb::CollisionObject> w;
  w.push_back({"table", {Shape::box(Vec3(1.0, 1.6, 0.74), makePose(0.9, 0, 0.37))}});
  w.push_back({"obstacle_0", {Shape::box(Vec3(0.1, 0.1, 0.25), makePose(0.7, -0.3, 0.865))}});
  w.push_back({"obstacle_1", {Shape::box(Vec3(0.12, 0.12, 0.2), makePose(0.9, 0.2, 0.84))}});
  w.push_back({"obstacle_2", {Shape::box(Vec3(0.3, 0.5, 0.02), makePose(0.6, 1.25, 1.2))}});
  return w;
}

struct BookCase {
  pgb::RobotModel model = pgb::RobotModel::fromUrdfFile(PGB_SOURCE_DIR "/scenes/robots/herb.urdf",
                                                        "herb_base", "right_hand_grasp");
  std::vector<pgb::BodySphere> spheres = pgb::generateBodySpheres(model, pgb::SphereOptions());
  pgb::DistanceField sdf;
  pgb::VecX start = pgb::VecX(7), goal = pgb::VecX(7);
  pgb::QuadraticStartCost cost{{0.5, -0.3, 0.0}, 1.0, 0.1};
  pgb::ChompProblem problem;
  BookCase(bool constrained) {
    pgb::SdfOptions so;
    so.resolution_m = 0.02;
    // Cover the arm's whole reach so that no sphere falls back to the exact distance.
    so.bounds = Eigen::AlignedBox3d(Vec3(-0.6, -1.3, 0.0), Vec3(1.6, 1.6, 2.0));
    sdf = pgb::DistanceField::build(chompBookScene(), so);
    start << 0.0, 0.9, 0.0, 1.3, 0.0, 0.6, 0.0;
    goal << 0.8, 0.4, 0.3, 1.6, -0.2, 0.3, 0.5;
    problem.model = &model;
    problem.spheres = &spheres;
    problem.sdf = &sdf;
    problem.goal = goal;
    // The book (0.24 x 0.18 x 0.04 m) held by its spine between the pads.
    const pgb::Iso3 grasp = makePose(0.0, 0.0, 0.09);
    problem.object = pgb::CarriedObject{Vec3(0.24, 0.18, 0.04), grasp, -1, {}};
    if (!constrained) return;
    // A table-edge surface through the start's object pose: y, z, roll, pitch, yaw fixed.
    pgb::KinematicsData d(model);
    pgb::forwardKinematics(model, d, start);
    pgb::StartConstraint c;
    c.frame = pgb::linkPose(model, d, model.tipLink()) * grasp;
    c.select = {false, true, true, true, true, true};
    c.grasp = grasp;
    c.free_min = Vec3(-0.3, 0, 0);
    c.free_max = Vec3(0.3, 0, 0);
    problem.constraint = c;
    problem.start_cost = &cost;
  }
};

void chompIterationBench(benchmark::State& state, bool constrained) {
  BookCase bc(constrained);
  pgb::ChompOptions o;
  pgb::ChompWorkspace ws(bc.problem, o);
  pgb::MatX xi = pgb::straightLineTrajectory(bc.start, bc.goal, o.n_points);
  const pgb::ChompCosts c0 = pgb::prepareIterations(ws, xi);
  // Every timed iteration starts from the same seed, so both variants see the same contacts.
  const pgb::MatX xi0 = xi, grad0 = ws.grad;
  const pgb::VecX start_grad0 = ws.start_grad;
  for (auto _ : state) {
    state.PauseTiming();
    xi = xi0;
    ws.grad = grad0;
    ws.start_grad = start_grad0;
    pgb::ChompCosts c = c0;
    state.ResumeTiming();
    benchmark::DoNotOptimize(pgb::chompIteration(ws, xi, c).backtracks);
  }
  state.counters["spheres"] = static_cast<double>(ws.spheres.size());
  state.counters["self_pairs"] = ws.self ? static_cast<double>(ws.self->pairCount()) : 0.0;
}

void BM_ChompIteration_plain(benchmark::State& s) { chompIterationBench(s, false); }
void BM_ChompIteration_start_constrained(benchmark::State& s) { chompIterationBench(s, true); }

}  // namespace

BENCHMARK(BM_ChompIteration_plain)->Name("BM_ChompIteration/plain")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChompIteration_start_constrained)
    ->Name("BM_ChompIteration/start_constrained")
    ->Unit(benchmark::kMicrosecond);

namespace {
// The cost and gradient evaluation alone, at the seed: the part both variants share.
void chompEvaluateBench(benchmark::State& state, bool constrained) {
  BookCase bc(constrained);
  pgb::ChompOptions o;
  pgb::ChompWorkspace ws(bc.problem, o);
  pgb::MatX xi = pgb::straightLineTrajectory(bc.start, bc.goal, o.n_points);
  pgb::enforceConstraints(ws, xi);
  for (auto _ : state) benchmark::DoNotOptimize(ws.evaluate(xi, &ws.grad).total());
}
void BM_ChompEvaluate_plain(benchmark::State& s) { chompEvaluateBench(s, false); }
void BM_ChompEvaluate_start_constrained(benchmark::State& s) { chompEvaluateBench(s, true); }
}  // namespace

BENCHMARK(BM_ChompEvaluate_plain)->Name("BM_ChompEvaluate/plain")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChompEvaluate_start_constrained)
    ->Name("BM_ChompEvaluate/start_constrained")
    ->Unit(benchmark::kMicrosecond);

// The drill scene of paper §VI-B (scenes/drill_01.yaml, its seed 0): the right iiwa holding
// the drill, 101 waypoints. "drill_plain" is single-goal CHOMP from the seed (fixed start);
// "drill_start_cost" frees the start on the table plane (eqs. 11b-c) with the drill's start
// cost u_R* = beta_f u_f + beta_d u_d (u_f's gradient by central differences). The paper's
// numbers: 30 ms -> 38 ms per iteration, 3.1 s -> 3.9 s per 100 iterations.
namespace {

struct DrillCase {
  const pgb::TaskContext& ctx = context();
  pgb::SeedSet seeds = pgb::loadSeeds(PGB_SOURCE_DIR "/scenes/seeds/drill_01.yaml", ctx);
  pgb::DrillStartCost cost{params()};
  pgb::ChompProblem problem;
  explicit DrillCase(bool start_cost) {
    problem = pgb::transportProblem(ctx, start_cost ? 0 : -1, start_cost ? &cost : nullptr);
    problem.checker = nullptr;  // the optimisation alone
  }
  static const pgb::TaskContext& context() {
    static const pgb::TaskContext c(pgb::loadScene(PGB_SOURCE_DIR "/scenes/drill_01.yaml"),
                                    pgb::bench::runContextOptions());
    return c;
  }
  pgb::DrillCostParams params() const {
    pgb::DrillCostParams p;
    p.beta_f = 0.1;
    p.beta_d = 20.0;
    p.mass_kg = ctx.scene().object.mass_kg;
    p.com_in_tip = ctx.grasp().translation();
    p.start = seeds.seeds.at(0).object;
    return p;
  }
  pgb::MatX seed(int n) const { return pgb::straightLine(seeds.seeds.at(0).start, seeds.goal, n); }
};

void drillIterationBench(benchmark::State& state, bool start_cost) {
  DrillCase dc(start_cost);
  const pgb::ChompOptions o = pgb::bench::drillChompDefaults();  // as configs/drill_*.yaml
  pgb::ChompWorkspace ws(dc.problem, o);
  pgb::MatX xi = dc.seed(o.n_points);
  const pgb::ChompCosts c0 = pgb::prepareIterations(ws, xi);
  const pgb::MatX xi0 = xi, grad0 = ws.grad;
  const pgb::VecX start_grad0 = ws.start_grad;
  int trials = 0;  // trial points the line search evaluated
  for (auto _ : state) {
    state.PauseTiming();
    xi = xi0;
    ws.grad = grad0;
    ws.start_grad = start_grad0;
    pgb::ChompCosts c = c0;
    state.ResumeTiming();
    trials = 1 + pgb::chompIteration(ws, xi, c).backtracks;
    benchmark::DoNotOptimize(trials);
  }
  state.counters["spheres"] = static_cast<double>(ws.spheres.size());
  state.counters["trials"] = trials;
}

// 100 iterations from the seed (early stop disabled), the paper's "total planning time".
void drillRunBench(benchmark::State& state, bool start_cost) {
  DrillCase dc(start_cost);
  pgb::ChompOptions o = pgb::bench::drillChompDefaults();
  o.max_iterations = 100;
  o.relative_tolerance = 0.0;
  o.time_limit_s = 1e9;
  pgb::ChompWorkspace ws(dc.problem, o);
  const pgb::MatX xi0 = dc.seed(o.n_points);
  for (auto _ : state) {
    const pgb::ChompResult r = pgb::optimizeTrajectory(ws, xi0);
    benchmark::DoNotOptimize(r.costs.total());
    state.counters["iterations"] = r.iterations;
  }
}

// Setting up one optimisation of the drill (the workspace: body and object spheres, the
// self-collision pairs and their groups, the obstacle term's buffers, the metric), as every
// drill run does for its optimisation (its score, transportCosts, reuses a workspace the
// context keeps: tasks/scoring_workspaces.h).
void BM_ChompWorkspace_drill(benchmark::State& state) {
  DrillCase dc(true);
  const pgb::ChompOptions o = pgb::bench::drillChompDefaults();
  for (auto _ : state) {
    pgb::ChompWorkspace ws(dc.problem, o);
    benchmark::DoNotOptimize(ws.spheres.data());
  }
}

void BM_ChompIteration_drill_plain(benchmark::State& s) { drillIterationBench(s, false); }
void BM_ChompIteration_drill_start_cost(benchmark::State& s) { drillIterationBench(s, true); }
void BM_Chomp100_drill_plain(benchmark::State& s) { drillRunBench(s, false); }
void BM_Chomp100_drill_start_cost(benchmark::State& s) { drillRunBench(s, true); }

}  // namespace

BENCHMARK(BM_ChompWorkspace_drill)->Name("BM_ChompWorkspace/drill")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChompIteration_drill_plain)
    ->Name("BM_ChompIteration/drill_plain")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChompIteration_drill_start_cost)
    ->Name("BM_ChompIteration/drill_start_cost")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Chomp100_drill_plain)->Name("BM_Chomp100/drill_plain")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Chomp100_drill_start_cost)
    ->Name("BM_Chomp100/drill_start_cost")
    ->Unit(benchmark::kMillisecond);
