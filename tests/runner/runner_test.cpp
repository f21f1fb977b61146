// The batch runner on book_01 with two seeds and a small iteration budget: record schema and
// status consistency, determinism of equal_iterations, failures recorded without stopping
// the batch, the cost decomposition, and config errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "batch/batch.h"
#include "core/error.h"

namespace pgb::bench {
namespace {

const std::string kScene = std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml";

RunnerOptions smallOptions() {
  RunnerOptions o;
  o.max_seeds = 2;
  o.equal_iterations = 20;
  o.chomp.n_points = 31;
  return o;
}

SceneSetup& setup() {
  static SceneSetup s(kScene, smallOptions());
  return s;
}

std::string tempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("pgb_runner_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}

// Records of one equal_iterations batch, computed once for the tests below.
const std::vector<RunRecord>& batch() {
  static const std::vector<RunRecord> records = [] {
    RunLog log(tempDir("batch"));
    return runBatch({&setup()}, smallOptions(), Protocol::EqualIterations, log);
  }();
  return records;
}

TEST(Runner, RecordsHaveTheSchemaAndConsistentStatus) {
  const auto& rs = batch();
  ASSERT_EQ(rs.size(), 2u * defaultAlgorithms().size());
  for (const RunRecord& r : rs) {
    SCOPED_TRACE(r.algorithm + " seed " + std::to_string(r.seed));
    EXPECT_EQ(r.success, r.status == RunStatus::Ok);
    if (r.success) {
      EXPECT_TRUE(r.message.empty());
      EXPECT_TRUE(std::isfinite(r.cost.total));
      EXPECT_GT(r.trajectory.rows(), 0);
    } else {
      EXPECT_FALSE(r.message.empty());
    }
    EXPECT_EQ(r.scene, "book_01");
    EXPECT_EQ(r.protocol, Protocol::EqualIterations);
    EXPECT_GE(r.time_s, 0.0);
    EXPECT_TRUE(r.options.contains("chomp"));
    EXPECT_EQ(r.options["chomp"]["max_iterations"], 20);
    // Round trip through the record format checks every field.
    const RunRecord back = recordFromJson(toJson(r));
    EXPECT_EQ(back.key, r.key);
    if (r.algorithm != "best_of" && r.status != RunStatus::Error &&
        r.status != RunStatus::Unreachable) {
      EXPECT_EQ(r.iterations, 20);
    }
  }
}

TEST(Runner, EqualIterationsIsDeterministic) {
  RunLog log(tempDir("again"));
  SceneSetup fresh(kScene, smallOptions());
  const auto again = runBatch({&fresh}, smallOptions(), Protocol::EqualIterations, log);
  const auto& first = batch();
  ASSERT_EQ(again.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    nlohmann::json a = toJson(first[i]), b = toJson(again[i]);
    for (auto* j : {&a, &b}) {
      j->erase("time_s");
      j->erase("time");
    }
    EXPECT_EQ(a, b) << first[i].algorithm << " seed " << first[i].seed;
  }
}

TEST(Runner, CostDecompositionHoldsExactly) {
  const RunnerOptions o = smallOptions();
  int checked = 0;
  for (const RunRecord& r : batch()) {
    if (!std::isfinite(r.cost.total)) continue;
    ++checked;
    EXPECT_EQ(r.cost.total, o.alpha * r.cost.reconfiguration + (1 - o.alpha) * r.cost.transport);
    EXPECT_EQ(r.cost.reconfiguration,
              o.cost_scale_per_m * setup().startCost().value(r.grasp_pose, nullptr));
  }
  EXPECT_GT(checked, 0);
}

TEST(Runner, BestOfKeepsTheCheaperSuccess) {
  std::map<std::pair<int, std::string>, RunRecord> by;
  for (const RunRecord& r : batch()) by[{r.seed, r.algorithm}] = r;
  for (int s = 0; s < 2; ++s) {
    const RunRecord& p = by[{s, "pregrasp_chomp"}];
    const RunRecord& q = by[{s, "startset_chomp"}];
    const RunRecord& b = by[{s, "best_of"}];
    EXPECT_EQ(b.success, p.success || q.success);
    EXPECT_DOUBLE_EQ(b.time_s, p.time_s + q.time_s);
    if (p.success && q.success) {
      EXPECT_EQ(b.cost.total, std::min(p.cost.total, q.cost.total));
    }
  }
}

// Records are logged under recordKey(), which holds the scene's content hash; the runs draw
// from newRecord()'s key, which does not, so a comment added to the scene file changes keys
// but no draw. best_of names its parts by their logged keys.
TEST(Runner, RecordKeysHoldTheSceneHash) {
  const RunnerOptions o = smallOptions();
  for (const RunRecord& r : batch()) {
    SCOPED_TRACE(r.algorithm + " seed " + std::to_string(r.seed));
    EXPECT_EQ(r.key, recordKey(setup(), r.seed, r.algorithm, r.protocol, o));
    EXPECT_NE(r.key, newRecord(setup(), r.seed, r.algorithm, r.protocol, o).key);
    if (r.algorithm == "best_of") {
      EXPECT_EQ(r.options["best_of"]["of"],
                nlohmann::json({recordKey(setup(), r.seed, "pregrasp_chomp", r.protocol, o),
                                recordKey(setup(), r.seed, "startset_chomp", r.protocol, o)}));
    }
  }
  const RunRecord direct = runAlgorithm(setup(), 1, "startset_chomp", Protocol::EqualIterations, o);
  for (const RunRecord& r : batch()) {
    if (r.seed != 1 || r.algorithm != "startset_chomp") continue;
    EXPECT_EQ(r.trajectory, direct.trajectory);
    EXPECT_EQ(r.iterations, direct.iterations);
  }
}

// A broken invariant (here a seed index out of range) is a bug: runAlgorithm throws it on to
// stop the batch instead of recording a run with status error.
TEST(Runner, LogicErrorsAreThrownOnNotRecorded) {
  const RunnerOptions o = smallOptions();
  EXPECT_THROW(runAlgorithm(setup(), 99, "startset_chomp", Protocol::Single, o), std::out_of_range);
}

TEST(Runner, AFailingCaseIsRecordedAndTheBatchGoesOn) {
  RunnerOptions o = smallOptions();
  o.algorithms = {"startset_chomp", "reconfiguration_chomp"};
  SceneSetup s(kScene, o);
  Seed bad = s.seeds().seeds[0];
  bad.start[0] = std::numeric_limits<double>::quiet_NaN();
  s.seeds().seeds.insert(s.seeds().seeds.begin(), bad);
  RunLog log(tempDir("failing"));
  const auto rs = runBatch({&s}, o, Protocol::EqualIterations, log);
  ASSERT_EQ(rs.size(), 3u * 2u);
  EXPECT_EQ(rs[0].status, RunStatus::Numerical);
  EXPECT_FALSE(rs[0].success);
  EXPECT_EQ(rs[1].status, RunStatus::Numerical);
  EXPECT_EQ(readRunLog(log.path()).records.size(), rs.size());
  // Later cases ran (their records are the same as in the batch without the bad seed).
  EXPECT_EQ(rs[2].seed, 1);
  EXPECT_GT(rs[2].iterations, 0);
}

TEST(Runner, ResumeSkipsRunsInTheLog) {
  RunnerOptions o = smallOptions();
  o.algorithms = {"startset_chomp"};
  o.max_seeds = 1;
  const std::string dir = tempDir("resume");
  SceneSetup s(kScene, o);
  {
    RunLog log(dir);
    EXPECT_EQ(runBatch({&s}, o, Protocol::EqualIterations, log).size(), 1u);
  }
  RunLog log(dir);
  const auto rs = runBatch({&s}, o, Protocol::EqualIterations, log);
  ASSERT_EQ(rs.size(), 1u);
  // The log's lines, not its records (readRunLog keeps one per key): a resume that ran the
  // case again would have appended a second line.
  std::ifstream in(log.path());
  int lines = 0;
  for (std::string line; std::getline(in, line);) lines += !line.empty();
  EXPECT_EQ(lines, 1);
  EXPECT_EQ(readRunLog(log.path()).records.size(), 1u);
}

TEST(RunnerOptions, DefaultsValidateAndTheBundledConfigLoads) {
  EXPECT_NO_THROW(RunnerOptions{}.validate());
  const RunnerOptions o = loadRunnerOptions(std::string(PGB_SOURCE_DIR) + "/configs/book.yaml");
  EXPECT_EQ(o.algorithms.size(), 4u);
  EXPECT_DOUBLE_EQ(o.alpha, 0.5);
}

std::string errorOf(const std::string& text) {
  try {
    runnerOptionsFromYaml(YamlNode::parse(text, "c.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunnerOptions, MalformedConfigsNameTheKey) {
  EXPECT_NE(errorOf("alpha: 0.5\nchomp:\n  lamda: 3\n").find("c.yaml:3:3"), std::string::npos)
      << errorOf("alpha: 0.5\nchomp:\n  lamda: 3\n");
  EXPECT_NE(errorOf("chomp:\n  lamda: 3\n").find("lamda"), std::string::npos);
  EXPECT_NE(errorOf("alpha: 1.5\n").find("alpha"), std::string::npos);
  EXPECT_NE(errorOf("alpha: 1.5\n").find("c.yaml:1:"), std::string::npos);
  EXPECT_NE(errorOf("chomp:\n  lambda: -1\n").find("chomp.lambda"), std::string::npos)
      << errorOf("chomp:\n  lambda: -1\n");
  EXPECT_NE(errorOf("algorithms: [foo]\n").find("foo"), std::string::npos);
  EXPECT_NE(errorOf("bogus: 1\n").find("bogus"), std::string::npos);
  EXPECT_NE(errorOf("alphas: [0, 2]\n").find("c.yaml:1:13: alphas[1]"), std::string::npos)
      << errorOf("alphas: [0, 2]\n");
  EXPECT_NE(errorOf("run_time_limit_s: -1\n").find("c.yaml:1:19: run_time_limit_s"),
            std::string::npos)
      << errorOf("run_time_limit_s: -1\n");
  EXPECT_DOUBLE_EQ(
      runnerOptionsFromYaml(YamlNode::parse("run_time_limit_s: 2.5\n", "c.yaml")).run_time_limit_s,
      2.5);
}

}  // namespace
}  // namespace pgb::bench

namespace pgb::bench {
namespace {

// Reconfiguration CHOMP minimises U_T + w u_R = total / (1 - alpha) (lib/experiment/algorithms.h).
TEST(RunnerWeighting, StartCostWeightIsTheTotalOverTheTransportShare) {
  EXPECT_DOUBLE_EQ(startCostWeight(0.5, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(startCostWeight(0.0, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(startCostWeight(0.8, 10.0), 0.8 * 10.0 / (1.0 - 0.8));
  // alpha = 1 keeps a 1e-3 share of U_T.
  EXPECT_DOUBLE_EQ(startCostWeight(1.0, 100.0), 100.0 / 1e-3);
}

TEST(RunnerWeighting, ProtocolsSetTheIterationBudget) {
  RunnerOptions o;
  o.chomp.max_iterations = 77;
  o.equal_iterations = 12;
  EXPECT_EQ(o.chompFor(Protocol::Single).max_iterations, 77);
  EXPECT_EQ(o.chompFor(Protocol::Single).relative_tolerance, o.chomp.relative_tolerance);
  const ChompOptions e = o.chompFor(Protocol::EqualIterations);
  EXPECT_EQ(e.max_iterations, 12);
  EXPECT_EQ(e.relative_tolerance, 0.0);
  EXPECT_NO_THROW(e.validate());
}

}  // namespace
}  // namespace pgb::bench
