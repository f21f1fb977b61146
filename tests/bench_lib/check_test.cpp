// `pregrasp-bench check`: the library function and the built command.
#include "analysis/check.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "analysis/summary.h"
#include "core/error.h"
#include "fixtures.h"

namespace pgb::bench {
namespace {

using nlohmann::json;
using testing::failedRecord;
using testing::readFile;
using testing::sampleRecord;
using testing::ScratchDir;
using testing::writeFile;

const char* kGroup = "book/time_matched/alpha=0.1/pregrasp_chomp";

/// A summary of 10 cases per algorithm; `pregrasp_successes` of pregrasp_chomp succeed.
json summaryJson(int pregrasp_successes, double cost_scale = 1.0) {
  std::vector<RunRecord> rs;
  for (int seed = 0; seed < 10; ++seed) {
    RunRecord r = sampleRecord("book_01", seed, "reconfiguration_chomp");
    r.cost.total = 10.0 + seed;
    rs.push_back(r);
    RunRecord p = seed < pregrasp_successes ? sampleRecord("book_01", seed, "pregrasp_chomp")
                                            : failedRecord("book_01", seed, "pregrasp_chomp");
    if (p.success) p.cost.total = cost_scale * (12.0 + seed + 0.1 * seed * seed);
    rs.push_back(p);
  }
  return toJson(summarize(rs));
}

struct Files {
  ScratchDir dir;
  std::string summary = dir.file("summary.json");
  std::string baseline = dir.file("baseline.json");
  Files(const json& got, const json& base) {
    writeFile(summary, got.dump(2));
    writeFile(baseline, base.dump(2));
  }
};

int check(const Files& f, const std::string& tolerances, std::string* out, std::string* err) {
  std::ostringstream o, e;
  const int rc = runCheck(f.summary, f.baseline, tolerances, o, e);
  *out = o.str();
  *err = e.str();
  return rc;
}

TEST(Check, IdenticalSummariesPass) {
  const Files f(summaryJson(8), summaryJson(8));
  std::string out, err;
  EXPECT_EQ(check(f, "", &out, &err), kExitOk);
  // 5 statistics of each of the 2 groups and 1 of the comparison.
  EXPECT_EQ(out, "check: 11 statistics compared, 0 outside tolerance\n");
  EXPECT_EQ(err, "");
}

TEST(Check, SuccessRateBeyondToleranceFails) {
  const Files f(summaryJson(6), summaryJson(8));  // 0.8 -> 0.6
  std::string out, err;
  EXPECT_EQ(check(f, "", &out, &err), kExitCheckFailed);
  EXPECT_NE(out.find(std::string(kGroup) +
                     ": success_rate: baseline 0.8, got 0.6, tolerance ±0.1 (absolute)\n"),
            std::string::npos)
      << out;
}

TEST(Check, ChangeWithinToleranceAndTimingsPass) {
  json got = summaryJson(7);  // 0.8 -> 0.7: exactly the tolerance
  got["groups"][kGroup]["time_mean_s"] = 1000.0;
  const Files f(got, summaryJson(8));
  std::string out, err;
  EXPECT_EQ(check(f, "", &out, &err), kExitOk) << out;
}

TEST(Check, RelativeCostTolerance) {
  const Files f(summaryJson(8, 1.2), summaryJson(8));
  std::string out, err;
  EXPECT_EQ(check(f, "", &out, &err), kExitCheckFailed);
  EXPECT_NE(out.find(std::string(kGroup) + ": cost_mean: baseline "), std::string::npos) << out;
  EXPECT_NE(out.find("tolerance ±10% (relative)"), std::string::npos) << out;

  writeFile(f.dir.file("tol.yaml"), "cost_mean: 0.25\ncost_median: 0.25\nimprovement_pct: 50\n");
  EXPECT_EQ(check(f, f.dir.file("tol.yaml"), &out, &err), kExitOk) << out;
}

TEST(Check, MalformedFilesExitTwo) {
  Files f(summaryJson(8), summaryJson(8));
  std::string out, err;
  writeFile(f.summary, "{\"schema\": 1, \"groups\": ");
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err.rfind("error: " + f.summary + ": invalid JSON", 0), 0u) << err;

