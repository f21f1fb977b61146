// summary.json: per (task, protocol, alpha, algorithm) success and cost statistics, and per
// (task, protocol, alpha) the paired comparison of the reference algorithm (Reconfiguration
// CHOMP) against every other one (paper §VI, H1). Definitions: lib/records/README.md "Summary".
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/statistics.h"
#include "records/record.h"

namespace pgb::bench {

/// toString(Algorithm::ReconfigurationChomp) (records/algorithm.h).
inline constexpr const char* kReferenceAlgorithm = "reconfiguration_chomp";

/// Runs are grouped by task, protocol and alpha; ordered by task, protocol (enum order), alpha.
struct GroupKey {
  TaskType task = TaskType::Book;
  Protocol protocol = Protocol::Single;
  double alpha = 0.0;
  /// "book/time_matched/alpha=0.5".
  std::string name() const;
  bool operator<(const GroupKey& o) const;
};

/// One algorithm in one group. A case is (scene, seed); each case counts once, by its best
/// run (a success with the lowest total cost, else a failure; ties go to the smaller key).
struct AlgorithmSummary {
  GroupKey group;
  std::string algorithm;
  int runs = 0;       ///< records
  int cases = 0;      ///< distinct (scene, seed)
  int successes = 0;  ///< cases whose best run succeeded
  double success_rate = 0.0;
  Interval wilson;         ///< Wilson 95% interval of success_rate
  double cost_mean = 0.0;  ///< total cost over the successful cases; NaN without any
  double cost_median = 0.0;
  double time_mean_s = 0.0;  ///< time_s over every case
  double time_median_s = 0.0;
  double iterations_mean = 0.0;  ///< over every case
  double iterations_median = 0.0;
  double restarts_mean = 0.0;
};

/// reference against other on the cases of one group where both succeed.
struct Comparison {
  GroupKey group;
  std::string reference;
  std::string other;
  int n_common = 0;
  double reference_cost_mean = 0.0;
  double other_cost_mean = 0.0;
  /// 100 (other − reference) / other: positive when the reference is cheaper.
  double improvement_pct = 0.0;
  PairedT t;  ///< of other − reference (positive: the reference is cheaper), as the paper
};

struct Summary {
  std::string reference = kReferenceAlgorithm;
  int runs = 0;
  std::vector<AlgorithmSummary> algorithms;  ///< by group, then algorithm name
  std::vector<Comparison> comparisons;       ///< by group, then other's name
};

/// Statistics of the records; independent of their order.
Summary summarize(const std::vector<RunRecord>& records,
                  const std::string& reference = kReferenceAlgorithm);

/// Name of an algorithm's entry in summary.json: "<group>/<algorithm>".
std::string entryName(const AlgorithmSummary& a);
/// Name of a comparison's entry: "<group>/<reference>_vs_<other>".
std::string entryName(const Comparison& c);

/// summary.json (schema 1): {"schema", "reference_algorithm", "runs", "groups": {name: ...},
/// "comparisons": {name: ...}}, keys sorted, undefined numbers as null.
nlohmann::json toJson(const Summary& s);

}  // namespace pgb::bench
