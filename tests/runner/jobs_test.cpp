// Parallel and sharded batches: records do not depend on the number of jobs or on sharding,
// SceneSetup's lazy parts are computed once when threads race for them, a stop request lets
// the cases in flight finish, a run time limit gives timeout records without stopping the
// batch, and the progress reporter's output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "batch/batch.h"
#include "batch/merge.h"
#include "batch/progress.h"

namespace pgb::bench {
namespace {

const std::string kScenes = std::string(PGB_SOURCE_DIR) + "/scenes/";

RunnerOptions smallOptions() {
  RunnerOptions o;
  o.max_seeds = 2;
  o.chomp.n_points = 31;
  o.chomp.max_iterations = 20;
  return o;
}

std::string tempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("pgb_jobs_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}

// book_01 and book_02, two seeds each: four cases, sixteen runs.
struct Scenes {
  std::vector<std::unique_ptr<SceneSetup>> owned;
  std::vector<SceneSetup*> ptrs;
  explicit Scenes(const RunnerOptions& o) {
    for (const char* name : {"book_01", "book_02"}) {
      owned.push_back(std::make_unique<SceneSetup>(kScenes + name + ".yaml", o));
      ptrs.push_back(owned.back().get());
    }
  }
};

BatchResult runWith(int jobs, const std::string& dir, const RunnerOptions& o = smallOptions(),
                    Shard shard = {}) {
  Scenes scenes(o);  // fresh: nothing computed before the threads start
  RunLog log(dir);
  BatchOptions b;
  b.jobs = jobs;
  b.shard = shard;
  return runBatch(scenes.ptrs, o, Protocol::Single, log, b);
}

const BatchResult& oneJob() {
  static const BatchResult r = runWith(1, tempDir("one"));
  return r;
}

// release_scenes frees each scene's lattice, planner, surface and distance fields after its
// last case: the records are those of a batch that keeps them, and the freed parts are not
// handed out afterwards.
TEST(Jobs, ReleasedScenesGiveTheSameRecordsAndRefuseLaterUse) {
  const BatchResult& kept = oneJob();
  const RunnerOptions o = smallOptions();
  Scenes scenes(o);
  RunLog log(tempDir("released"));
  BatchOptions b;
  b.jobs = 2;
  b.release_scenes = true;
  const BatchResult released = runBatch(scenes.ptrs, o, Protocol::Single, log, b);
  ASSERT_EQ(released.records.size(), kept.records.size());
  for (size_t i = 0; i < kept.records.size(); ++i)
    EXPECT_EQ(withoutTimings(released.records[i]), withoutTimings(kept.records[i]))
        << kept.records[i].key;
  for (SceneSetup* s : scenes.ptrs) {
    EXPECT_THROW(s->reconfiguration(), std::logic_error);
    EXPECT_THROW(s->surface(), std::logic_error);
    EXPECT_THROW(s->context().sdf(), std::logic_error);
    EXPECT_FALSE(s->seeds().seeds.empty());  // the seeds and the rest of the context stay
    EXPECT_EQ(s->context().scene().task, TaskType::Book);
  }
}

TEST(Jobs, TwoJobsGiveTheRecordsOfOneFieldByField) {
  const BatchResult& one = oneJob();
  const std::string dir = tempDir("two");
  const BatchResult two = runWith(2, dir);
  ASSERT_EQ(one.records.size(), 16u);
  ASSERT_EQ(two.records.size(), one.records.size());
  EXPECT_FALSE(two.interrupted);
  EXPECT_EQ(two.cases_done, 4);
  for (size_t i = 0; i < one.records.size(); ++i) {
    const RunRecord& a = one.records[i];
    const RunRecord& b = two.records[i];
    SCOPED_TRACE(a.scene + " seed " + std::to_string(a.seed) + " " + a.algorithm);
    // The canonical order is the same, and so is every field but the timings.
    EXPECT_EQ(a.key, b.key);
    const nlohmann::json ja = withoutTimings(a), jb = withoutTimings(b);
    for (const auto& item : ja.items()) EXPECT_EQ(item.value(), jb[item.key()]) << item.key();
    EXPECT_EQ(ja.size(), jb.size());
  }
  // runs.jsonl holds the same records, whatever the order of its lines.
  std::map<std::string, nlohmann::json> logged;
  for (const RunRecord& r : readRunLog(dir + "/runs.jsonl").records)
    logged[r.key] = withoutTimings(r);
  ASSERT_EQ(logged.size(), one.records.size());
  for (const RunRecord& r : one.records) EXPECT_EQ(logged[r.key], withoutTimings(r)) << r.key;
}

TEST(Jobs, TheCanonicalOrderIsSceneSeedAlgorithm) {
  const auto& rs = oneJob().records;
  const auto& algs = smallOptions().algorithms;
  for (size_t i = 0; i < rs.size(); ++i) {
    EXPECT_EQ(rs[i].scene, i < 8 ? "book_01" : "book_02");
    EXPECT_EQ(rs[i].seed, static_cast<int>(i / 4) % 2);
    EXPECT_EQ(rs[i].algorithm, algs[i % 4]);
  }
  std::vector<RunRecord> shuffled(rs.rbegin(), rs.rend());
  sortRecords(shuffled, algs);
  for (size_t i = 0; i < rs.size(); ++i) EXPECT_EQ(shuffled[i].key, rs[i].key);
}

TEST(Jobs, ShardsPartitionTheCasesAndTogetherGiveTheBatch) {
  std::map<std::string, nlohmann::json> all;
  std::set<std::pair<std::string, int>> seen_cases;
  for (int i = 0; i < 3; ++i) {
    const BatchResult part =
        runWith(2, tempDir("shard" + std::to_string(i)), smallOptions(), Shard{i, 3});
    for (const ExpectedCase& c : part.expected_cases) {
      // Every case in exactly one shard, with all of its algorithms.
      EXPECT_TRUE(seen_cases.insert({c.scene, c.seed}).second) << c.scene << " " << c.seed;
      EXPECT_EQ(c.keys.size(), 4u);
    }
    for (const RunRecord& r : part.records) {
      EXPECT_TRUE(all.emplace(r.key, withoutTimings(r)).second) << r.key;
      EXPECT_TRUE(Shard({i, 3}).contains(caseKey(r.scene, r.seed, r.protocol, r.alpha)));
    }
  }
  EXPECT_EQ(seen_cases.size(), 4u);
  ASSERT_EQ(all.size(), oneJob().records.size());
  for (const RunRecord& r : oneJob().records) EXPECT_EQ(all[r.key], withoutTimings(r));
}

TEST(Jobs, ShardSpecsParse) {
  const auto s = parseShard("2/5");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 5);
  EXPECT_EQ(s->toString(), "2/5");
  for (const char* bad : {"5/5", "1/0", "-1/3", "1", "/3", "1/", "a/3", "1/3x", ""})
    EXPECT_FALSE(parseShard(bad)) << bad;
  // Over many cases the shards are about equal.
  std::vector<int> n(4, 0);
  for (int seed = 0; seed < 4000; ++seed)
    for (int i = 0; i < 4; ++i)
      n[i] += Shard{i, 4}.contains(caseKey("book_01", seed, Protocol::Single, 0.5)) ? 1 : 0;
  int total = 0;
  for (int k : n) {
    total += k;
    EXPECT_NEAR(k, 1000, 120);
  }
  EXPECT_EQ(total, 4000);
}

TEST(Jobs, LazyScenePartsAreComputedOnceUnderRacingThreads) {
  const RunnerOptions o = smallOptions();
  SceneSetup s(kScenes + "book_01.yaml", o);
  std::vector<const Reconfiguration*> recs(4);
  std::vector<const std::optional<Reconfiguration::Best>*> argmins(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      recs[t] = &s.reconfiguration();
      argmins[t] = &s.argmin();
    });
  for (auto& t : threads) t.join();
  for (int t = 1; t < 4; ++t) {
    EXPECT_EQ(recs[t], recs[0]);
    EXPECT_EQ(argmins[t], argmins[0]);
  }
  ASSERT_TRUE(*argmins[0]);
  const StateId state = recs[0]->problem().nearestState(planarOf((*argmins[0])->pose));
  std::vector<const PushArmResult*> arms(4);
  threads.clear();
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { arms[t] = &s.pushArm(state); });
  for (auto& t : threads) t.join();
  for (int t = 1; t < 4; ++t) EXPECT_EQ(arms[t], arms[0]);
  // The same as a path planned alone.
  SceneSetup alone(kScenes + "book_01.yaml", o);
  const PushArmResult& ref = alone.pushArm(state);
  EXPECT_EQ(ref.feasible, arms[0]->feasible);
  EXPECT_EQ(ref.message, arms[0]->message);
}

