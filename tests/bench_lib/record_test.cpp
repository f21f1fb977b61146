// Run records: exact JSON round trip, null for undefined costs, strict reading, run keys.
#include "records/record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

#include "core/error.h"
#include "fixtures.h"

namespace pgb::bench {
namespace {

using nlohmann::json;
using testing::failedRecord;
using testing::sampleRecord;

/// The message of the InputError that reading `j` throws, or "" when none is thrown.
std::string readError(const json& j, int line = 7) {
  try {
    recordFromJson(j, "runs.jsonl", line);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordJson, RoundTripIsExact) {
  const RunRecord r = sampleRecord();
  const std::string text = toJson(r).dump();
  const RunRecord back = recordFromJson(json::parse(text), "runs.jsonl", 1);
  EXPECT_EQ(toJson(back).dump(), text);
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.scene, r.scene);
  EXPECT_EQ(back.task, r.task);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.algorithm, r.algorithm);
  EXPECT_EQ(back.protocol, r.protocol);
  EXPECT_EQ(back.alpha, r.alpha);
  EXPECT_EQ(back.status, r.status);
  EXPECT_EQ(back.cost.total, r.cost.total);
  EXPECT_EQ(back.cost.transport, r.cost.transport);
  EXPECT_EQ(back.cost.reconfiguration, r.cost.reconfiguration);
  EXPECT_EQ(back.grasp_pose.theta, r.grasp_pose.theta);
  ASSERT_EQ(back.trajectory.rows(), 3);
  ASSERT_EQ(back.trajectory.cols(), 7);
  EXPECT_TRUE((back.trajectory.array() == r.trajectory.array()).all());
  ASSERT_EQ(back.push_path.size(), 3u);
  EXPECT_EQ(back.push_path[1].y, -0.1);
  EXPECT_EQ(back.iterations, 137);
  EXPECT_EQ(back.restarts, 2);
  EXPECT_EQ(back.time.cost_map_s, 1.0);
  EXPECT_EQ(back.options, r.options);
}

TEST(RecordJson, FieldsAndNamesAsTheScriptsReadThem) {
  const json j = toJson(sampleRecord());
  EXPECT_EQ(j["schema"], 1);
  EXPECT_EQ(j["task"], "book");
  EXPECT_EQ(j["protocol"], "time_matched");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["push_path"][2], json({0.52, -0.31, 3.0}));
  EXPECT_EQ(j["trajectory"].size(), 3u);
  EXPECT_EQ(j["trajectory"][0].size(), 7u);
  EXPECT_EQ(j.size(), 20u);
}

TEST(RecordJson, NonFiniteCostsAreNull) {
  RunRecord r = failedRecord();
  r.cost.transport = std::numeric_limits<double>::infinity();
  r.time.validate_s = std::nan("");
  const json j = toJson(r);
  EXPECT_TRUE(j["cost"]["total"].is_null());
  EXPECT_TRUE(j["cost"]["transport"].is_null());
  EXPECT_TRUE(j["cost"]["reconfiguration"].is_null());
  EXPECT_TRUE(j["time"]["validate_s"].is_null());
  EXPECT_EQ(j["time"]["optimize_s"], 2.5);
  const RunRecord back = recordFromJson(json::parse(j.dump()));
  EXPECT_TRUE(std::isnan(back.cost.total));
  EXPECT_TRUE(std::isnan(back.cost.transport));
  EXPECT_TRUE(std::isnan(back.time.validate_s));
  EXPECT_EQ(back.status, RunStatus::Collision);
  EXPECT_EQ(back.message, "arm hits the shelf, at waypoint 4");
}

TEST(RecordJson, EmptyTrajectoryRoundTrips) {
  RunRecord r = failedRecord();
  r.trajectory.resize(0, 0);
  r.push_path.clear();
  const json j = toJson(r);
  EXPECT_EQ(j["trajectory"], json::array());
  const RunRecord back = recordFromJson(j);
  EXPECT_EQ(back.trajectory.size(), 0);
  EXPECT_TRUE(back.push_path.empty());
}

