// `pregrasp-bench drill SCENE... --config configs/drill_beta_f.yaml [--out DIR]`: the drill
// experiment of paper §VI-B. Reconfiguration CHOMP with the drill's start cost for every
// weighting (beta_f, beta_d) of the config on every seed of every scene; one record per run
// appended to DIR/runs.jsonl (keys already there are not run again) and its trace (o_s, o_tau
// per iteration, cost parts, torques) to DIR/drill.jsonl; then runs.csv, summary.json and
// manifest.json. Exit 0 when the sweep completed (failed runs included), 2 on bad input.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "app/command.h"
#include "bench/drill.h"
#include "bench/outputs.h"
#include "bench/run_log.h"
#include "core/error.h"

namespace pgb::app {
namespace {

struct DrillArgs {
  std::vector<std::string> scenes;
  std::string config, out;
  std::vector<std::string> argv;
};

int runDrillCommand(const DrillArgs& a) {
  using namespace bench;
  const DrillOptions options = loadDrillOptions(a.config);
  std::vector<std::unique_ptr<SceneSetup>> setups;
  for (const std::string& file : a.scenes) {
    if (!std::filesystem::is_regular_file(file))
      throw InputError(SourceLocation{file, 0, 0, ""}, "expected a scene file, got nothing");
    setups.push_back(std::make_unique<SceneSetup>(file, options.runner, "", drillContextOptions()));
    if (setups.back()->context().scene().task != TaskType::Drill)
      throw InputError(SourceLocation{file, 0, 0, "task"}, "expected a drill scene, got book");
  }
  const std::string dir = a.out.empty() ? utcNow("out/drill-%Y%m%dT%H%M%SZ") : a.out;
  std::filesystem::create_directories(dir);
  RunLog log(dir);
  std::set<std::string> done;
  for (const RunRecord& r : readRunLog(log.path()).records) done.insert(r.key);
  std::ofstream traces(std::filesystem::path(dir) / "drill.jsonl", std::ios::app);
  int runs = 0, ok = 0;
  for (auto& setup : setups) {
    for (const DrillWeights& w : options.weights) {
      for (int seed = 0; seed < static_cast<int>(setup->seeds().seeds.size()); ++seed) {
        if (done.count(newDrillRecord(*setup, seed, w, options).key)) continue;
        const DrillRun run = runDrill(*setup, seed, w, options);
        log.append(run.record);
        traces << toJson(run.trace).dump() << "\n" << std::flush;
        ++runs;
        ok += run.record.success ? 1 : 0;
        std::cerr << run.record.scene << " seed " << seed << " " << run.record.algorithm << ": "
                  << toString(run.record.status) << " (" << run.record.iterations << " it, "
                  << formatNumber(run.record.time_s) << " s)\n";
      }
    }
  }
  ManifestInput manifest;
  manifest.command_line = a.argv;
  manifest.config = toJson(options);
  manifest.config["scenes"] = a.scenes;
  manifest.config["config_file"] = a.config;
  for (const auto& s : setups) manifest.seed_files.push_back(s->seedsFile());
  manifest.seed_files.push_back(a.config);
  manifest.extra["master_seed"] = options.runner.master_seed;
  manifest.extra["experiment"] = "drill";
  writeOutputs(dir, readRunLog(log.path()).records, manifest);
  std::cerr << dir << ": " << runs << " runs, " << ok << " successful\n";
  return kExitOk;
}

const CommandRegistrar kRegistrar(
    "drill", "Run the drill experiment's weight sweeps (runs.jsonl, drill.jsonl, summary)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<DrillArgs>();
      sub.add_option("scenes", a->scenes, "drill scene YAML files")->required();
      sub.add_option("--config", a->config, "sweep (e.g. configs/drill_beta_f.yaml)")->required();
      sub.add_option("--out", a->out, "run directory (default out/drill-<UTC timestamp>)");
      return [a] {
        a->argv = {"pregrasp-bench", "drill"};
        for (const std::string& s : a->scenes) a->argv.push_back(s);
        a->argv.insert(a->argv.end(), {"--config", a->config});
        if (!a->out.empty()) a->argv.insert(a->argv.end(), {"--out", a->out});
        return runDrillCommand(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
