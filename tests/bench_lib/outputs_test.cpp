// runs.csv, summary.json and manifest.json of a run directory.
#include "analysis/outputs.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/input_file.h"
#include "core/rng.h"
#include "core/version.h"
#include "fixtures.h"
#include "records/run_log.h"

namespace pgb::bench {
namespace {

using nlohmann::json;
using testing::failedRecord;
using testing::readFile;
using testing::sampleRecord;
using testing::ScratchDir;
using testing::writeFile;

TEST(RunsCsv, ColumnsInDocumentedOrder) {
  const std::string header = runsCsv({});
  EXPECT_EQ(header,
            "key,scene,task,seed,algorithm,protocol,alpha,success,status,cost_total,"
            "cost_transport,cost_reconfiguration,grasp_x,grasp_y,grasp_theta,iterations,time_s,"
            "restarts,optimize_s,cost_map_s,validate_s,message\n");
  EXPECT_EQ(csvColumns().size(), 22u);
}

TEST(RunsCsv, RowsExactly) {
  RunRecord ok = sampleRecord();
  ok.key = "k1";
  EXPECT_EQ(csvRow(ok),
            "k1,book_03,book,7,reconfiguration_chomp,time_matched,0.1,true,ok,12.345678901234567,"
            "0.3333333333333333,2.5e-07,0.52,-0.31,3.0,137,3.75,2,2.5,1.0,0.25,\n");
  RunRecord bad = failedRecord("drill_01", 2, "startset_chomp");
  bad.key = "k2";
  bad.task = TaskType::Drill;
  bad.protocol = Protocol::AlphaSweep;
  bad.alpha = 0.0;
  bad.status = RunStatus::JointLimits;
  bad.message = "limit \"q4\", at t = 0.3\nsecond line";
  bad.time.cost_map_s = std::nan("");
  EXPECT_EQ(csvRow(bad),
            "k2,drill_01,drill,2,startset_chomp,alpha_sweep,0.0,false,joint_limits,,,,0.52,-0.31,"
            "3.0,137,3.75,2,2.5,,0.25,\"limit \"\"q4\"\", at t = 0.3\nsecond line\"\n");
}

TEST(AtomicWrite, ReplacesTheFileAndLeavesNoTemporary) {
  ScratchDir dir;
  const std::string path = dir.file("summary.json");
  writeFile(path, "old");
  writeFileAtomic(path, "new contents\n");
  EXPECT_EQ(readFile(path), "new contents\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(writeFileAtomic(dir.file("no/such/dir/file"), "x"), std::runtime_error);
}

TEST(Outputs, RunDirectoryFiles) {
  ScratchDir dir;
  const std::string seeds = dir.file("seeds_book_03.yaml");
  writeFile(seeds, "seeds:\n  - [0.1, 0.2]\n");
  std::vector<RunRecord> records = {sampleRecord("book_03", 1),
                                    failedRecord("book_03", 1, "pregrasp_chomp")};
  {
    RunLog log(dir.str());
    for (const auto& r : records) log.append(r);
  }
  const RunLogContents c = readRunLog(dir.file("runs.jsonl"));
  ManifestInput in;
  in.command_line = {"pregrasp-bench", "run", "--config", "configs/paper.yaml"};
  in.config = {{"chomp", {{"iterations", 200}}}, {"protocols", {"single"}}};
  in.seed_files = {seeds};
  in.extra = {{"master_seed", 42}};
  writeOutputs(dir.str(), c.records, in);

  for (const char* f : {"runs.csv", "summary.json", "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
    EXPECT_FALSE(std::filesystem::exists(dir.file(std::string(f) + ".tmp"))) << f;
  }
  EXPECT_EQ(readFile(dir.file("runs.csv")), runsCsv(records));
  EXPECT_EQ(json::parse(readFile(dir.file("summary.json"))), toJson(summarize(records)));

  const json m = json::parse(readFile(dir.file("manifest.json")));
  EXPECT_EQ(m["tool"], "pregrasp-bench");
  EXPECT_EQ(m["tool_version"], toolVersion());
  EXPECT_EQ(m["git_sha"], gitSha());
  EXPECT_EQ(m["schema"], 1);
  EXPECT_EQ(m["command_line"], "pregrasp-bench run --config configs/paper.yaml");
  EXPECT_EQ(m["argv"].size(), 4u);
  EXPECT_EQ(m["config"], in.config);
  EXPECT_EQ(m["config_hash"], configHash(in.config));
  EXPECT_EQ(m["master_seed"], 42);
  EXPECT_FALSE(m["host"].get<std::string>().empty());
  const std::string date = m["date"];
  ASSERT_EQ(date.size(), 20u) << date;  // 2024-05-01T12:34:56Z
  EXPECT_EQ(date[10], 'T');
  EXPECT_EQ(date.back(), 'Z');
  ASSERT_EQ(m["seed_files"].size(), 1u);
  EXPECT_EQ(m["seed_files"][0]["path"], seeds);
  EXPECT_EQ(m["seed_files"][0]["hash"], hex64(stableHash("seeds:\n  - [0.1, 0.2]\n")));
}

// scene_files names each scene's file, URDF and seed file with their content hashes; a file
// read for the runs is hashed as it was read, not read again (an edit in between would
// otherwise make the manifest name content that no run used).
TEST(Outputs, ManifestHashesTheInputsAsTheyWereRead) {
  ScratchDir dir;
  const std::string seeds = dir.file("seeds.yaml");
  writeFile(seeds, "seeds: [1]\n");
  EXPECT_EQ(readInputFile(seeds), "seeds: [1]\n");
  writeFile(seeds, "seeds: [2]\n");
  ManifestInput in;
  in.seed_files = {seeds};
  in.scenes.push_back({"book_03", "scenes/book_03.yaml", 0x12ULL, "robots/herb.urdf", 0x34ULL,
                       "00000000000000ab", seeds});
  const json m = makeManifest(in);
  EXPECT_EQ(m["seed_files"][0]["hash"], hex64(stableHash("seeds: [1]\n")));
  ASSERT_EQ(m["scene_files"].size(), 1u);
  EXPECT_EQ(m["scene_files"][0], json({{"name", "book_03"},
                                       {"path", "scenes/book_03.yaml"},
                                       {"hash", "0000000000000012"},
                                       {"urdf", "robots/herb.urdf"},
                                       {"urdf_hash", "0000000000000034"},
                                       {"content_hash", "00000000000000ab"},
                                       {"seeds", seeds},
                                       {"seeds_hash", hex64(stableHash("seeds: [1]\n"))}}));
}

TEST(Outputs, ManifestRefusesMissingSeedFilesAndClashingExtras) {
  ManifestInput in;
  in.seed_files = {"/nonexistent/seeds.yaml"};
  EXPECT_THROW(makeManifest(in), InputError);
  in.seed_files.clear();
  in.extra = {{"config_hash", "x"}};
  EXPECT_THROW(makeManifest(in), std::invalid_argument);
}

}  // namespace
}  // namespace pgb::bench
