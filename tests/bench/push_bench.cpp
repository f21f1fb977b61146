// BM_CostMap: the whole reconfiguration cost map of the book scene (1 cm, 16 headings):
// obstacle rasterisation, primitives and swept cells, Dijkstra with every collision
// check, and the interpolated start-cost map. Reports the bytes of those structures.
#include <benchmark/benchmark.h>

#include "../push/fixtures.h"
#include "push/cost_to_come.h"
#include "push/start_cost_map.h"

static void BM_CostMap(benchmark::State& state) {
  const pgb::Scene scene = pgb::test::bookScene();
  const pgb::PushOptions options;
  std::size_t bytes = 0, reachable = 0;
  for (auto _ : state) {
    const pgb::PushProblem problem = pgb::fromScene(scene, options);
    const pgb::CostToCome ctc = pgb::computeCostToCome(problem);
    const pgb::StartCostMap map(problem, ctc);
    benchmark::DoNotOptimize(map.maxReachableCost());
    bytes = problem.bytes() + ctc.bytes() + map.bytes();
    reachable = ctc.reachable;
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["reachable"] = static_cast<double>(reachable);
}
BENCHMARK(BM_CostMap)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

static void BM_CostToComeOnly(benchmark::State& state) {
  const pgb::PushProblem problem = pgb::fromScene(pgb::test::bookScene(), pgb::PushOptions());
  for (auto _ : state) benchmark::DoNotOptimize(pgb::computeCostToCome(problem).reachable);
}
BENCHMARK(BM_CostToComeOnly)->Unit(benchmark::kMillisecond);