TEST(Jobs, AStopRequestFinishesTheCasesInFlight) {
  RunnerOptions o = smallOptions();
  Scenes scenes(o);
  const std::string dir = tempDir("stop");
  RunLog log(dir);
  std::atomic<bool> stop{false};
  BatchOptions b;
  b.jobs = 1;
  b.stop = &stop;
  b.progress = [&](const BatchProgress&) { stop = true; };  // after the first record
  const BatchResult r = runBatch(scenes.ptrs, o, Protocol::Single, log, b);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.cases_done, 1);
  EXPECT_EQ(r.cases_total, 4);
  // The case in flight was finished: all four of its runs are recorded.
  ASSERT_EQ(r.records.size(), 4u);
  EXPECT_EQ(readRunLog(log.path()).records.size(), 4u);
  for (const RunRecord& rec : r.records) {
    EXPECT_EQ(rec.scene, "book_01");
    EXPECT_EQ(rec.seed, 0);
  }
  // Resuming runs the rest and gives the uninterrupted batch.
  BatchOptions again;
  again.jobs = 2;
  RunLog log2(dir);
  const BatchResult rest = runBatch(scenes.ptrs, o, Protocol::Single, log2, again);
  EXPECT_FALSE(rest.interrupted);
  ASSERT_EQ(rest.records.size(), oneJob().records.size());
  for (size_t i = 0; i < rest.records.size(); ++i)
    EXPECT_EQ(withoutTimings(rest.records[i]), withoutTimings(oneJob().records[i]));
  EXPECT_EQ(readRunLog(log2.path()).records.size(), rest.records.size());
}

