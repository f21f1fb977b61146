// Regression check of a summary.json against a baseline summary.json (`pregrasp-bench
// check`). Compares success rates, costs and iteration counts within tolerances; timings
// depend on the machine and are never compared. lib/records/README.md "Check".
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace pgb::bench {

/// Allowed differences from the baseline. A difference equal to the tolerance passes.
struct CheckTolerances {
  double cases = 0.0;             ///< groups: case count, absolute
  double success_rate = 0.10;     ///< groups: absolute (0.10 = 10 percentage points)
  double cost_mean = 0.10;        ///< groups: relative to the baseline's value
  double cost_median = 0.10;      ///< groups: relative
  double iterations_mean = 0.15;  ///< groups: relative
  double improvement_pct = 10.0;  ///< comparisons: absolute, in percentage points
};

/// Reads a tolerances YAML file: a map with any of the keys of CheckTolerances, each a number
/// >= 0; keys left out keep their defaults; an empty file keeps all. Unknown keys and bad values
/// are InputErrors naming file, line and key.
CheckTolerances loadTolerances(const std::string& path);

/// Reads a summary.json and checks its shape (schema 1, "groups" and "comparisons" objects
/// whose entries hold the compared statistics as numbers or null). InputError otherwise.
nlohmann::json loadSummary(const std::string& path);
/// As loadSummary, of a summary's text; `path` goes into messages only. Nesting deeper than
/// kMaxJsonDepth (records/json_input.h) is an InputError too.
nlohmann::json parseSummary(std::string_view text, const std::string& path);

struct CheckReport {
  int compared = 0;                     ///< statistics compared
  std::vector<std::string> violations;  ///< "<entry>: <stat>: baseline X, got Y, tolerance Z"
};

/// Compares `got` with `baseline` (both as returned by loadSummary(); the file names only go
/// into messages). An entry present on one side only is an InputError naming the entry and the
/// side it is missing from.
CheckReport checkSummary(const nlohmann::json& got, const std::string& got_file,
                         const nlohmann::json& baseline, const std::string& baseline_file,
                         const CheckTolerances& tolerances);

/// The whole command: prints each violation and a last line to `out`, errors to `err`, and
/// returns 0 (within tolerance), 1 (a violation) or 2 (malformed file, missing entry).
/// `tolerances_path` empty: the defaults.
int runCheck(const std::string& summary_path, const std::string& baseline_path,
             const std::string& tolerances_path, std::ostream& out, std::ostream& err);

}  // namespace pgb::bench
