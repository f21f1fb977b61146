// `pregrasp-bench run SCENE... [--config FILE] [--out DIR] [--protocol P] [--alpha A]
//  [--jobs N] [--shard I/N] [--resume [--allow-version-change]] [--time-limit S] [--quiet]`:
// the experiments of paper §VI. Every algorithm of the config on every seed of every book scene,
// and every weighting of the drill's start cost on every seed of every drill scene (of the shard),
// cases run by N threads; one record per run appended to DIR/runs.jsonl, then runs.csv,
// summary.json and manifest.json. Exit 0 when the batch completed (failed runs included), 2 on bad
// input or usage (nothing is written then), 130 when stopped by SIGINT or SIGTERM (the outputs are
// written from the runs that completed).
#include <cmath>
#include <optional>
#include <thread>

#include "analysis/outputs.h"
#include "app/batch_request.h"
#include "app/cli_checks.h"
#include "app/command.h"
#include "core/error.h"
#include "records/run_dir.h"
#include "scene/yaml_reader.h"

namespace pgb::app {
namespace {

struct RunArgs {
  std::vector<std::string> scenes;
  std::string config, out, protocol = "single", shard;
  double alpha = std::numeric_limits<double>::quiet_NaN();
  bool alpha_given = false;  ///< --alpha was passed (whatever its value, NaN included)
  double time_limit = 0.0;
  bool time_limit_given = false;
  int jobs = 0;
  bool jobs_given = false;  ///< else hardware_concurrency()
  bool resume = false, quiet = false, allow_version_change = false;
  std::vector<std::string> argv;
};

std::string timestampDir() { return bench::utcNow("out/%Y%m%dT%H%M%SZ"); }

int runRun(const RunArgs& a) {
  using namespace bench;
  const auto protocol = protocolFromString(a.protocol);
  if (!protocol)
    throw InputError(
        "--protocol: expected single, time_matched, equal_iterations or alpha_sweep, got '" +
        a.protocol + "'");
  RunnerOptions options = a.config.empty() ? RunnerOptions{} : loadRunnerOptions(a.config);
  if (a.alpha_given) {
    if (!(a.alpha >= 0.0 && a.alpha <= 1.0))
      throw InputError("--alpha: expected a number in [0, 1], got " + formatNumber(a.alpha));
    options.alpha = a.alpha;
  }
  if (a.time_limit_given) {
    if (!(a.time_limit >= 0.0) || !std::isfinite(a.time_limit))
      throw InputError("--time-limit: expected seconds >= 0 (0 = no limit), got " +
                       formatNumber(a.time_limit));
    options.run_time_limit_s = a.time_limit;
  }
  BatchRequest req;
  req.jobs = jobsFromFlag(a.jobs_given ? std::optional<int>(a.jobs) : std::nullopt);
  req.shard = shardFromFlag(a.shard);
  // alpha_sweep: the whole batch once per weighting (single-run CHOMP options each time).
  req.sweep_alphas = *protocol == Protocol::AlphaSweep && !a.alpha_given;
  req.scenes = a.scenes;
  req.options = options;
  req.protocol = *protocol;
  req.dir = a.out.empty() ? timestampDir() : a.out;
  req.config_file = a.config;
  req.resume = a.resume;
  req.allow_version_change = a.allow_version_change;
  req.quiet = a.quiet;
  req.argv = a.argv;
  return executeBatch(req);
}

}  // namespace

int jobsFromFlag(std::optional<int> jobs) {
  if (jobs && *jobs < 1)
    throw InputError("--jobs: expected a number >= 1, got " + std::to_string(*jobs));
  return jobs ? *jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

bench::Shard shardFromFlag(const std::string& text) {
  if (text.empty()) return {};
  const auto shard = bench::parseShard(text);
  if (!shard)
    throw InputError("--shard: expected I/N with 0 <= I < N (I counts from 0), got '" + text + "'");
  return *shard;
}

namespace {

const CommandRegistrar kRunRegistrar(
    "run", "Run the paper's algorithms on every seed of the scenes (runs.jsonl, summary)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RunArgs>();
      sub.add_option("scenes", a->scenes, "scene YAML files")->required();
      sub.add_option("--config", a->config, "runner options (e.g. configs/book.yaml)")
          ->check(nonEmptyPath());
      sub.add_option("--out", a->out, "run directory (default out/<UTC timestamp>)")
          ->check(nonEmptyPath());
      sub.add_option("--protocol", a->protocol,
                     "single | time_matched (restarts until the slowest first run's time) | "
                     "alpha_sweep (every alpha of the config's alphas) | equal_iterations");
      CLI::Option* alpha = sub.add_option("--alpha", a->alpha,
                                          "cost weighting alpha in [0, 1] (overrides the config)");
      CLI::Option* jobs =
          sub.add_option("--jobs,-j", a->jobs,
                         "cases run in parallel (default: the number of cores); records do not "
                         "depend on it");
      sub.add_option("--shard", a->shard,
                     "run only shard I of N (I/N, I counted from 0), a partition by case");
      sub.add_flag("--resume", a->resume,
                   "continue the batch in --out DIR: runs already in DIR/runs.jsonl are skipped "
                   "(without it a DIR that holds runs is an error)");
      sub.add_flag("--allow-version-change", a->allow_version_change,
                   "with --resume: continue a directory whose runs another build made (the "
                   "manifest lists it in earlier_builds)");
      CLI::Option* time_limit =
          sub.add_option("--time-limit", a->time_limit,
                         "wall-clock limit of one run, s (overrides run_time_limit_s; 0 = none)");
      sub.add_flag("--quiet,-q", a->quiet, "no progress on stderr (the final line stays)");
      return [a, alpha, jobs, time_limit] {
        a->alpha_given = alpha->count() > 0;
        a->jobs_given = jobs->count() > 0;
        a->time_limit_given = time_limit->count() > 0;
        a->argv = {"pregrasp-bench", "run"};
        for (const std::string& s : a->scenes) a->argv.push_back(s);
        if (!a->config.empty()) a->argv.insert(a->argv.end(), {"--config", a->config});
        if (!a->out.empty()) a->argv.insert(a->argv.end(), {"--out", a->out});
        a->argv.insert(a->argv.end(), {"--protocol", a->protocol});
        if (a->alpha_given) a->argv.insert(a->argv.end(), {"--alpha", formatNumber(a->alpha)});
        if (a->jobs_given) a->argv.insert(a->argv.end(), {"--jobs", std::to_string(a->jobs)});
        if (!a->shard.empty()) a->argv.insert(a->argv.end(), {"--shard", a->shard});
        if (a->resume) a->argv.push_back("--resume");
        if (a->allow_version_change) a->argv.push_back("--allow-version-change");
        if (a->time_limit_given)
          a->argv.insert(a->argv.end(), {"--time-limit", formatNumber(a->time_limit)});
        if (a->quiet) a->argv.push_back("--quiet");
        return runRun(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