TEST(Jobs, ATinyRunTimeLimitGivesTimeoutsAndTheBatchCompletes) {
  RunnerOptions o = smallOptions();
  o.run_time_limit_s = 1e-6;
  const BatchResult r = runWith(2, tempDir("timeout"), o);
  EXPECT_FALSE(r.interrupted);
  ASSERT_EQ(r.records.size(), 16u);
  for (const RunRecord& rec : r.records) {
    SCOPED_TRACE(rec.algorithm + " seed " + std::to_string(rec.seed) + ": " + rec.message);
    EXPECT_FALSE(rec.success);
    EXPECT_EQ(rec.status, RunStatus::Timeout);
    EXPECT_FALSE(rec.message.empty());
    EXPECT_EQ(rec.options["run_time_limit_s"], 1e-6);
  }
  // The limit is part of the configuration, so of the keys; without one the keys are those
  // of the options without the field.
  EXPECT_NE(r.records[0].key, oneJob().records[0].key);
  EXPECT_FALSE(toJson(smallOptions()).contains("run_time_limit_s"));
}

TEST(Progress, PlainLinesEveryTenRunsAndAtTheEnd) {
  std::ostringstream out;
  ProgressReporter rep(out, false, 10, 1e9);
  BatchProgress p;
  p.runs_total = 25;
  for (int i = 1; i <= 25; ++i) {
    p.runs_done = i;
    p.successes = i / 2;
    p.elapsed_s = i;
    rep.update(p);
  }
  rep.finish();
  const std::string text = out.str();
  EXPECT_NE(text.find("progress: 1/25 runs, 0 successful, 1 s elapsed, ETA 24 s\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("progress: 11/25 runs"), std::string::npos) << text;
  EXPECT_NE(text.find("progress: 21/25 runs"), std::string::npos) << text;
  EXPECT_NE(text.find("progress: 25/25 runs, 12 successful, 25 s elapsed\n"), std::string::npos)
      << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
}

TEST(Progress, TerminalBarIsOneLineRedrawn) {
  std::ostringstream out;
  ProgressReporter rep(out, true);
  BatchProgress p;
  p.runs_total = 4;
  p.runs_done = 4;
  p.runs_resumed = 2;
  p.successes = 3;
  p.elapsed_s = 65;
  rep.update(p);
  rep.finish();
  EXPECT_EQ(out.str(),
            "\r[########################] 4/4 runs, 3 successful (2 from the log), 1:05 "
            "elapsed\x1b[K\n");
  EXPECT_EQ(formatDuration(3725), "1:02:05");
  BatchProgress q;
  q.runs_total = 10;
  q.runs_done = 4;
  q.runs_resumed = 2;
  q.elapsed_s = 20;
  EXPECT_DOUBLE_EQ(etaSeconds(q), 60.0);  // 10 s per run made, 6 to go
}

}  // namespace
}  // namespace pgb::bench
