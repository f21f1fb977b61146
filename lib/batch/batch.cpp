#include "batch/batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

#include "core/error.h"
#include "core/rng.h"
#include "experiment/drill.h"

namespace pgb::bench {

namespace {

using Clock = std::chrono::steady_clock;

// SplitMix64's finaliser: FNV-1a's low bits alone would give uneven shards.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::string caseKey(const std::string& scene, int seed, Protocol protocol, double alpha) {
  const char sep = '\x1f';
  std::string text = "pgb-case-key-v1";
  for (const std::string& part : {scene, std::to_string(seed), std::string(toString(protocol)),
                                  nlohmann::json(alpha + 0.0).dump()}) {
    text += sep;
    text += part;
  }
  return hex64(stableHash(text));
}

bool Shard::contains(const std::string& case_key) const {
  if (count <= 1) return true;
  const std::uint64_t h = std::stoull(case_key, nullptr, 16);
  return mix(h) % static_cast<std::uint64_t>(count) == static_cast<std::uint64_t>(index);
}

std::string Shard::toString() const { return std::to_string(index) + "/" + std::to_string(count); }

std::optional<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return std::nullopt;
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 6 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  if (!digits(a) || !digits(b)) return std::nullopt;
  Shard s;
  s.index = std::stoi(a);
  s.count = std::stoi(b);
  if (s.count < 1 || s.index >= s.count) return std::nullopt;
  return s;
}

std::string progressLine(const RunRecord& r) {
  std::ostringstream s;
  s << r.scene << " seed " << r.seed << " " << r.algorithm << ": " << toString(r.status)
    << ", cost " << r.cost.total << ", " << r.time_s << " s";
  if (!r.success && !r.message.empty()) s << " (" << r.message << ")";
  return s.str();
}

void sortRecords(std::vector<RunRecord>& records, const std::vector<std::string>& algorithms) {
  const auto rank = [&](const std::string& a) {
    const auto it = std::find(algorithms.begin(), algorithms.end(), a);
    return static_cast<std::size_t>(it - algorithms.begin());
  };
  std::stable_sort(records.begin(), records.end(), [&](const RunRecord& a, const RunRecord& b) {
    const int pa = static_cast<int>(a.protocol), pb = static_cast<int>(b.protocol);
    const std::size_t ra = rank(a.algorithm), rb = rank(b.algorithm);
    return std::tie(pa, a.alpha, a.scene, a.seed, ra, a.algorithm, a.key) <
           std::tie(pb, b.alpha, b.scene, b.seed, rb, b.algorithm, b.key);
  });
}

std::vector<std::string> algorithmOrder(const RunnerOptions& options) {
  std::vector<std::string> order = options.algorithms;
  for (const std::string& a : drillAlgorithms(options)) order.push_back(a);
  return order;
}

bool isDrill(const SceneSetup& setup) { return setup.context().scene().task == TaskType::Drill; }

double caseAlpha(const SceneSetup& setup, const RunnerOptions& options) {
  return isDrill(setup) ? kDrillRecordAlpha : options.alpha;
}

void requireProtocolFits(const std::vector<SceneSetup*>& scenes, Protocol protocol) {
  if (protocol == Protocol::Single || protocol == Protocol::EqualIterations) return;
  for (const SceneSetup* s : scenes)
    if (isDrill(*s))
      throw InputError(SourceLocation{s->sceneFile(), 0, 0, "task"},
                       std::string("protocol ") + toString(protocol) +
                           " is defined for book scenes; run drill scenes with single or "
                           "equal_iterations");
}

std::string recordKey(const SceneSetup& setup, int seed, const std::string& algorithm,
                      Protocol protocol, const RunnerOptions& options) {
  const RunRecord base = newRecord(setup, seed, algorithm, protocol, options);
  return runKey(base.scene, seed, algorithm, protocol, base.alpha, configHash(base.options),
                setup.context().scene().contentHash());
}

