#include "batch/execute.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "analysis/outputs.h"
#include "batch/progress.h"
#include "core/error.h"
#include "core/version.h"
#include "records/json_input.h"
#include "records/run_dir.h"
#include "records/run_log.h"

namespace pgb::bench {

namespace {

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

// The run directory's lock, taken before anything is read; a directory made only to hold it
// is removed again (when empty) unless keep() was called.
class LockedDir {
 public:
  explicit LockedDir(const std::string& dir) : dir_(dir), existed_(std::filesystem::exists(dir)) {
    createOutputDir(dir, "--out");
    lock_.emplace(dir);
  }
  ~LockedDir() {
    if (kept_ || existed_) return;
    lock_.reset();
    std::error_code ec;
    std::filesystem::remove(dir_, ec);  // only when empty
  }
  LockedDir(const LockedDir&) = delete;
  LockedDir& operator=(const LockedDir&) = delete;
  void keep() { kept_ = true; }

 private:
  std::string dir_;
  bool existed_;
  bool kept_ = false;
  std::optional<DirLock> lock_;
};

struct LoadedScenes {
  std::vector<std::unique_ptr<SceneSetup>> setups;
  std::vector<SceneSetup*> scenes;
};

// The scenes' contexts (robot, distance fields, goal, constraint surface) and seeds, built
// on up to `jobs` threads, each scene's on its own (they share nothing, and each draws from
// generators of its own). The error reported is the first file's in the order given, as
// when they are read one after another.
LoadedScenes loadScenes(const std::vector<std::string>& files, const RunnerOptions& options,
                        int jobs) {
  LoadedScenes out;
  out.setups.resize(files.size());
  std::vector<std::exception_ptr> errors(files.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      try {
        out.setups[i] =
            namingFile(files[i], [&] { return std::make_unique<SceneSetup>(files[i], options); });
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  const std::size_t threads = std::min<std::size_t>(std::max(1, jobs), files.size());
  for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(worker);
  worker();
  for (std::thread& t : helpers) t.join();
  std::set<std::string> names;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    out.scenes.push_back(out.setups[i].get());
    const std::string& name = out.scenes.back()->context().scene().name;
    if (!names.insert(name).second)
      throw InputError(SourceLocation{files[i], 0, 0, ""}, "scene '" + name + "' is given twice");
  }
  return out;
}

ManifestInput manifestOf(const BatchRequest& req, const std::vector<SceneSetup*>& scenes,
                         const BatchPlan& plan, const BatchOptions& batch) {
  const RunnerOptions& options = req.options;
  ManifestInput manifest;
  manifest.command_line = req.argv;
  manifest.config = toJson(options);
  manifest.config["protocol"] = toString(req.protocol);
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
  return manifest;
}

// A directory that holds runs is resumed only with --resume and the same inputs (and build,
// unless allowed); the builds that wrote its runs before stay listed in the manifest `now`.
void checkResume(const BatchRequest& req, ManifestInput& manifest, nlohmann::json& now) {
  const std::string& dir = req.dir;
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
  nlohmann::json earlier = old.contains("earlier_builds") && old["earlier_builds"].is_array()
                               ? old["earlier_builds"]
                               : nlohmann::json::array();
  if (buildDiffers(old, now)) {
    std::cerr << "warning: " << dir << " holds runs of build " << old.value("tool_version", "?")
              << " (" << old.value("git_sha", "?") << "); continuing with " << toolVersion() << " ("
              << gitSha() << ") as --allow-version-change asks\n";
    earlier.push_back({{"tool_version", old.value("tool_version", "")},
                       {"git_sha", old.value("git_sha", "")},
                       {"date", old.value("date", "")}});
  }
  if (!earlier.empty()) {
    manifest.extra["earlier_builds"] = earlier;
    now = makeManifest(manifest);
  }
}

// A resumed directory holds only this batch's runs: one summary never mixes two batches (a
// record appended from another directory would be counted in it).
void requireOnlyExpectedRuns(const std::string& dir, const BatchPlan& plan) {
  std::set<std::string> keys;
  for (const ExpectedCase& c : plan.expected_cases) keys.insert(c.keys.begin(), c.keys.end());
  const std::string path = (std::filesystem::path(dir) / "runs.jsonl").string();
  const RunLogContents log = readRunLog(path);
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const RunRecord& r = log.records[i];
    if (keys.count(r.key) != 0) continue;
    throw InputError(SourceLocation{path, log.lines[i], 0, ""},
                     "expected a run of this batch (the manifest's expected_cases), got key " +
                         r.key + " (" + r.scene + " seed " + std::to_string(r.seed) + ", " +
                         r.algorithm + ", " + toString(r.protocol) + ", alpha " +
                         formatNumber(r.alpha) + "): a run of another batch");
  }
}

// Runs the batch into the directory's log and writes the outputs; the exit code.
int runAndWrite(const BatchRequest& req, const std::vector<SceneSetup*>& scenes,
                BatchOptions& batch, ManifestInput& manifest, const nlohmann::json& now) {
  const std::string& dir = req.dir;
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
    result = runBatch(scenes, req.options, req.protocol, log, batch);
  }
  reporter.finish();

  manifest.extra["complete"] = !result.interrupted;
  int ok = 0;
  for (const RunRecord& r : result.records) ok += r.success ? 1 : 0;
  const std::size_t runs = result.records.size();
  // The outputs are made from the log, which holds these records too (and those of earlier
  // invocations): not both copies at once, which was the batch's peak of memory.
  std::vector<RunRecord>().swap(result.records);
  std::vector<RunRecord> all = readRunLog(log.path()).records;
  sortRecords(all, algorithmOrder(req.options));
  writeOutputs(dir, all, manifest);
  std::cerr << dir << ": " << runs << " runs, " << ok << " successful";
  if (batch.shard.count > 1) std::cerr << " (shard " << batch.shard.toString() << ")";
  std::cerr << "\n";
  if (result.interrupted) {
    std::cerr << "interrupted: " << result.cases_done << " of " << result.cases_total
              << " cases recorded; continue with the same command and --resume\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

bool hasRuns(const std::string& dir) {
  const auto path = std::filesystem::path(dir) / "runs.jsonl";
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > 0;
}

int executeBatch(const BatchRequest& req) {
  req.options.validate();
  BatchOptions batch;
  batch.jobs = req.jobs;
  batch.shard = req.shard;
  batch.release_scenes = true;  // the scenes are not used after the batch
  if (req.sweep_alphas) batch.alphas = req.options.alphas;
  requireOutputDir(req.dir, "--out");
  {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::path(req.dir) / "sweep.json", ec))
      throw InputError(req.dir +
                       ": --out: expected a run directory, got a sweep directory (it "
                       "holds sweep.json): choose another --out");
  }

  // One process per directory, and a second one is told so before it spends time on the
  // scenes: the lock comes first. Everything else is read before anything is written.
  LockedDir locked(req.dir);
  const LoadedScenes loaded = loadScenes(req.scenes, req.options, req.jobs);
  requireProtocolFits(loaded.scenes, req.protocol);
  const BatchPlan plan = planBatch(loaded.scenes, req.options, req.protocol, batch);
  ManifestInput manifest = manifestOf(req, loaded.scenes, plan, batch);
  nlohmann::json now = makeManifest(manifest);

  // What the directory holds is checked under the lock.
  locked.keep();
  if (hasRuns(req.dir)) {
    checkResume(req, manifest, now);
    requireOnlyExpectedRuns(req.dir, plan);
  }
  return runAndWrite(req, loaded.scenes, batch, manifest, now);
}

}  // namespace pgb::bench
