// `pregrasp-bench run SCENE... [--config FILE] [--out DIR] [--protocol P] [--alpha A]`:
// the experiments of paper §VI-A. Every algorithm of the config on every seed of every
// scene; one record per run appended to DIR/runs.jsonl, then runs.csv, summary.json and
// manifest.json. --protocol single | equal_iterations | alpha_sweep. Exit 0 when the batch
// completed (failed runs included), 2 on bad input (nothing is written then).
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "bench/batch.h"
#include "bench/outputs.h"
#include "core/error.h"
#include "scene/yaml_reader.h"

namespace pgb::app {
namespace {

struct RunArgs {
  std::vector<std::string> scenes;
  std::string config, out, protocol = "single";
  double alpha = std::numeric_limits<double>::quiet_NaN();
  bool alpha_given = false;  ///< --alpha was passed (whatever its value, NaN included)
  std::vector<std::string> argv;
};

std::string timestampDir() { return bench::utcNow("out/%Y%m%dT%H%M%SZ"); }

int runRun(const RunArgs& a) {
  using namespace bench;
  const auto protocol = protocolFromString(a.protocol);
  if (!protocol || *protocol == Protocol::TimeMatched)
    throw InputError("--protocol: expected single, equal_iterations or alpha_sweep, got '" +
                     a.protocol + "'");
  RunnerOptions options = a.config.empty() ? RunnerOptions{} : loadRunnerOptions(a.config);
  if (a.alpha_given) {
    if (!(a.alpha >= 0.0 && a.alpha <= 1.0))
      throw InputError("--alpha: expected a number in [0, 1], got " + formatNumber(a.alpha));
    options.alpha = a.alpha;
  }
  options.validate();
  // Everything is read before anything is written.
  std::vector<std::unique_ptr<SceneSetup>> setups;
  std::vector<SceneSetup*> scenes;
  for (const std::string& file : a.scenes) {
    if (!std::filesystem::is_regular_file(file))
      throw InputError(SourceLocation{file, 0, 0, ""}, "expected a scene file, got nothing");
    setups.push_back(std::make_unique<SceneSetup>(file, options));
    scenes.push_back(setups.back().get());
  }
  const std::string dir = a.out.empty() ? timestampDir() : a.out;
  std::filesystem::create_directories(std::filesystem::path(dir).parent_path().empty()
                                          ? std::filesystem::path(".")
                                          : std::filesystem::path(dir).parent_path());
  RunLog log(dir);
  std::vector<RunRecord> records;
  // alpha_sweep: the whole batch once per weighting (single-run CHOMP options each time).
  const std::vector<double> alphas = *protocol == Protocol::AlphaSweep && !a.alpha_given
                                         ? options.alphas
                                         : std::vector<double>{options.alpha};
  for (double alpha : alphas) {
    RunnerOptions o = options;
    o.alpha = alpha;
    for (RunRecord& r : runBatch(scenes, o, *protocol, log, &std::cerr))
      records.push_back(std::move(r));
  }

  ManifestInput manifest;
  manifest.command_line = a.argv;
  manifest.config = toJson(options);
  manifest.config["protocol"] = toString(*protocol);
  manifest.config["scenes"] = a.scenes;
  if (!a.config.empty()) manifest.config["config_file"] = a.config;
  for (const SceneSetup* s : scenes) manifest.seed_files.push_back(s->seedsFile());
  if (!a.config.empty()) manifest.seed_files.push_back(a.config);
  manifest.extra["master_seed"] = options.master_seed;
  writeOutputs(dir, readRunLog(log.path()).records, manifest);
  int ok = 0;
  for (const RunRecord& r : records) ok += r.success ? 1 : 0;
  std::cerr << dir << ": " << records.size() << " runs, " << ok << " successful\n";
  return kExitOk;
}

const CommandRegistrar kRegistrar(
    "run", "Run the paper's algorithms on every seed of the scenes (runs.jsonl, summary)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RunArgs>();
      sub.add_option("scenes", a->scenes, "scene YAML files")->required();
      sub.add_option("--config", a->config, "runner options (e.g. configs/book.yaml)");
      sub.add_option("--out", a->out, "run directory (default out/<UTC timestamp>)");
      sub.add_option(
          "--protocol", a->protocol,
          "single | equal_iterations | alpha_sweep (every alpha of the config's alphas)");
      CLI::Option* alpha = sub.add_option("--alpha", a->alpha,
                                          "cost weighting alpha in [0, 1] (overrides the config)");
      return [a, alpha] {
        a->alpha_given = alpha->count() > 0;
        a->argv = {"pregrasp-bench", "run"};
        for (const std::string& s : a->scenes) a->argv.push_back(s);
        if (!a->config.empty()) a->argv.insert(a->argv.end(), {"--config", a->config});
        if (!a->out.empty()) a->argv.insert(a->argv.end(), {"--out", a->out});
        a->argv.insert(a->argv.end(), {"--protocol", a->protocol});
        if (a->alpha_given) a->argv.insert(a->argv.end(), {"--alpha", formatNumber(a->alpha)});
        return runRun(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
