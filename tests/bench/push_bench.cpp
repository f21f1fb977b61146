// The reconfiguration cost map of the book scene (1 cm, 16 headings). Both cost-map
// benchmarks report the bytes of problem (primitive set included), search and map (MB).
//
// BM_CostMap: everything that depends on the scene — obstacle rasterisation and clearance,
// the problem's edge table, Dijkstra with every collision check, and the interpolated
// start-cost map — with the scene-independent PrimitiveSet (primitives and swept cells)
// built once outside the timed loop and shared, as every problem of the same object,
// hand and options shares it (PrimitiveSet::shared).
//
// BM_CostMapCold: the same plus building a fresh PrimitiveSet (primitives and swept
// cells) in every iteration: the cost of a first problem of its key.
//
// BM_PrimitiveSet: building the PrimitiveSet alone. BM_CostToComeOnly: the search alone.
#include <benchmark/benchmark.h>

#include "../push/fixtures.h"
#include "push/cost_to_come.h"
#include "push/start_cost_map.h"

namespace {

void costMap(benchmark::State& state, bool cold) {
  const pgb::Scene scene = pgb::test::bookScene();
  const pgb::PushOptions options;
  const pgb::PrimitiveKey key = pgb::primitiveKey(scene.object.size, options);
  const std::shared_ptr<const pgb::PrimitiveSet> warm = pgb::PrimitiveSet::build(key);
  std::size_t bytes = 0, reachable = 0;
  for (auto _ : state) {
    const pgb::PushProblem problem =
        pgb::fromScene(scene, options, cold ? pgb::PrimitiveSet::build(key) : warm);
    const pgb::CostToCome ctc = pgb::computeCostToCome(problem);
    const pgb::StartCostMap map(problem, ctc);
    benchmark::DoNotOptimize(map.maxReachableCost());
    bytes = problem.bytes() + ctc.bytes() + map.bytes();
    reachable = ctc.reachable;
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["reachable"] = static_cast<double>(reachable);
}

}  // namespace

static void BM_CostMap(benchmark::State& state) { costMap(state, false); }
BENCHMARK(BM_CostMap)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

static void BM_CostMapCold(benchmark::State& state) { costMap(state, true); }
BENCHMARK(BM_CostMapCold)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

static void BM_PrimitiveSet(benchmark::State& state) {
  const pgb::PrimitiveKey key =
      pgb::primitiveKey(pgb::test::bookScene().object.size, pgb::PushOptions());
  for (auto _ : state) benchmark::DoNotOptimize(pgb::PrimitiveSet::build(key)->border());
}
BENCHMARK(BM_PrimitiveSet)->Unit(benchmark::kMillisecond);

static void BM_CostToComeOnly(benchmark::State& state) {
  const pgb::PushProblem problem = pgb::fromScene(pgb::test::bookScene(), pgb::PushOptions());
  for (auto _ : state) benchmark::DoNotOptimize(pgb::computeCostToCome(problem).reachable);
}
BENCHMARK(BM_CostToComeOnly)->Unit(benchmark::kMillisecond);

// BM_SurfaceFeasibility/<k>: the push arm's feasibility over every cell of scenes/book_0<k>'s
// constraint surface (tasks/surface_feasibility.h: the push to every cell the lattice reaches,
// planned by one ArmPushPlanner, re-planned until followed or none is left), the lattice
// restricted to the arm's reach as the runs build it; the reach map is built before the timed
// loop. Counters: cells, arm-feasible cells, searches after removals, actions checked.
#include "scene/loader.h"
#include "tasks/surface_feasibility.h"

namespace {

void BM_SurfaceFeasibility(benchmark::State& state) {
  const std::string file =
      std::string(PGB_SOURCE_DIR) + "/scenes/book_0" + std::to_string(state.range(0)) + ".yaml";
  const pgb::TaskContext ctx(pgb::loadScene(file), pgb::ContextOptions{});
  pgb::PushArmOptions options;
  options.threads = 2;
  const pgb::Reconfiguration rec(ctx, pgb::PushOptions{}, &options);
  pgb::SurfaceFeasibility f;
  for (auto _ : state) {
    f = pgb::computeSurfaceFeasibility(ctx, rec, options, 1);
    benchmark::DoNotOptimize(f.feasible_length_m);
  }
  int feasible = 0;
  for (const pgb::SurfaceCell& c : f.cells) feasible += c.arm_feasible;
  state.counters["cells"] = static_cast<double>(f.cells.size());
  state.counters["feasible"] = feasible;
  state.counters["searches"] = f.searches;
  state.counters["actions"] = f.actions;
}

}  // namespace

BENCHMARK(BM_SurfaceFeasibility)
    ->DenseRange(1, 9)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