namespace {

RunRecord keyed(RunRecord r, const std::string& key) {
  r.key = key;
  return r;
}

// The run of `key`: the log's record when it has one, else run() (and on_finished called).
template <typename Run>
CaseRun fromLogOr(const std::map<std::string, RunRecord>& done, const std::string& key, Run run,
                  const std::function<void(const CaseRun&)>& on_finished) {
  CaseRun c;
  const auto found = done.find(key);
  if (found != done.end()) {
    c.record = found->second;
    c.fresh = false;
  } else {
    c.record = run();
    if (on_finished) on_finished(c);
  }
  return c;
}

// Every weighting of options.drill, independently (no best_of, no time matching).
std::vector<CaseRun> runDrillCase(SceneSetup& setup, int seed, const RunnerOptions& options,
                                  Protocol protocol, const std::map<std::string, RunRecord>& done,
                                  const std::function<void(const CaseRun&)>& on_finished) {
  std::vector<CaseRun> out;
  for (const DrillWeights& w : options.drill.weights())
    out.push_back(fromLogOr(
        done, newDrillRecord(setup, seed, w, options, protocol).key,
        [&] { return runDrill(setup, seed, w, options, protocol).record; }, on_finished));
  return out;
}

bool asked(const RunnerOptions& options, const std::string& a) {
  return std::find(options.algorithms.begin(), options.algorithms.end(), a) !=
         options.algorithms.end();
}

// H1: the first run of every algorithm the case needs, then restarts of each until the slowest
// first run's time has passed. The budget needs every first run, so a case found only partly in
// the log is run again whole (only its missing records are new).
std::vector<CaseRun> runTimeMatchedCase(SceneSetup& setup, int seed, const RunnerOptions& options,
                                        const std::map<std::string, RunRecord>& done,
                                        const std::function<void(const CaseRun&)>& on_finished) {
  const Protocol protocol = Protocol::TimeMatched;
  const std::string best_of = toString(Algorithm::BestOf);
  const std::string pregrasp = toString(Algorithm::PregraspChomp);
  const std::string startset = toString(Algorithm::StartsetChomp);
  std::vector<std::string> base;
  for (const std::string& a : options.algorithms)
    if (a != best_of) base.push_back(a);
  if (asked(options, best_of))
    for (const std::string& a : {pregrasp, startset})
      if (std::find(base.begin(), base.end(), a) == base.end()) base.push_back(a);
  bool all_done = true;
  for (const std::string& a : options.algorithms)
    all_done = all_done && done.count(recordKey(setup, seed, a, protocol, options)) > 0;
  std::map<std::string, RunRecord> tm;
  if (!all_done) {
    std::map<std::string, RunRecord> first;
    double budget = 0.0;
    for (const std::string& a : base) {
      first[a] = runAlgorithm(setup, seed, a, protocol, options);
      budget = std::max(budget, first[a].time_s);
    }
    // The restarts draw from the first runs' keys (newRecord's); the records get theirs.
    for (const std::string& a : base)
      tm[a] = keyed(runTimeMatched(setup, seed, a, options, first[a], budget),
                    recordKey(setup, seed, a, protocol, options));
    if (asked(options, best_of))
      tm[best_of] = keyed(bestOf(setup, seed, protocol, options, tm[pregrasp], tm[startset]),
                          recordKey(setup, seed, best_of, protocol, options));
  }
  std::vector<CaseRun> out;
  for (const std::string& a : options.algorithms)
    out.push_back(fromLogOr(
        done, recordKey(setup, seed, a, protocol, options), [&] { return tm.at(a); }, on_finished));
  return out;
}

// Each algorithm once; best_of from Pre-Grasp's and Start-Set's runs, which are passed on only
// when they were asked for.
std::vector<CaseRun> runEachAlgorithm(SceneSetup& setup, int seed, const RunnerOptions& options,
                                      Protocol protocol,
                                      const std::map<std::string, RunRecord>& done,
                                      const std::function<void(const CaseRun&)>& on_finished) {
  std::map<std::string, CaseRun> of_case;
  std::vector<CaseRun> out;
  std::function<const CaseRun&(const std::string&)> get =
      [&](const std::string& algorithm) -> const CaseRun& {
    auto it = of_case.find(algorithm);
    if (it != of_case.end()) return it->second;
    const std::string key = recordKey(setup, seed, algorithm, protocol, options);
    const bool want = asked(options, algorithm);
    CaseRun c = fromLogOr(
        done, key,
        [&] {
          if (algorithmFromName(algorithm) != Algorithm::BestOf)
            return keyed(runAlgorithm(setup, seed, algorithm, protocol, options), key);
          const RunRecord& pregrasp = get(toString(Algorithm::PregraspChomp)).record;
          const RunRecord& startset = get(toString(Algorithm::StartsetChomp)).record;
          return keyed(bestOf(setup, seed, protocol, options, pregrasp, startset), key);
        },
        want ? on_finished : std::function<void(const CaseRun&)>());
    if (want) out.push_back(c);
    return of_case.emplace(algorithm, std::move(c)).first->second;
  };
  for (const std::string& a : options.algorithms) get(a);
  return out;
}

}  // namespace