TEST(RecordRead, ErrorsNameTheFieldAndLine) {
  const json good = toJson(sampleRecord());
  ASSERT_EQ(readError(good), "");

  json j = good;
  j["cost"].erase("total");
  EXPECT_EQ(readError(j), "runs.jsonl:7: cost.total: missing field");

  j = good;
  j["seed"] = 1.5;
  EXPECT_EQ(readError(j, 12), "runs.jsonl:12: seed: expected an integer, got 1.5");

  j = good;
  j["status"] = "crashed";
  EXPECT_NE(readError(j).find("runs.jsonl:7: status: expected one of ok, collision"),
            std::string::npos);

  j = good;
  j["alpha"] = 1.5;
  EXPECT_EQ(readError(j), "runs.jsonl:7: alpha: expected a number in [0, 1], got 1.5");

  j = good;
  j["task"] = "cup";
  EXPECT_EQ(readError(j), "runs.jsonl:7: task: expected \"book\" or \"drill\", got \"cup\"");

  j = good;
  j["colour"] = "red";
  EXPECT_EQ(readError(j), "runs.jsonl:7: colour: unknown field");

  j = good;
  j["schema"] = 2;
  EXPECT_EQ(readError(j), "runs.jsonl:7: schema: expected schema version 1, got 2");

  j = good;
  j["cost"]["total"] = nullptr;
  EXPECT_EQ(readError(j),
            "runs.jsonl:7: cost.total: a successful run needs a total cost, got null");

  j = good;
  j["success"] = false;
  EXPECT_NE(readError(j).find("runs.jsonl:7: status: \"ok\" contradicts success = false"),
            std::string::npos);

  j = good;
  j["trajectory"][1] = {0.0, 1.0};
  EXPECT_EQ(readError(j),
            "runs.jsonl:7: trajectory[1]: expected a list of 7 joint values, got [0.0,1.0]");

  j = good;
  j["push_path"][0][2] = "north";
  EXPECT_EQ(readError(j), "runs.jsonl:7: push_path[0][2]: expected a number, got \"north\"");

  j = good;
  j["time"]["cost_map_s"] = -1;
  EXPECT_EQ(readError(j), "runs.jsonl:7: time.cost_map_s: expected a number >= 0 or null, got -1");

  j = good;
  j["iterations"] = -3;
  EXPECT_NE(readError(j).find("runs.jsonl:7: iterations: expected an integer in [0,"),
            std::string::npos);

  j = good;
  j["options"] = json::array();
  EXPECT_EQ(readError(j), "runs.jsonl:7: options: expected a JSON object, got []");

  EXPECT_EQ(readError(json::array()), "runs.jsonl:7: record: expected a JSON object, got []");
}

TEST(RecordEnums, NamesRoundTrip) {
  for (int i = 0; i < 4; ++i) {
    const auto p = static_cast<Protocol>(i);
    EXPECT_EQ(protocolFromString(toString(p)), p);
  }
  for (int i = 0; i < 10; ++i) {
    const auto s = static_cast<RunStatus>(i);
    EXPECT_EQ(statusFromString(toString(s)), s);
  }
  EXPECT_STREQ(toString(RunStatus::JointLimits), "joint_limits");
  EXPECT_STREQ(toString(RunStatus::PushArm), "push_arm");
  EXPECT_STREQ(toString(Protocol::EqualIterations), "equal_iterations");
  EXPECT_FALSE(protocolFromString("Single"));
  EXPECT_FALSE(statusFromString(""));
}

