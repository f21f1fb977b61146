// A batch: every algorithm of the options on every case (scene, seed, alpha) of the scenes
// (on a drill scene, every weighting of the drill's start cost).
// The unit of work is a case with all of its algorithms (best_of is made from the pregrasp
// and startset records of the same case): runCase() runs one, and runBatch() hands cases to
// `jobs` worker threads, appending each record to the run log as soon as it is finished. A
// failed run is recorded with its status and the batch goes on. Runs whose key is already in
// the log are not repeated (resume). Records do not depend on the number of jobs, the order
// in which cases finish or the shard (lib/records/README.md "Runner").
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiment/algorithms.h"
#include "records/run_log.h"

namespace pgb::bench {

/// Key of a case: 16 hex digits of stableHash over "pgb-case-key-v1", scene, seed, protocol
/// and alpha (joined as in runKey()). Independent of the algorithms, so that every run of a
/// case falls into the same shard.
std::string caseKey(const std::string& scene, int seed, Protocol protocol, double alpha);

/// Shard `index` of `count` (index counted from 0): the cases whose caseKey, read as a
/// 64-bit number, is index modulo count.
struct Shard {
  int index = 0;
  int count = 1;
  bool contains(const std::string& case_key) const;
  /// "I/N", I counted from 0.
  std::string toString() const;
};
/// Parses "I/N" (0 <= I < N); nullopt when malformed.
std::optional<Shard> parseShard(const std::string& text);

/// The algorithm order of the canonical record order: options.algorithms (the book scenes'),
/// then drillAlgorithms(options) (the drill scenes', one per weighting).
std::vector<std::string> algorithmOrder(const RunnerOptions& options);

/// alpha of a case's records: options.alpha for a book scene, 0.5 (not used) for a drill one.
double caseAlpha(const SceneSetup& setup, const RunnerOptions& options);

/// The drill scenes run with the single and equal_iterations protocols only (time matching
/// and the alpha sweep are defined by the book's algorithms); InputError naming the scene
/// file otherwise.
void requireProtocolFits(const std::vector<SceneSetup*>& scenes, Protocol protocol);

/// The key a book record of the batch is logged under (lib/records/README.md "Run key"):
/// runKey() of newRecord()'s fields with the scene's content hash (Scene::contentHash()).
/// newRecord()'s own key, without it, seeds the run's draws, so that an edit of the scene file
/// that leaves the scene as it was (a comment) changes the key but no draw.
std::string recordKey(const SceneSetup& setup, int seed, const std::string& algorithm,
                      Protocol protocol, const RunnerOptions& options);

/// A record of a case, and whether it was run now (false: taken from the log).
struct CaseRun {
  RunRecord record;
  bool fresh = true;
};

/// Runs every algorithm of `options` (options.alpha is the case's alpha) on seed `seed` of
/// the scene, in the order of options.algorithms; on a drill scene, Reconfiguration CHOMP
/// with the drill's start cost once per weighting of options.drill (experiment/drill.h). Records
/// whose key is in `done` are taken from there instead of being run (best_of's parts too, when
/// best_of is missing). Each fresh record of an asked-for algorithm is passed to `on_finished` as
/// soon as it is made (from the calling thread). Never throws for a failed run.
std::vector<CaseRun> runCase(SceneSetup& setup, int seed, const RunnerOptions& options,
                             Protocol protocol, const std::map<std::string, RunRecord>& done,
                             const std::function<void(const CaseRun&)>& on_finished = {});

/// The keys runCase() would produce for a case (the asked-for algorithms).
std::vector<std::string> caseRunKeys(const SceneSetup& setup, int seed,
                                     const RunnerOptions& options, Protocol protocol);

/// Counts passed to BatchOptions::progress after each record.
struct BatchProgress {
  int runs_total = 0;               ///< runs of the batch (this shard)
  int runs_done = 0;                ///< finished, including those found in the log
  int runs_resumed = 0;             ///< of runs_done, found in the log
  int successes = 0;                ///< of runs_done, successful
  double elapsed_s = 0;             ///< since the batch started
  const RunRecord* last = nullptr;  ///< the record just finished
};

struct BatchOptions {
  /// Worker threads, >= 1.
  int jobs = 1;
  Shard shard;
  /// Weightings to run (each a full batch; alpha_sweep); empty = {options.alpha}.
  std::vector<double> alphas;
  /// When set and true, no new case is started; cases in flight finish and are recorded.
  const std::atomic<bool>* stop = nullptr;
  /// Called after each record, serialised (never from two threads at once).
  std::function<void(const BatchProgress&)> progress;
  /// Free each scene's computed parts once its last case has run (SceneSetup::
  /// releaseComputed), so that a batch holds a few scenes' lattices at a time, not all of them.
  /// For callers that do not use the scenes after the batch.
  bool release_scenes = false;
};

/// A case of the batch and the keys of its runs (the manifest's `expected_cases`).
struct ExpectedCase {
  std::string scene;
  int seed = 0;
  double alpha = 0.0;
  std::vector<std::string> keys;
};
nlohmann::json toJson(const ExpectedCase& c);

struct BatchResult {
  /// Records of the batch (run now or found in the log), in the canonical order
  /// (sortRecords() with options.algorithms).
  std::vector<RunRecord> records;
  /// Every case of the batch (this shard) with its run keys, in the order alpha, scene, seed.
  std::vector<ExpectedCase> expected_cases;
  int batch_runs = 0;   ///< runs of the whole batch, every shard
  int cases_total = 0;  ///< cases of this shard
  int cases_done = 0;   ///< cases whose every run is recorded
  bool interrupted = false;
};

/// The cases of a batch (this shard) with their run keys, and the runs of every shard: what
/// runBatch() will run, known before it starts (the manifest written before the first run).
struct BatchPlan {
  std::vector<ExpectedCase> expected_cases;
  int batch_runs = 0;
};
BatchPlan planBatch(const std::vector<SceneSetup*>& scenes, const RunnerOptions& options,
                    Protocol protocol, const BatchOptions& batch);

/// Runs the batch (module comment).
BatchResult runBatch(const std::vector<SceneSetup*>& scenes, const RunnerOptions& options,
                     Protocol protocol, RunLog& log, const BatchOptions& batch);

/// One job, every case, options.alpha; returns the records in the canonical order.
std::vector<RunRecord> runBatch(const std::vector<SceneSetup*>& scenes,
                                const RunnerOptions& options, Protocol protocol, RunLog& log);

/// The progress line of a record.
std::string progressLine(const RunRecord& r);

/// Sorts records into the canonical order: protocol, alpha, scene (by name), seed, then the
/// algorithm in the order of `algorithms` (others after them, by name), then key. runs.csv,
/// summary.json and merged runs.jsonl are written in this order, so they do not depend on
/// the order in which runs finished.
void sortRecords(std::vector<RunRecord>& records, const std::vector<std::string>& algorithms);

}  // namespace pgb::bench
