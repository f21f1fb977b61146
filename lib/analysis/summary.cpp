#include "analysis/summary.h"

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace pgb::bench {

using nlohmann::json;

namespace {

using Case = std::pair<std::string, int>;  // (scene, seed)
using BestRuns = std::map<Case, const RunRecord*>;

/// True when a is the better record of a case than b (order-independent).
bool better(const RunRecord& a, const RunRecord& b) {
  if (a.success != b.success) return a.success;
  if (a.success && a.cost.total != b.cost.total) return a.cost.total < b.cost.total;
  return a.key < b.key;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

AlgorithmSummary summarizeAlgorithm(const GroupKey& g, const std::string& algorithm, int runs,
                                    const BestRuns& best) {
  AlgorithmSummary s;
  s.group = g;
  s.algorithm = algorithm;
  s.runs = runs;
  s.cases = static_cast<int>(best.size());
  std::vector<double> costs, times, iterations, restarts;
  for (const auto& [c, r] : best) {
    if (r->success) {
      ++s.successes;
      costs.push_back(r->cost.total);
    }
    times.push_back(r->time_s);
    iterations.push_back(r->iterations);
    restarts.push_back(r->restarts);
  }
  s.success_rate = s.cases ? static_cast<double>(s.successes) / s.cases : std::nan("");
  s.wilson = wilsonInterval(s.successes, s.cases);
  s.cost_mean = mean(costs);
  s.cost_median = median(costs);
  s.time_mean_s = mean(times);
  s.time_median_s = median(times);
  s.iterations_mean = mean(iterations);
  s.iterations_median = median(iterations);
  s.restarts_mean = mean(restarts);
  return s;
}

Comparison compare(const GroupKey& g, const std::string& reference, const BestRuns& ref,
                   const std::string& other, const BestRuns& oth) {
  Comparison c;
  c.group = g;
  c.reference = reference;
  c.other = other;
  std::vector<double> ref_cost, other_cost;
  for (const auto& [k, r] : ref) {
    const auto it = oth.find(k);
    if (!r->success || it == oth.end() || !it->second->success) continue;
    ref_cost.push_back(r->cost.total);
    other_cost.push_back(it->second->cost.total);
  }
  c.n_common = static_cast<int>(ref_cost.size());
  c.reference_cost_mean = mean(ref_cost);
  c.other_cost_mean = mean(other_cost);
  c.improvement_pct = std::isfinite(c.reference_cost_mean) && c.other_cost_mean != 0.0
                          ? 100.0 * (c.other_cost_mean - c.reference_cost_mean) / c.other_cost_mean
                          : std::nan("");
  c.t = pairedT(other_cost, ref_cost);
  return c;
}

}  // namespace

std::string GroupKey::name() const {
  return std::string(pgb::toString(task)) + "/" + toString(protocol) +
         "/alpha=" + json(alpha + 0.0).dump();
}

bool GroupKey::operator<(const GroupKey& o) const {
  return std::make_tuple(static_cast<int>(task), static_cast<int>(protocol), alpha) <
         std::make_tuple(static_cast<int>(o.task), static_cast<int>(o.protocol), o.alpha);
}

Summary summarize(const std::vector<RunRecord>& records, const std::string& reference) {
  // group -> algorithm -> (record count, best run per case)
  std::map<GroupKey, std::map<std::string, std::pair<int, BestRuns>>> groups;
  for (const RunRecord& r : records) {
    auto& [count, best] = groups[GroupKey{r.task, r.protocol, r.alpha}][r.algorithm];
    ++count;
    const RunRecord*& slot = best[{r.scene, r.seed}];
    if (slot == nullptr || better(r, *slot)) slot = &r;
  }
  Summary s;
  s.reference = reference;
  s.runs = static_cast<int>(records.size());
  for (const auto& [g, algorithms] : groups) {
    for (const auto& [name, data] : algorithms) {
      s.algorithms.push_back(summarizeAlgorithm(g, name, data.first, data.second));
    }
    const auto ref = algorithms.find(reference);
    if (ref == algorithms.end()) continue;
    for (const auto& [name, data] : algorithms) {
      if (name != reference) {
        s.comparisons.push_back(compare(g, reference, ref->second.second, name, data.second));
      }
    }
  }
  return s;
}

std::string entryName(const AlgorithmSummary& a) { return a.group.name() + "/" + a.algorithm; }

std::string entryName(const Comparison& c) {
  return c.group.name() + "/" + c.reference + "_vs_" + c.other;
}

json toJson(const Summary& s) {
  json groups = json::object();
  for (const AlgorithmSummary& a : s.algorithms) {
    groups[entryName(a)] = {
        {"task", pgb::toString(a.group.task)},
        {"protocol", toString(a.group.protocol)},
        {"alpha", a.group.alpha},
        {"algorithm", a.algorithm},
        {"runs", a.runs},
        {"cases", a.cases},
        {"successes", a.successes},
        {"success_rate", number(a.success_rate)},
        {"wilson_lo", number(a.wilson.lo)},
        {"wilson_hi", number(a.wilson.hi)},
        {"cost_mean", number(a.cost_mean)},
        {"cost_median", number(a.cost_median)},
        {"time_mean_s", number(a.time_mean_s)},
        {"time_median_s", number(a.time_median_s)},
        {"iterations_mean", number(a.iterations_mean)},
        {"iterations_median", number(a.iterations_median)},
        {"restarts_mean", number(a.restarts_mean)},
    };
  }
  json comparisons = json::object();
  for (const Comparison& c : s.comparisons) {
    comparisons[entryName(c)] = {
        {"task", pgb::toString(c.group.task)},
        {"protocol", toString(c.group.protocol)},
        {"alpha", c.group.alpha},
        {"reference", c.reference},
        {"other", c.other},
        {"n_common", c.n_common},
        {"reference_cost_mean", number(c.reference_cost_mean)},
        {"other_cost_mean", number(c.other_cost_mean)},
        {"improvement_pct", number(c.improvement_pct)},
        {"mean_diff", number(c.t.mean_diff)},
        {"t", number(c.t.t)},
        {"df", c.t.df},
        {"p", number(c.t.p)},
    };
  }
  return json{{"schema", kSchemaVersion},
              {"reference_algorithm", s.reference},
              {"runs", s.runs},
              {"groups", std::move(groups)},
              {"comparisons", std::move(comparisons)}};
}

}  // namespace pgb::bench
