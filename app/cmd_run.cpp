// `pregrasp-bench run SCENE... [--config FILE] [--out DIR] [--protocol P] [--alpha A]
//  [--jobs N] [--shard I/N] [--resume [--allow-version-change]] [--time-limit S] [--quiet]`:
// the experiments of paper §VI. Every algorithm of the config on every seed of every book scene,
// and every weighting of the drill's start cost on every seed of every drill scene (of the shard),
// cases run by N threads; one record per run appended to DIR/runs.jsonl, then runs.csv,
// summary.json and manifest.json. Exit 0 when the batch completed (failed runs included), 2 on bad
// input or usage (nothing is written then), 130 when stopped by SIGINT or SIGTERM (the outputs are
// written from the runs that completed).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include "app/batch_request.h"
#include "app/command.h"
#include "bench/batch.h"
#include "bench/json_input.h"
#include "bench/outputs.h"
#include "bench/progress.h"
#include "bench/run_dir.h"
#include "core/error.h"
#include "core/version.h"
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

// SIGINT / SIGTERM: the first stops the batch taking new cases, a second one ends the
// process at once (records already appended are safe either way).
std::atomic<bool> g_stop{false};

extern "C" void onStopSignal(int sig) {
  if (g_stop.load()) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  g_stop.store(true);
  static const char kMessage[] =
      "\nstopping: no new cases; finishing those in flight (signal again to stop at once)\n";
  const ssize_t n = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  (void)n;
}

