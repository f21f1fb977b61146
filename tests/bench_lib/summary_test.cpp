// Summary statistics: Wilson interval, Student t, paired t, pairing on common successes.
#include "analysis/summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fixtures.h"

namespace pgb::bench {
namespace {

using testing::failedRecord;
using testing::sampleRecord;

TEST(Wilson, EightOfTenByHand) {
  // p = 0.8, z² = 3.8415: centre = (0.8 + 0.19207) / 1.38415 = 0.71674,
  // half = 1.96 √(0.016 + 0.0096037) / 1.38415 = 0.22657.
  const Interval w = wilsonInterval(8, 10);
  EXPECT_NEAR(w.lo, 0.4902, 5e-5);
  EXPECT_NEAR(w.hi, 0.9433, 5e-5);
}

TEST(Wilson, EdgesAndEmpty) {
  EXPECT_EQ(wilsonInterval(0, 10).lo, 0.0);
  EXPECT_NEAR(wilsonInterval(0, 10).hi, 0.2775, 5e-5);
  EXPECT_EQ(wilsonInterval(10, 10).hi, 1.0);
  EXPECT_NEAR(wilsonInterval(10, 10).lo, 0.7225, 5e-5);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).lo));
  EXPECT_THROW(wilsonInterval(11, 10), std::invalid_argument);
}

TEST(StudentT, AgainstKnownValues) {
  EXPECT_NEAR(studentTCdf(1.0, 1.0), 0.75, 1e-12);  // Cauchy: 1/2 + atan(1)/pi
  EXPECT_NEAR(studentTCdf(0.0, 7.0), 0.5, 1e-15);
  // Reference values by numerical integration of the t density.
  EXPECT_NEAR(studentTCdf(2.228138851986, 10.0), 0.975, 1e-9);
  EXPECT_NEAR(studentTCdf(-1.5, 3.0), 0.11529193262241, 1e-10);
  EXPECT_NEAR(studentTCdf(0.7, 30.0), 0.75533977825015, 1e-10);
  // Large df tends to the normal distribution.
  EXPECT_NEAR(studentTCdf(1.959963984540054, 1e7), 0.975, 1e-6);
}

