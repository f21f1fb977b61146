#include "analysis/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>

#include "core/error.h"
#include "core/input_file.h"
#include "records/json_input.h"
#include "records/record.h"
#include "scene/yaml_reader.h"

namespace pgb::bench {

using nlohmann::json;

namespace {

struct Stat {
  const char* section;  // "groups" or "comparisons"
  const char* name;
  bool relative;
  double CheckTolerances::*tolerance;
};

const Stat kStats[] = {
    {"groups", "cases", false, &CheckTolerances::cases},
    {"groups", "success_rate", false, &CheckTolerances::success_rate},
    {"groups", "cost_mean", true, &CheckTolerances::cost_mean},
    {"groups", "cost_median", true, &CheckTolerances::cost_median},
    {"groups", "iterations_mean", true, &CheckTolerances::iterations_mean},
    {"comparisons", "improvement_pct", false, &CheckTolerances::improvement_pct},
};

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string format(const json& v) { return v.is_null() ? "null" : format(v.get<double>()); }

std::string describe(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& msg) {
  throw InputError(SourceLocation{file, 0, 0, key}, msg);
}

}  // namespace

CheckTolerances loadTolerances(const std::string& path) {
  const YamlNode root = YamlNode::load(path);
  CheckTolerances t;
  if (root.isNull()) return t;
  if (!root.isMap()) root.fail("a map of tolerances");
  std::vector<std::string> allowed;
  for (const Stat& s : kStats) allowed.push_back(s.name);
  root.checkKeys(allowed);
  for (const Stat& s : kStats) {
    if (const auto node = root.find(s.name)) {
      const double v = node->number();
      if (v < 0) node->fail("a number >= 0");
      t.*s.tolerance = v;
    }
  }
  return t;
}

json loadSummary(const std::string& path) { return parseSummary(readInputFile(path), path); }

json parseSummary(std::string_view text, const std::string& path) {
  const json j = parseJsonFile(text, path);
  if (!j.is_object()) bad(path, "", "expected a JSON object, got " + describe(j));
  if (!j.contains("schema") || j["schema"] != json(kSchemaVersion)) {
    bad(path, "schema",
        "expected schema version 1, got " +
            (j.contains("schema") ? describe(j["schema"]) : "nothing"));
  }
  for (const char* section : {"groups", "comparisons"}) {
    if (!j.contains(section) || !j[section].is_object()) {
      bad(path, section, "expected an object of entries");
    }
    for (const auto& entry : j[section].items()) {
      const std::string key = std::string(section) + "." + entry.key();
      if (!entry.value().is_object()) bad(path, key, "expected an object");
      for (const Stat& s : kStats) {
        if (std::string(s.section) != section) continue;
        const json* v = entry.value().contains(s.name) ? &entry.value()[s.name] : nullptr;
        if (v == nullptr || !(v->is_null() || v->is_number())) {
          bad(path, key + "." + s.name,
              "expected a number or null, got " + (v ? describe(*v) : std::string("nothing")));
        }
        // What no summary can hold: a malformed file, not a regression.
        if (v->is_number()) {
          const double x = v->get<double>();
          const std::string name = s.name;
          if (name == "cases" && !(x >= 0 && x == std::floor(x)))
            bad(path, key + "." + s.name, "expected a whole number >= 0, got " + describe(*v));
          if (name == "success_rate" && !(x >= 0 && x <= 1))
            bad(path, key + "." + s.name, "expected a number in [0, 1], got " + describe(*v));
        }
      }
    }
  }
  return j;
}

CheckReport checkSummary(const json& got, const std::string& got_file, const json& baseline,
                         const std::string& baseline_file, const CheckTolerances& tolerances) {
  // Entries on one side only: the two summaries do not describe the same experiment.
  std::string missing;
  for (const char* section : {"groups", "comparisons"}) {
    for (const auto& e : baseline[section].items()) {
      if (!got[section].contains(e.key())) {
        missing += std::string("\n  ") + section + " entry '" + e.key() + "' is in " +
                   baseline_file + " but missing from " + got_file;
      }
    }
    for (const auto& e : got[section].items()) {
      if (!baseline[section].contains(e.key())) {
        missing += std::string("\n  ") + section + " entry '" + e.key() + "' is in " + got_file +
                   " but missing from " + baseline_file;
      }
    }
  }
  if (!missing.empty()) throw InputError("the summaries have different entries:" + missing);

  CheckReport report;
  for (const char* section : {"groups", "comparisons"}) {
    for (const auto& e : baseline[section].items()) {
      const json& now = got[section][e.key()];
      for (const Stat& s : kStats) {
        if (std::string(s.section) != section) continue;
        const json& b = e.value()[s.name];
        const json& g = now[s.name];
        ++report.compared;
        const double tol = tolerances.*s.tolerance;
        const std::string tol_text =
            s.relative ? format(100.0 * tol) + "% (relative)" : format(tol) + " (absolute)";
        bool ok = b.is_null() && g.is_null();
        if (!b.is_null() && !g.is_null()) {
          const double bv = b.get<double>(), gv = g.get<double>();
          const double allowed = s.relative ? tol * std::fabs(bv) : tol;
          // The slack keeps a difference equal to the tolerance from failing by rounding.
          ok = std::fabs(gv - bv) <= allowed + 1e-9 * std::max(1.0, allowed);
        }
        if (!ok) {
          report.violations.push_back(e.key() + ": " + s.name + ": baseline " + format(b) +
                                      ", got " + format(g) + ", tolerance ±" + tol_text);
        }
      }
    }
  }
  return report;
}

int runCheck(const std::string& summary_path, const std::string& baseline_path,
             const std::string& tolerances_path, std::ostream& out, std::ostream& err) {
  try {
    const CheckTolerances tolerances =
        tolerances_path.empty() ? CheckTolerances{} : loadTolerances(tolerances_path);
    const json got = loadSummary(summary_path);
    const json baseline = loadSummary(baseline_path);
    const CheckReport report = checkSummary(got, summary_path, baseline, baseline_path, tolerances);
    for (const std::string& v : report.violations) out << v << "\n";
    out << "check: " << report.compared << " statistics compared, " << report.violations.size()
        << " outside tolerance\n";
    return report.violations.empty() ? kExitOk : kExitCheckFailed;
  } catch (const InputError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace pgb::bench