std::vector<CaseRun> runCase(SceneSetup& setup, int seed, const RunnerOptions& options,
                             Protocol protocol, const std::map<std::string, RunRecord>& done,
                             const std::function<void(const CaseRun&)>& on_finished) {
  if (isDrill(setup)) return runDrillCase(setup, seed, options, protocol, done, on_finished);
  if (protocol == Protocol::TimeMatched)
    return runTimeMatchedCase(setup, seed, options, done, on_finished);
  return runEachAlgorithm(setup, seed, options, protocol, done, on_finished);
}

nlohmann::json toJson(const ExpectedCase& c) {
  return {{"scene", c.scene}, {"seed", c.seed}, {"alpha", c.alpha}, {"keys", c.keys}};
}

std::vector<std::string> caseRunKeys(const SceneSetup& setup, int seed,
                                     const RunnerOptions& options, Protocol protocol) {
  std::vector<std::string> keys;
  if (isDrill(setup)) {
    for (const DrillWeights& w : options.drill.weights())
      keys.push_back(newDrillRecord(setup, seed, w, options, protocol).key);
    return keys;
  }
  for (const std::string& a : options.algorithms)
    keys.push_back(recordKey(setup, seed, a, protocol, options));
  return keys;
}

namespace {

// The options of each alpha of the batch.
std::vector<RunnerOptions> optionsPerAlpha(const RunnerOptions& options,
                                           const BatchOptions& batch) {
  std::vector<RunnerOptions> per_alpha;
  for (double alpha : batch.alphas.empty() ? std::vector<double>{options.alpha} : batch.alphas) {
    per_alpha.push_back(options);
    per_alpha.back().alpha = alpha;
  }
  return per_alpha;
}

// Calls fn(setup, seed, options, keys) for every case of the shard, in the order scene, seed
// within each alpha; counts the runs of every shard in *batch_runs.
template <typename F>
void forEachCase(const std::vector<SceneSetup*>& scenes,
                 const std::vector<RunnerOptions>& per_alpha, Protocol protocol, const Shard& shard,
                 int* batch_runs, F fn) {
  for (const RunnerOptions& o : per_alpha) {
    for (SceneSetup* setup : scenes) {
      const double alpha = caseAlpha(*setup, o);
      for (int seed = 0; seed < static_cast<int>(setup->seeds().seeds.size()); ++seed) {
        std::vector<std::string> keys = caseRunKeys(*setup, seed, o, protocol);
        *batch_runs += static_cast<int>(keys.size());
        if (!shard.contains(caseKey(setup->context().scene().name, seed, protocol, alpha)))
          continue;
        fn(*setup, seed, o,
           ExpectedCase{setup->context().scene().name, seed, alpha, std::move(keys)});
      }
    }
  }
}

}  // namespace

BatchPlan planBatch(const std::vector<SceneSetup*>& scenes, const RunnerOptions& options,
                    Protocol protocol, const BatchOptions& batch) {
  BatchPlan plan;
  forEachCase(scenes, optionsPerAlpha(options, batch), protocol, batch.shard, &plan.batch_runs,
              [&](SceneSetup&, int, const RunnerOptions&, ExpectedCase c) {
                plan.expected_cases.push_back(std::move(c));
              });
  return plan;
}