TEST(PairedT, AgainstManualComputation) {
  // d = x − y = {1, 1, 0, 1, 2}: mean 1, sd = √(2/4), t = 1 / (√0.5 / √5) = √10.
  const PairedT t = pairedT({10, 12, 9, 11, 14}, {9, 11, 9, 10, 12});
  EXPECT_EQ(t.n, 5);
  EXPECT_EQ(t.df, 4);
  EXPECT_DOUBLE_EQ(t.mean_diff, 1.0);
  EXPECT_NEAR(t.t, std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(t.p, 0.0341094231674, 1e-9);  // two-sided, by numerical integration
  const PairedT swapped = pairedT({9, 11, 9, 10, 12}, {10, 12, 9, 11, 14});
  EXPECT_NEAR(swapped.t, -std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(swapped.p, t.p, 1e-15);
}

TEST(PairedT, UndefinedCases) {
  EXPECT_TRUE(std::isnan(pairedT({1.0}, {0.5}).t));
  EXPECT_TRUE(std::isnan(pairedT({3, 4, 5}, {2, 3, 4}).t));  // constant differences
  EXPECT_EQ(pairedT({3, 4, 5}, {2, 3, 4}).mean_diff, 1.0);
  EXPECT_TRUE(std::isnan(pairedT({}, {}).mean_diff));
  EXPECT_THROW(pairedT({1, 2}, {1}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(median({3, 1, 2, 10}), 2.5);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
}

RunRecord run(const std::string& scene, int seed, const std::string& algorithm, bool success,
              double cost, double time_s = 1.0, int iterations = 100) {
  RunRecord r =
      success ? sampleRecord(scene, seed, algorithm) : failedRecord(scene, seed, algorithm);
  r.cost.total = success ? cost : std::nan("");
  r.time_s = time_s;
  r.iterations = iterations;
  return r;
}

std::vector<RunRecord> pairingCases() {
  // Case s1 and s4: both succeed; s2: reference only; s3: other only; s5: neither.
  return {run("s1", 0, "reconfiguration_chomp", true, 10.0, 2.0, 100),
          run("s1", 0, "pregrasp_chomp", true, 12.0, 1.0, 50),
          run("s2", 0, "reconfiguration_chomp", true, 1.0, 2.0, 100),
          run("s2", 0, "pregrasp_chomp", false, 0.0, 1.0, 60),
          run("s3", 0, "reconfiguration_chomp", false, 0.0, 4.0, 300),
          run("s3", 0, "pregrasp_chomp", true, 100.0, 1.0, 50),
          run("s4", 0, "reconfiguration_chomp", true, 20.0, 2.0, 100),
          run("s4", 0, "pregrasp_chomp", true, 25.0, 3.0, 40),
          run("s5", 0, "reconfiguration_chomp", false, 0.0, 2.0, 100),
          run("s5", 0, "pregrasp_chomp", false, 0.0, 1.0, 50)};
}

TEST(Summary, PerAlgorithmStatistics) {
  const Summary s = summarize(pairingCases());
  EXPECT_EQ(s.runs, 10);
  ASSERT_EQ(s.algorithms.size(), 2u);
  const AlgorithmSummary& p = s.algorithms[0];  // sorted by name: pregrasp first
  const AlgorithmSummary& r = s.algorithms[1];
  EXPECT_EQ(p.algorithm, "pregrasp_chomp");
  EXPECT_EQ(r.algorithm, "reconfiguration_chomp");
  EXPECT_EQ(entryName(r), "book/time_matched/alpha=0.1/reconfiguration_chomp");
  EXPECT_EQ(r.runs, 5);
  EXPECT_EQ(r.cases, 5);
  EXPECT_EQ(r.successes, 3);
  EXPECT_DOUBLE_EQ(r.success_rate, 0.6);
  EXPECT_DOUBLE_EQ(r.wilson.lo, wilsonInterval(3, 5).lo);
  EXPECT_DOUBLE_EQ(r.cost_mean, 31.0 / 3.0);  // over successes only: 10, 1, 20
  EXPECT_DOUBLE_EQ(r.cost_median, 10.0);
  EXPECT_DOUBLE_EQ(r.time_mean_s, 12.0 / 5.0);  // over every case
  EXPECT_DOUBLE_EQ(r.time_median_s, 2.0);
  EXPECT_DOUBLE_EQ(r.iterations_mean, 140.0);
  EXPECT_DOUBLE_EQ(p.iterations_median, 50.0);
  EXPECT_DOUBLE_EQ(p.cost_mean, (12.0 + 100.0 + 25.0) / 3.0);
}

TEST(Summary, ComparisonUsesOnlyCommonSuccesses) {
  const Summary s = summarize(pairingCases());
  ASSERT_EQ(s.comparisons.size(), 1u);
  const Comparison& c = s.comparisons[0];
  EXPECT_EQ(entryName(c), "book/time_matched/alpha=0.1/reconfiguration_chomp_vs_pregrasp_chomp");
  EXPECT_EQ(c.n_common, 2);  // s1 and s4
  EXPECT_DOUBLE_EQ(c.reference_cost_mean, 15.0);
  EXPECT_DOUBLE_EQ(c.other_cost_mean, 18.5);
  EXPECT_DOUBLE_EQ(c.improvement_pct, 100.0 * 3.5 / 18.5);
  // Differences other − reference: 2 and 5; mean 3.5, sd = 3/√2, t = 3.5 / (sd / √2) = 7/3.
  EXPECT_EQ(c.t.df, 1);
  EXPECT_NEAR(c.t.t, 7.0 / 3.0, 1e-12);
  // df = 1 is the Cauchy distribution: p = 1 − 2 atan(t) / pi.
  EXPECT_NEAR(c.t.p, 1.0 - 2.0 * std::atan(7.0 / 3.0) / M_PI, 1e-12);
}

TEST(Summary, BestRunPerCaseAndGroupsByAlpha) {
  std::vector<RunRecord> rs = pairingCases();
  RunRecord retry = run("s1", 0, "reconfiguration_chomp", true, 8.0);  // a cheaper second run
  retry.key = "zz-retry";
  rs.push_back(retry);
  RunRecord other_alpha = run("s1", 0, "reconfiguration_chomp", true, 5.0);
  other_alpha.alpha = 0.75;
  other_alpha.key = "other-alpha";
  rs.push_back(other_alpha);
  const Summary s = summarize(rs);
  ASSERT_EQ(s.algorithms.size(), 3u);
  EXPECT_EQ(s.algorithms[1].runs, 6);
  EXPECT_EQ(s.algorithms[1].cases, 5);
  EXPECT_DOUBLE_EQ(s.algorithms[1].cost_mean, (8.0 + 1.0 + 20.0) / 3.0);
  EXPECT_EQ(entryName(s.algorithms[2]), "book/time_matched/alpha=0.75/reconfiguration_chomp");
  EXPECT_EQ(s.comparisons.size(), 1u);  // alpha 0.75 has no other algorithm
}

TEST(Summary, JsonIsSortedAndIndependentOfOrder) {
  std::vector<RunRecord> rs = pairingCases();
  const std::string a = toJson(summarize(rs)).dump(2);
  std::mt19937 gen(3);
  std::shuffle(rs.begin(), rs.end(), gen);
  EXPECT_EQ(toJson(summarize(rs)).dump(2), a);
  const nlohmann::json j = toJson(summarize(rs));
  EXPECT_EQ(j["schema"], 1);
  EXPECT_EQ(j["reference_algorithm"], "reconfiguration_chomp");
  const auto& g = j["groups"]["book/time_matched/alpha=0.1/pregrasp_chomp"];
  EXPECT_EQ(g["successes"], 3);
  EXPECT_EQ(g["cases"], 5);
  const auto& c =
      j["comparisons"]["book/time_matched/alpha=0.1/reconfiguration_chomp_vs_pregrasp_chomp"];
  EXPECT_EQ(c["n_common"], 2);
  EXPECT_EQ(c["df"], 1);
}

TEST(Summary, UndefinedStatisticsAreNull) {
  const Summary s = summarize({run("s1", 0, "reconfiguration_chomp", false, 0.0),
                               run("s1", 0, "startset_chomp", false, 0.0)});
  const nlohmann::json j = toJson(s);
  const auto& g = j["groups"]["book/time_matched/alpha=0.1/startset_chomp"];
  EXPECT_TRUE(g["cost_mean"].is_null());
  EXPECT_EQ(g["success_rate"], 0.0);
  const auto& c =
      j["comparisons"]["book/time_matched/alpha=0.1/reconfiguration_chomp_vs_startset_chomp"];
  EXPECT_EQ(c["n_common"], 0);
  EXPECT_TRUE(c["t"].is_null());
  EXPECT_TRUE(c["improvement_pct"].is_null());
}

}  // namespace
}  // namespace pgb::bench