  json bad = summaryJson(8);
  bad["groups"][kGroup]["success_rate"] = "high";
  writeFile(f.summary, bad.dump());
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err, "error: " + f.summary + ": groups." + kGroup +
                     ".success_rate: expected a number or null, got \"high\"\n");
  // Values no summary holds: malformed (2), not a regression (1).
  bad = summaryJson(8);
  bad["groups"][kGroup]["success_rate"] = 1.5;
  writeFile(f.summary, bad.dump());
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err, "error: " + f.summary + ": groups." + kGroup +
                     ".success_rate: expected a number in [0, 1], got 1.5\n");
  bad = summaryJson(8);
  bad["groups"][kGroup]["cases"] = 1.5;
  writeFile(f.summary, bad.dump());
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err, "error: " + f.summary + ": groups." + kGroup +
                     ".cases: expected a whole number >= 0, got 1.5\n");

  writeFile(f.summary, summaryJson(8).dump());
  writeFile(f.dir.file("tol.yaml"), "success_rate: 0.1\ncost_mena: 0.2\n");
  EXPECT_EQ(check(f, f.dir.file("tol.yaml"), &out, &err), kExitBadInput);
  EXPECT_NE(err.find("tol.yaml:2"), std::string::npos) << err;
  EXPECT_NE(err.find("cost_mena"), std::string::npos) << err;

  writeFile(f.dir.file("tol.yaml"), "success_rate: -0.1\n");
  EXPECT_EQ(check(f, f.dir.file("tol.yaml"), &out, &err), kExitBadInput);
  EXPECT_NE(err.find("success_rate"), std::string::npos) << err;
}

// '[' * 10^6 + ']' * 10^6 as a summary once overflowed the stack; a directory as a summary is
// named as one.
TEST(Check, DeeplyNestedOrNonRegularSummaryExitsTwo) {
  Files f(summaryJson(8), summaryJson(8));
  std::string out, err;
  writeFile(f.summary, "{\"schema\": 1,\n \"groups\": " + std::string(1000000, '[') +
                           std::string(1000000, ']') + "}");
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err, "error: " + f.summary +
                     ":2:75: expected JSON nested at most 64 levels deep, got deeper nesting\n");
  EXPECT_EQ(out, "");
  std::filesystem::remove(f.summary);
  std::filesystem::create_directories(f.summary);
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(err, "error: " + f.summary + ": expected a regular file, got a directory\n");
  EXPECT_EQ(parseSummary(summaryJson(8).dump(), "s.json"), summaryJson(8));
  // A number beyond double's range (found by the JSON readers' fuzz target).
  std::filesystem::remove(f.summary);
  writeFile(f.summary, "{\"schema\": 1e999}");
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_EQ(
      err.rfind("error: " + f.summary + ": invalid JSON: [json.exception.out_of_range.406]", 0), 0u)
      << err;
}

TEST(Check, GroupMissingFromOneSideExitsTwoAndSaysWhich) {
  json got = summaryJson(8);
  got["groups"].erase(kGroup);
  const Files f(got, summaryJson(8));
  std::string out, err;
  EXPECT_EQ(check(f, "", &out, &err), kExitBadInput);
  EXPECT_NE(err.find(std::string("groups entry '") + kGroup + "' is in " + f.baseline +
                     " but missing from " + f.summary),
            std::string::npos)
      << err;
}

TEST(Check, NullOnOneSideIsAViolation) {
  json base = summaryJson(8);
  json got = summaryJson(0);  // pregrasp never succeeds: cost_mean null, comparison undefined
  const CheckReport r = checkSummary(got, "got", base, "base", CheckTolerances{});
  // Baseline mean of 12 + s + s²/10 over s = 0..7: (96 + 28 + 14) / 8.
  const std::string expected =
      std::string(kGroup) + ": cost_mean: baseline 17.25, got null, tolerance ±10% (relative)";
  EXPECT_NE(std::find(r.violations.begin(), r.violations.end(), expected), r.violations.end())
      << ::testing::PrintToString(r.violations);
}

/// Exit status of the built command, or -1 when it is not built.
int runBinary(const std::string& args, const std::string& out_file) {
  const std::string exe = PGB_BINARY_DIR "/pregrasp-bench";
  if (!std::filesystem::exists(exe)) return -1;
  const int status = std::system((exe + " " + args + " > " + out_file + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

TEST(CheckCommand, ExitCodes) {
  Files f(summaryJson(8), summaryJson(8));
  const std::string out = f.dir.file("out.txt");
  const std::string args = f.summary + " --baseline " + f.baseline;
  const int rc = runBinary("check " + args, out);
  if (rc == -1) GTEST_SKIP() << "pregrasp-bench is not built";
  EXPECT_EQ(rc, 0) << readFile(out);

  writeFile(f.summary, summaryJson(5).dump());
  EXPECT_EQ(runBinary("check " + args, out), 1);
  EXPECT_NE(readFile(out).find(std::string(kGroup) + ": success_rate: baseline 0.8, got 0.5"),
            std::string::npos)
      << readFile(out);

  writeFile(f.summary, "not json");
  EXPECT_EQ(runBinary("check " + args, out), 2) << readFile(out);
  EXPECT_EQ(runBinary("check " + f.summary, out), 2);  // --baseline is required
}

}  // namespace
}  // namespace pgb::bench
