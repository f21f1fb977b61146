// `pregrasp-bench optimize SCENE --seed K [--config FILE] [--algorithm A] [--protocol P]
// [--alpha A] [--seeds FILE] [--out FILE.json]`: one run of `run`, on one seed, written as
// its record (the JSON of one runs.jsonl line). It is the same code with the same options
// as `run`, so the record equals the one `run` writes for that case, timings aside.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "batch/batch.h"
#include "core/error.h"
#include "experiment/algorithms.h"
#include "records/algorithm.h"
#include "records/record.h"
#include "scene/yaml_reader.h"

namespace pgb::app {
namespace {

struct OptimizeArgs {
  std::string scene, seeds, out, config;
  std::string algorithm = bench::toString(bench::Algorithm::StartsetChomp), protocol = "single";
  int seed = 0;
  double alpha = 0.5;
  bool alpha_given = false;
};

int runOptimize(const OptimizeArgs& a) {
  using namespace bench;
  const auto protocol = protocolFromString(a.protocol);
  // time_matched restarts up to the batch's slowest first run: not a property of one case.
  if (!protocol || (*protocol != Protocol::Single && *protocol != Protocol::EqualIterations))
    throw InputError("--protocol: expected single or equal_iterations, got '" + a.protocol + "'");
  const std::optional<Algorithm> which = algorithmFromName(a.algorithm);
  if (!which || *which == Algorithm::BestOf)
    throw InputError("--algorithm: expected one of the algorithms of `run` but best_of, got '" +
                     a.algorithm + "'");
  RunnerOptions options = a.config.empty() ? RunnerOptions{} : loadRunnerOptions(a.config);
  if (a.alpha_given) {
    if (!(a.alpha >= 0.0 && a.alpha <= 1.0))
      throw InputError("--alpha: expected a number in [0, 1], got " + formatNumber(a.alpha));
    options.alpha = a.alpha;
  }
  const auto setup =
      namingFile(a.scene, [&] { return std::make_unique<SceneSetup>(a.scene, options, a.seeds); });
  const int n = static_cast<int>(setup->seeds().seeds.size());
  if (a.seed < 0 || a.seed >= n)
    throw InputError("--seed: expected an index in 0.." + std::to_string(n - 1) + " of " +
                     setup->seedsFile() + ", got " + std::to_string(a.seed));
  RunRecord r = runAlgorithm(*setup, a.seed, a.algorithm, *protocol, options);
  r.key = recordKey(*setup, a.seed, a.algorithm, *protocol, options);  // as the batch logs it
  writeJson(toJson(r), a.out);
  std::cerr << r.scene << " seed " << a.seed << " " << r.algorithm << ": " << toString(r.status)
            << (r.message.empty() ? "" : " (" + r.message + ")") << ", cost " << r.cost.total
            << ", " << r.iterations << " iterations, " << r.time_s << " s\n";
  return kExitOk;
}

const CommandRegistrar kOptimizeRegistrar(
    "optimize", "One run of `run` (an algorithm on one seed of a scene), written as its record",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<OptimizeArgs>();
      sub.add_option("scene", a->scene, "scene YAML file")->required();
      sub.add_option("--seed", a->seed, "seed index in the seed file")->required();
      sub.add_option("--config", a->config, "runner options, as for run (e.g. configs/book.yaml)")
          ->check(nonEmptyPath());
      sub.add_option("--algorithm", a->algorithm,
                     "an algorithm of run but best_of (default startset_chomp)");
      sub.add_option("--protocol", a->protocol, "single (default) | equal_iterations");
      CLI::Option* alpha = sub.add_option("--alpha", a->alpha,
                                          "cost weighting alpha in [0, 1] (overrides the config)");
      sub.add_option("--seeds", a->seeds, "seed file (default: scenes/seeds/<scene>.yaml)");
      sub.add_option("--out", a->out, "write the JSON here instead of stdout")
          ->check(nonEmptyPath());
      return [a, alpha] {
        a->alpha_given = alpha->count() > 0;
        return runOptimize(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