namespace {

struct Case {
  SceneSetup* setup;
  int seed;
  const RunnerOptions* options;
};

// Runs run_case(i) for every case i on `jobs` threads, each taking the next case until none is
// left or *stop is set; finished[i] says whether case i ran. The first exception (a failed
// append: disk full, ...) stops every worker and is rethrown after they are joined.
void runOnThreads(std::size_t cases, int jobs, const std::atomic<bool>* stop,
                  const std::function<void(std::size_t)>& run_case, std::vector<char>& finished) {
  finished.assign(cases, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    try {
      for (;;) {
        if (failed.load() || (stop && stop->load())) return;
        const std::size_t i = next.fetch_add(1);
        if (i >= cases) return;
        run_case(i);
        finished[i] = 1;
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  if (error) std::rethrow_exception(error);
}

// The order in which the workers take the cases: the scenes (each a run of consecutive cases
// of the canonical order) in windows of `jobs`, the cases of a window's scenes taken in turn,
// so that while one worker builds a scene's lattice and surface the others run (or build)
// another scene's instead of waiting for it, and only a window's scenes are held at a time
// (BatchOptions::release_scenes). Records do not depend on the order.
std::vector<std::size_t> executionOrder(const std::vector<Case>& cases, int jobs) {
  std::vector<std::vector<std::size_t>> runs;  // consecutive cases of one scene
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (runs.empty() || cases[runs.back().front()].setup != cases[i].setup) runs.emplace_back();
    runs.back().push_back(i);
  }
  std::vector<std::size_t> order;
  order.reserve(cases.size());
  for (std::size_t w = 0; w < runs.size(); w += static_cast<std::size_t>(jobs)) {
    const std::size_t end = std::min(runs.size(), w + static_cast<std::size_t>(jobs));
    for (std::size_t k = 0, left = 1; left > 0; ++k) {
      left = 0;
      for (std::size_t r = w; r < end; ++r) {
        if (k < runs[r].size()) order.push_back(runs[r][k]);
        left += k + 1 < runs[r].size() ? 1 : 0;
      }
    }
  }
  return order;
}

}  // namespace

BatchResult runBatch(const std::vector<SceneSetup*>& scenes, const RunnerOptions& options,
                     Protocol protocol, RunLog& log, const BatchOptions& batch) {
  requireProtocolFits(scenes, protocol);
  const auto t0 = Clock::now();
  std::map<std::string, RunRecord> done;
  for (const RunRecord& r : log.existing().records) done.emplace(r.key, r);

  // The cases of this shard, in the order scene, seed within each alpha.
  const std::vector<RunnerOptions> per_alpha = optionsPerAlpha(options, batch);
  std::vector<Case> cases;
  BatchResult result;
  int runs_total = 0;
  forEachCase(scenes, per_alpha, protocol, batch.shard, &result.batch_runs,
              [&](SceneSetup& setup, int seed, const RunnerOptions& o, ExpectedCase c) {
                cases.push_back({&setup, seed, &o});
                runs_total += static_cast<int>(c.keys.size());
                result.expected_cases.push_back(std::move(c));
              });
  result.cases_total = static_cast<int>(cases.size());

  std::mutex progress_mutex;
  BatchProgress progress;
  progress.runs_total = runs_total;
  const auto report = [&](const CaseRun& c) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    ++progress.runs_done;
    progress.runs_resumed += c.fresh ? 0 : 1;
    progress.successes += c.record.success ? 1 : 0;
    progress.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.last = &c.record;
    if (batch.progress) batch.progress(progress);
  };

  std::map<SceneSetup*, std::atomic<int>> cases_left;  // per scene, for release_scenes
  for (const Case& c : cases) ++cases_left[c.setup];
  std::vector<std::vector<CaseRun>> runs(cases.size());
  const auto run_case = [&](std::size_t i) {
    const Case& c = cases[i];
    runs[i] = runCase(*c.setup, c.seed, *c.options, protocol, done, [&](const CaseRun& run) {
      log.append(run.record);
      report(run);
    });
    for (const CaseRun& run : runs[i])
      if (!run.fresh) report(run);
    // The scene's last case: no other thread uses its parts any more.
    if (batch.release_scenes && --cases_left.at(c.setup) == 0) c.setup->releaseComputed();
  };
  // The first case of a scene may build the per-robot reach map while the other workers
  // wait for it: let it use their threads.
  for (SceneSetup* s : scenes) s->setPrecomputeThreads(batch.jobs);
  const int jobs = std::max(1, std::min<int>(batch.jobs, static_cast<int>(cases.size())));
  const std::vector<std::size_t> order = executionOrder(cases, jobs);
  std::vector<char> started_finished, finished(cases.size(), 0);
  runOnThreads(
      cases.size(), jobs, batch.stop, [&](std::size_t k) { run_case(order[k]); }, started_finished);
  for (std::size_t k = 0; k < order.size(); ++k) finished[order[k]] = started_finished[k];

  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!finished[i]) continue;
    ++result.cases_done;
    for (CaseRun& run : runs[i]) result.records.push_back(std::move(run.record));
  }
  result.interrupted = result.cases_done < result.cases_total;
  sortRecords(result.records, algorithmOrder(options));
  return result;
}

std::vector<RunRecord> runBatch(const std::vector<SceneSetup*>& scenes,
                                const RunnerOptions& options, Protocol protocol, RunLog& log) {
  return runBatch(scenes, options, protocol, log, BatchOptions{}).records;
}

}  // namespace pgb::bench
