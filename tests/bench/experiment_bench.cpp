// Whole parts of a run: the arms' reach map (built afresh, uncached), and one case of the main
// job end to end on a scene whose shared parts (lattice, surface, distance fields) are built
// before the timed loop: book_01's first seed (the four book algorithms), and drill_01's (the
// iiwa) and drill_04's (HERB's WAM) first seed (Reconfiguration CHOMP with the drill's start
// cost, beta_f = 0.3, beta_d = 20).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "batch/batch.h"
#include "experiment/scene_setup.h"
#include "tasks/push_arm.h"
#include "tasks/reconfiguration.h"

namespace {

const std::string kScenes = std::string(PGB_SOURCE_DIR) + "/scenes/";

void BM_ReachMap(benchmark::State& state) {
  pgb::bench::SceneSetup setup(kScenes + "book_01.yaml", pgb::bench::RunnerOptions{});
  const pgb::PushProblem& pb = setup.reconfiguration().problem();
  pgb::PushArmOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(pgb::buildReachMapBits(setup.context(), pb, options).size());
}

// One case, every algorithm of the options, records computed afresh (nothing taken from a log).
void caseOf(benchmark::State& state, const std::string& scene) {
  const pgb::bench::RunnerOptions options;
  pgb::bench::SceneSetup setup(kScenes + scene, options);
  setup.surface();
  const std::map<std::string, pgb::bench::RunRecord> none;
  int runs = 0, ok = 0;
  for (auto _ : state) {
    const auto records = pgb::bench::runCase(setup, 0, options, pgb::bench::Protocol::Single, none,
                                             [](const pgb::bench::CaseRun&) {});
    runs = static_cast<int>(records.size());
    ok = 0;
    for (const auto& r : records) ok += r.record.success ? 1 : 0;
  }
  state.counters["runs"] = runs;
  state.counters["successes"] = ok;
}

void BM_BookCase(benchmark::State& state) { caseOf(state, "book_01.yaml"); }
void BM_DrillCase(benchmark::State& state) { caseOf(state, "drill_01.yaml"); }
void BM_DrillCaseWam(benchmark::State& state) { caseOf(state, "drill_04.yaml"); }

}  // namespace

BENCHMARK(BM_ReachMap)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_BookCase)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrillCase)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrillCaseWam)->Name("BM_DrillCase/wam")->Unit(benchmark::kMillisecond);
