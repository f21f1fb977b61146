#include <benchmark/benchmark.h>

#include "core/rng.h"

static void BM_RngUniform(benchmark::State& state) {
  pgb::Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(rng.uniform());
}
BENCHMARK(BM_RngUniform);
