#include "batch/merge.h"

#include <filesystem>
#include <map>
#include <set>

#include "analysis/outputs.h"
#include "analysis/summary.h"
#include "batch/batch.h"
#include "core/error.h"
#include "records/json_input.h"
#include "records/run_dir.h"
#include "records/run_log.h"

namespace pgb::bench {

using nlohmann::json;

namespace {

struct Part {
  std::string dir, manifest_path;
  json manifest;
  RunLogContents log;
};

json readManifest(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(SourceLocation{path, 0, 0, ""},
                     "cannot read the manifest (merge needs the manifest.json of each directory)");
  json m = loadJsonFile(path);
  if (!m.is_object()) throw InputError(SourceLocation{path, 0, 0, ""}, "expected a JSON object");
  return m;
}

std::string fieldText(const json& m, const char* field) {
  if (!m.contains(field)) return "(none)";
  return m[field].is_string() ? m[field].get<std::string>() : m[field].dump();
}

// (index, count) of a manifest's shard; {0, 1} when it was not sharded.
std::pair<int, int> shardOf(const json& m) {
  if (m.contains("shard") && m["shard"].is_object() && m["shard"].contains("index") &&
      m["shard"].contains("count") && m["shard"]["index"].is_number_integer() &&
      m["shard"]["count"].is_number_integer())
    return {m["shard"]["index"].get<int>(), m["shard"]["count"].get<int>()};
  return {0, 1};
}

std::string describe(const RunRecord& r) {
  return r.scene + " seed " + std::to_string(r.seed) + " " + r.algorithm + " alpha " +
         formatNumber(r.alpha);
}

}  // namespace

json withoutTimings(const RunRecord& r) {
  json j = toJson(r);
  j.erase("time_s");
  j.erase("time");
  return j;
}

namespace {

std::vector<Part> readParts(const std::vector<std::string>& dirs, std::ostream& report) {
  std::vector<Part> parts;
  for (const std::string& dir : dirs) {
    Part p;
    p.dir = dir;
    p.manifest_path = (std::filesystem::path(dir) / "manifest.json").string();
    p.manifest = readManifest(p.manifest_path);
    p.log = readRunLog((std::filesystem::path(dir) / "runs.jsonl").string());
    for (const std::string& w : p.log.warnings) report << "warning: " << w << "\n";
    parts.push_back(std::move(p));
  }
  return parts;
}

// One configuration, one build, the same scenes.
void requireSameInputs(const std::vector<Part>& parts) {
  const Part& first = parts.front();
  for (const Part& p : parts) {
    for (const char* field : {"tool", "schema", "tool_version", "git_sha", "config_hash"}) {
      if (fieldText(p.manifest, field) == fieldText(first.manifest, field)) continue;
      throw InputError(SourceLocation{p.manifest_path, 0, 0, ""},
                       std::string(field) + " " + fieldText(p.manifest, field) + " differs from " +
                           fieldText(first.manifest, field) + " in " + first.manifest_path +
                           ": runs of different configurations or builds cannot be merged");
    }
    if (!first.manifest.contains("scene_files") && !p.manifest.contains("scene_files")) continue;
    const std::vector<std::string> scenes = sceneDifferences(first.manifest, p.manifest);
    if (!scenes.empty() || !first.manifest.contains("scene_files") ||
        !p.manifest.contains("scene_files"))
      throw InputError(SourceLocation{p.manifest_path, 0, 0, "scene_files"},
                       "the scenes differ from those of " + first.manifest_path +
                           (scenes.empty() ? std::string(" (one manifest does not list them)")
                                           : ": " + scenes[0]) +
                           ": runs of different scenes cannot be merged");
  }
}

// Shards given, missing and repeated.
void checkShards(const std::vector<Part>& parts, MergeResult& out, std::ostream& report) {
  std::map<int, std::set<int>> shards_by_count;  // count -> indices given
  std::map<std::pair<int, int>, int> times_given;
  for (const Part& p : parts) {
    const auto [index, count] = shardOf(p.manifest);
    shards_by_count[count].insert(index);
    ++times_given[{index, count}];
  }
  for (const auto& [count, indices] : shards_by_count) {
    for (int i = 0; i < count; ++i)
      if (!indices.count(i))
        out.missing_shards.push_back(std::to_string(i) + "/" + std::to_string(count));
  }
  if (shards_by_count.size() > 1)
    report << "warning: the directories were sharded differently (shard counts";
  if (shards_by_count.size() > 1) {
    for (const auto& item : shards_by_count) report << " " << item.first;
    report << "); duplicates and missing runs below say what overlaps\n";
  }
  for (const auto& [shard, n] : times_given) {
    if (n > 1)
      report << "warning: shard " << shard.first << "/" << shard.second << " is given " << n
             << " times\n";
  }
}

// Records, first directory first; a key seen again is a duplicate. Returns where each key's
// record is in out.records.
std::map<std::string, std::size_t> collectRecords(const std::vector<Part>& parts, MergeResult& out,
                                                  std::ostream& report) {
  std::map<std::string, std::size_t> where;  // key -> index into out.records
  std::vector<std::string> from;             // directory of each kept record
  int shown = 0;
  for (const Part& p : parts) {
    const auto [index, count] = shardOf(p.manifest);
    int expected = -1;
    std::set<std::string> expected_keys;
    if (p.manifest.contains("expected_cases") && p.manifest["expected_cases"].is_array()) {
      expected = 0;
      for (const json& c : p.manifest["expected_cases"]) {
        expected += static_cast<int>(c["keys"].size());
        for (const json& k : c["keys"]) expected_keys.insert(k.get<std::string>());
      }
    }
    // Only the directory's own batch: a record appended from elsewhere would enter the summary.
    for (std::size_t i = 0; expected >= 0 && i < p.log.records.size(); ++i) {
      const RunRecord& r = p.log.records[i];
      if (expected_keys.count(r.key) != 0) continue;
      throw InputError(
          SourceLocation{(std::filesystem::path(p.dir) / "runs.jsonl").string(), p.log.lines[i], 0,
                         ""},
          "expected a run of this directory's batch (its manifest's expected_cases), got key " +
              r.key + " (" + describe(r) + "): a run of another batch");
    }
    report << p.dir << ": shard " << index << "/" << count << ", " << p.log.records.size()
           << " runs";
    if (expected >= 0) report << " of " << expected << " expected";
    if (p.manifest.contains("complete") && p.manifest["complete"] == false)
      report << " (the run was interrupted)";
    report << "\n";
    for (const RunRecord& r : p.log.records) {
      const auto found = where.find(r.key);
      if (found == where.end()) {
        where.emplace(r.key, out.records.size());
        out.records.push_back(r);
        from.push_back(p.dir);
        continue;
      }
      ++out.duplicates;
      const bool same = withoutTimings(out.records[found->second]) == withoutTimings(r);
      if (!same) ++out.conflicting;
      if (shown++ < 10)
        report << (same ? "duplicate: " : "conflicting duplicate: ") << r.key << " (" << describe(r)
               << ") in " << from[found->second] << " and " << p.dir
               << (same ? ", the same but for timings; keeping the first"
                        : ": the records differ; keeping the first")
               << "\n";
    }
  }
  if (shown > 10) report << "... " << shown - 10 << " more duplicates\n";

  return where;
}

// Expected runs: the union of the manifests' expected cases (when every one has them), and
// the missing ones; returns the expected cases, empty and *known false when not known.
json countExpected(const std::vector<Part>& parts, const std::map<std::string, std::size_t>& where,
                   MergeResult& out, bool& known_out, std::ostream& report) {
  json expected_cases = json::array();
  bool known = true;
  std::set<std::string> expected_keys;
  for (const Part& p : parts) {
    if (!p.manifest.contains("expected_cases") || !p.manifest["expected_cases"].is_array()) {
      known = false;
      continue;
    }
    for (const json& c : p.manifest["expected_cases"]) {
      bool fresh = false;
      for (const json& k : c["keys"]) fresh |= expected_keys.insert(k.get<std::string>()).second;
      if (fresh) expected_cases.push_back(c);
    }
  }
  // Runs of the whole batch (every shard), when the manifests say so and agree.
  int batch_runs = -1;
  for (const Part& p : parts) {
    const int n = p.manifest.contains("batch_runs") && p.manifest["batch_runs"].is_number_integer()
                      ? p.manifest["batch_runs"].get<int>()
                      : -1;
    if (&p == &parts.front()) batch_runs = n;
    if (n != batch_runs) batch_runs = -1;
  }
  if (known) {
    out.expected = static_cast<int>(expected_keys.size());
    int listed = 0;
    for (const json& c : expected_cases) {
      for (const json& k : c["keys"]) {
        if (where.count(k.get<std::string>())) continue;
        ++out.missing;
        if (listed++ < 10)
          report << "missing: " << k.get<std::string>() << " (" << c["scene"].get<std::string>()
                 << " seed " << c["seed"] << " alpha " << c["alpha"] << ")\n";
      }
    }
    if (listed > 10) report << "... " << listed - 10 << " more missing runs\n";
    // Runs of shards that no directory holds: counted, not named.
    if (batch_runs > out.expected) {
      out.missing += batch_runs - out.expected;
      out.expected = batch_runs;
    }
  } else {
    report << "note: a manifest without expected_cases (an older run directory): missing runs "
              "cannot be told\n";
  }
  for (const std::string& s : out.missing_shards)
    report << "missing: shard " << s << " (none of the directories holds it)\n";

  known_out = known;
  return expected_cases;
}

// The records in the batch's order: the first manifest's algorithm order.
void sortMerged(const Part& first, MergeResult& out) {
  std::vector<std::string> algorithms;
  if (first.manifest.contains("algorithm_order") && first.manifest["algorithm_order"].is_array())
    for (const json& a : first.manifest["algorithm_order"])
      algorithms.push_back(a.get<std::string>());
  else if (first.manifest.contains("config") && first.manifest["config"].contains("algorithms"))
    for (const json& a : first.manifest["config"]["algorithms"])
      algorithms.push_back(a.get<std::string>());
  sortRecords(out.records, algorithms);
}

// The merged manifest: the first one's, with the merge's command line and date, and where
// the runs came from.
json mergedManifest(const std::vector<Part>& parts, const std::vector<std::string>& command_line,
                    json expected_cases, bool known, const MergeResult& out) {
  const Part& first = parts.front();
  json m = first.manifest;
  json merged_from = json::array();
  for (const Part& p : parts) {
    const auto [index, count] = shardOf(p.manifest);
    merged_from.push_back({{"dir", p.dir},
                           {"shard", {{"index", index}, {"count", count}}},
                           {"runs", p.log.records.size()},
                           {"host", p.manifest.value("host", "")},
                           {"date", p.manifest.value("date", "")},
                           {"command_line", p.manifest.value("command_line", "")}});
  }
  std::string joined;
  for (const std::string& a : command_line) joined += (joined.empty() ? "" : " ") + a;
  m["date"] = utcNow("%Y-%m-%dT%H:%M:%SZ");
  m["command_line"] = joined;
  m["argv"] = command_line;
  m["merged_from"] = std::move(merged_from);
  m.erase("jobs");
  m["shard"] = {{"index", 0}, {"count", 1}};
  if (known)
    m["expected_cases"] = std::move(expected_cases);
  else
    m.erase("expected_cases");
  m["complete"] = known && out.complete();
  return m;
}

}  // namespace

MergeResult mergeRunDirs(const std::vector<std::string>& dirs,
                         const std::vector<std::string>& command_line, std::ostream& report) {
  if (dirs.empty()) throw InputError("merge: expected at least one run directory");
  const std::vector<Part> parts = readParts(dirs, report);
  requireSameInputs(parts);
  MergeResult out;
  checkShards(parts, out, report);
  const std::map<std::string, std::size_t> where = collectRecords(parts, out, report);
  bool known = false;
  json expected_cases = countExpected(parts, where, out, known, report);
  sortMerged(parts.front(), out);
  out.manifest = mergedManifest(parts, command_line, std::move(expected_cases), known, out);
  report << "merged: " << out.records.size() << " runs";
  if (out.expected >= 0)
    report << " of " << out.expected << " expected, " << out.missing << " missing";
  report << ", " << out.duplicates << " duplicates (" << out.conflicting << " conflicting)\n";
  return out;
}

void writeMerged(const std::string& dir, const MergeResult& merged) {
  const auto log_path = std::filesystem::path(dir) / "runs.jsonl";
  if (std::filesystem::exists(log_path))
    throw InputError(SourceLocation{log_path.string(), 0, 0, ""},
                     "already exists: merge writes a new run directory");
  createOutputDir(dir, "--out");
  std::string lines;
  for (const RunRecord& r : merged.records)
    lines += toJson(r).dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  writeFileAtomic(log_path.string(), lines);
  writeManifest(dir, merged.manifest);
  writeRunsCsv(dir, merged.records);
  writeSummary(dir, summarize(merged.records));
  writeDrillTraces(dir, merged.records);
}

}  // namespace pgb::bench