// Installs the handlers for its lifetime.
class StopSignals {
 public:
  StopSignals() {
    g_stop.store(false);
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// Whether DIR/runs.jsonl exists and is not empty.
bool hasRuns(const std::string& dir) {
  const auto path = std::filesystem::path(dir) / "runs.jsonl";
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > 0;
}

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

int executeBatch(const BatchRequest& req) {
  using namespace bench;
  const RunnerOptions& options = req.options;
  options.validate();
  const std::optional<Protocol> protocol = req.protocol;
  BatchOptions batch;
  batch.jobs = req.jobs;
  batch.shard = req.shard;
  if (req.sweep_alphas) batch.alphas = options.alphas;
  const std::string& dir = req.dir;
  requireOutputDir(dir, "--out");

  // One process per directory, and a second one is told so before it spends time on the
  // scenes: the lock comes first. Everything else is read before anything is written; a
  // directory made only to hold the lock is removed again when the input is refused.
  const bool existed = std::filesystem::exists(dir);
  createOutputDir(dir, "--out");
  std::optional<DirLock> lock(std::in_place, dir);
  struct RemoveIfRefused {
    std::optional<DirLock>& lock;
    const std::string& dir;
    bool existed, armed = true;
    ~RemoveIfRefused() {
      if (!armed || existed) return;
      lock.reset();
      std::error_code ec;
      std::filesystem::remove(dir, ec);  // only when empty
    }
  } cleanup{lock, dir, existed};
  std::vector<std::unique_ptr<SceneSetup>> setups;
  std::vector<SceneSetup*> scenes;
  std::set<std::string> names;
  for (const std::string& file : req.scenes) {
    setups.push_back(namingFile(file, [&] { return std::make_unique<SceneSetup>(file, options); }));
    scenes.push_back(setups.back().get());
    if (!names.insert(scenes.back()->context().scene().name).second)
      throw InputError(SourceLocation{file, 0, 0, ""},
                       "scene '" + scenes.back()->context().scene().name + "' is given twice");
  }
  requireProtocolFits(scenes, *protocol);
  const BatchPlan plan = planBatch(scenes, options, *protocol, batch);

  ManifestInput manifest;
  manifest.command_line = req.argv;
  manifest.config = toJson(options);
  manifest.config["protocol"] = toString(*protocol);
  manifest.config["scenes"] = req.scenes;
  if (!req.config_file.empty()) manifest.config["config_file"] = req.config_file;
  for (const SceneSetup* s : scenes) {
    manifest.seed_files.push_back(s->seedsFile());
    const Scene& sc = s->context().scene();
    manifest.scenes.push_back({sc.name, s->sceneFile(), sc.file_hash, sc.robot.urdf, sc.urdf_hash,
                               sc.contentHash(), s->seedsFile()});
  }
  if (!req.config_file.empty()) manifest.seed_files.push_back(req.config_file);
  manifest.extra["master_seed"] = options.master_seed;
  manifest.extra["jobs"] = batch.jobs;
  manifest.extra["shard"] = {{"index", batch.shard.index}, {"count", batch.shard.count}};
  nlohmann::json expected = nlohmann::json::array();
  for (const ExpectedCase& c : plan.expected_cases) expected.push_back(toJson(c));
  manifest.extra["expected_cases"] = std::move(expected);
  manifest.extra["batch_runs"] = plan.batch_runs;
  manifest.extra["complete"] = false;
  manifest.extra["algorithm_order"] = algorithmOrder(options);
  for (const auto& [k, v] : req.manifest_extra.items()) manifest.extra[k] = v;
  nlohmann::json now = makeManifest(manifest);

  // What the directory holds is checked under the lock.
  cleanup.armed = false;
  if (hasRuns(dir)) {
    if (!req.resume)
      throw InputError(dir +
                       " already holds runs (runs.jsonl): pass --resume to continue that "
                       "batch (runs already recorded are skipped), or choose another --out");
    const std::string old_file = (std::filesystem::path(dir) / "manifest.json").string();
    if (!std::filesystem::exists(old_file))
      throw InputError(SourceLocation{old_file, 0, 0, ""},
                       "--resume: expected the manifest of the runs in runs.jsonl, got nothing: "
                       "what made them cannot be told; choose another --out");
    const nlohmann::json old = loadJsonFile(old_file);
    if (!old.is_object())
      throw InputError(SourceLocation{old_file, 0, 0, ""}, "expected a JSON object");
    const std::vector<std::string> differences =
        resumeDifferences(old, now, req.allow_version_change);
    if (!differences.empty()) {
      std::string message =
          "--resume: the runs in " + dir + " were made by other inputs or another build:";
      for (const std::string& d : differences) message += "\n  " + d;
      message += "\nresume with the same inputs, or choose another --out";
      throw InputError(SourceLocation{old_file, 0, 0, ""}, message);
    }
    // The builds that wrote the runs before this one stay listed.
    nlohmann::json earlier = old.contains("earlier_builds") && old["earlier_builds"].is_array()
                                 ? old["earlier_builds"]
                                 : nlohmann::json::array();
    if (buildDiffers(old, now)) {
      std::cerr << "warning: " << dir << " holds runs of build " << old.value("tool_version", "?")
                << " (" << old.value("git_sha", "?") << "); continuing with " << toolVersion()
                << " (" << gitSha() << ") as --allow-version-change asks\n";
      earlier.push_back({{"tool_version", old.value("tool_version", "")},
                         {"git_sha", old.value("git_sha", "")},
                         {"date", old.value("date", "")}});
    }
    if (!earlier.empty()) {
      manifest.extra["earlier_builds"] = earlier;
      now = makeManifest(manifest);
    }
  }
  RunLog log(dir);
  for (const std::string& w : log.existing().warnings) std::cerr << "warning: " << w << "\n";
  // What the directory is for, before its first record: a run killed at any point leaves
  // a manifest that --resume can compare with.
  writeManifest(dir, now);

  ProgressReporter reporter(std::cerr, ::isatty(STDERR_FILENO) == 1);
  if (!req.quiet) batch.progress = [&](const BatchProgress& p) { reporter.update(p); };
  BatchResult result;
  {
    const StopSignals signals;
    batch.stop = &g_stop;
    result = runBatch(scenes, options, *protocol, log, batch);
  }
  reporter.finish();

  manifest.extra["complete"] = !result.interrupted;
  std::vector<RunRecord> all = readRunLog(log.path()).records;
  sortRecords(all, algorithmOrder(options));
  writeOutputs(dir, all, manifest);
  int ok = 0;
  for (const RunRecord& r : result.records) ok += r.success ? 1 : 0;
  std::cerr << dir << ": " << result.records.size() << " runs, " << ok << " successful";
  if (batch.shard.count > 1) std::cerr << " (shard " << batch.shard.toString() << ")";
  std::cerr << "\n";
  if (result.interrupted) {
    std::cerr << "interrupted: " << result.cases_done << " of " << result.cases_total
              << " cases recorded; continue with the same command and --resume\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

namespace {

const CommandRegistrar kRegistrar(
    "run", "Run the paper's algorithms on every seed of the scenes (runs.jsonl, summary)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RunArgs>();
      sub.add_option("scenes", a->scenes, "scene YAML files")->required();
      sub.add_option("--config", a->config, "runner options (e.g. configs/book.yaml)");
      sub.add_option("--out", a->out, "run directory (default out/<UTC timestamp>)");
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
