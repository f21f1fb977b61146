#include <benchmark/benchmark.h>

#include <string>

#include "core/rng.h"
#include "scene/yaml_reader.h"

static void BM_RngUniform(benchmark::State& state) {
  pgb::Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(rng.uniform());
}
BENCHMARK(BM_RngUniform);

// The YAML reader on a list of n empty entries ("  -" lines): its time per entry should not
// grow with n (BigO fitted over 10^3 to 10^5; tests/scene/yaml_reader_test.cpp checks the
// result, not the time).
static void BM_YamlEmptyEntries(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string text = "list:\n";
  for (int i = 0; i < n; ++i) text += "  -\n";
  text += "end: 1\n";
  for (auto _ : state) {
    const pgb::YamlNode node = pgb::YamlNode::parse(text, "l.yaml");
    benchmark::DoNotOptimize(node.get("list").items().size());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_YamlEmptyEntries)->RangeMultiplier(10)->Range(1000, 100000)->Complexity();