TEST(RunKey, StableAcrossCallsAndThreads) {
  const std::string key =
      runKey("book_03", 7, "reconfiguration_chomp", Protocol::TimeMatched, 0.5, "00ff00ff00ff00ff");
  // Pinned (FNV-1a 64 of the joined text, computed independently): a change of the hash or of
  // the key text would orphan existing run logs.
  EXPECT_EQ(key, "10f40d8d9bcc3d68");
  EXPECT_EQ(key.size(), 16u);
  std::vector<std::string> from_threads(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      from_threads[t] = runKey("book_03", 7, "reconfiguration_chomp", Protocol::TimeMatched, 0.5,
                               "00ff00ff00ff00ff");
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& k : from_threads) EXPECT_EQ(k, key);
  EXPECT_EQ(runKey("s", 1, "a", Protocol::Single, -0.0, "c"),
            runKey("s", 1, "a", Protocol::Single, 0.0, "c"));
}

// The scene's content hash is the seventh field: an edited scene gives other keys; without
// one the keys are those of earlier versions.
TEST(RunKey, SceneHashIsPartOfTheKey) {
  const std::string with = runKey("book_03", 7, "reconfiguration_chomp", Protocol::TimeMatched, 0.5,
                                  "00ff00ff00ff00ff", "0123456789abcdef");
  // Pinned as above (FNV-1a 64 of the joined text with the scene hash appended).
  EXPECT_EQ(with, "0546558993ec42cd");
  EXPECT_NE(with, runKey("book_03", 7, "reconfiguration_chomp", Protocol::TimeMatched, 0.5,
                         "00ff00ff00ff00ff", "0123456789abcdee"));
  EXPECT_EQ(runKey("book_03", 7, "reconfiguration_chomp", Protocol::TimeMatched, 0.5,
                   "00ff00ff00ff00ff", ""),
            "10f40d8d9bcc3d68");
}

TEST(RecordRead, SceneNamesWithASlashAreRefused) {
  json j = toJson(sampleRecord());
  j["scene"] = "../../x";
  try {
    recordFromJson(j, "runs.jsonl", 4);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "runs.jsonl:4: scene: expected a scene name without '/' (it names files), got "
              "\"../../x\"");
  }
}

TEST(RunKey, DistinctForEveryField) {
  std::set<std::string> keys;
  const std::vector<std::string> scenes = {"book_01", "book_02", "book_1", "drill_01"};
  const std::vector<std::string> algorithms = {"reconfiguration_chomp", "pregrasp_chomp"};
  const std::vector<double> alphas = {0.0, 0.25, 0.5, 0.1 + 0.2, 0.3};
  int n = 0;
  for (const auto& s : scenes) {
    for (int seed = 0; seed < 12; ++seed) {
      for (const auto& a : algorithms) {
        for (int p = 0; p < 4; ++p) {
          for (double alpha : alphas) {
            for (const char* cfg : {"aaaa", "aaab"}) {
              keys.insert(runKey(s, seed, a, static_cast<Protocol>(p), alpha, cfg));
              ++n;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(keys.size(), static_cast<std::size_t>(n));
  // Fields must not run into each other.
  EXPECT_NE(runKey("ab", 1, "c", Protocol::Single, 0.5, "x"),
            runKey("a", 1, "bc", Protocol::Single, 0.5, "x"));
  EXPECT_NE(runKey("s", 11, "a", Protocol::Single, 0.5, "x"),
            runKey("s1", 1, "a", Protocol::Single, 0.5, "x"));
}

TEST(ConfigHash, IndependentOfKeyOrder) {
  const json a = json::parse(R"({"b": 1, "a": {"y": 2, "x": [1, 2]}})");
  const json b = json::parse(R"({"a": {"x": [1, 2], "y": 2}, "b": 1})");
  EXPECT_EQ(configHash(a), configHash(b));
  EXPECT_NE(configHash(a), configHash(json::parse(R"({"b": 2, "a": {"y": 2, "x": [1, 2]}})")));
  EXPECT_EQ(hex64(0xabcULL), "0000000000000abc");
}

}  // namespace
}  // namespace pgb::bench
