#include "analysis/ompl_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "analysis/outputs.h"
#include "core/error.h"
#include "records/json_input.h"
#include "records/run_log.h"

namespace pgb::bench {

using json = nlohmann::json;

namespace {

// REAL values: shortest round-trip form; undefined values are left empty (NULL in the
// database), as the grammar allows.
std::string real(double v) { return std::isfinite(v) ? json(v).dump() : ""; }

// Experiment, host and file names may not hold white space (the parser splits on it).
std::string token(const std::string& s, bool file_safe) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    const bool ok =
        file_safe ? (std::isalnum(u) || c == '.' || c == '-' || c == '_') : !std::isspace(u);
    out += ok ? c : '_';
  }
  return out.empty() ? "UNKNOWN" : out;
}

// One line of text: a value of a planner property or a line of the setup block.
std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

// Options flattened to "a.b.c" -> compact value (strings without quotes).
void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>* out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& item : j.items()) {
      flatten(item.value(), prefix.empty() ? item.key() : prefix + "." + item.key(), out);
    }
    return;
  }
  (*out)[prefix.empty() ? "options" : prefix] =
      oneLine(j.is_string() ? j.get<std::string>() : j.dump());
}

class Manifest {
 public:
  Manifest(const json& m, std::string file) : m_(m), file_(std::move(file)) {
    if (!m_.is_object()) fail("", "a JSON object", m_);
  }
  std::string string(const std::string& key) const {
    const json* v = find(m_, key);
    if (v == nullptr || !v->is_string()) fail(key, "a string", v ? *v : json());
    return v->get<std::string>();
  }
  std::string string(const std::string& key, const std::string& fallback) const {
    const json* v = find(m_, key);
    return v != nullptr && v->is_string() ? v->get<std::string>() : fallback;
  }
  /// The master seed: the top-level field the runner adds, else config.master_seed.
  std::uint64_t masterSeed() const {
    const json* v = find(m_, "master_seed");
    if (v == nullptr) v = find(config(), "master_seed");
    if (v == nullptr || !v->is_number_unsigned()) {
      fail("master_seed", "a non-negative integer", v ? *v : json());
    }
    return v->get<std::uint64_t>();
  }
  const json& config() const {
    static const json empty = json::object();
    const json* c = find(m_, "config");
    return c != nullptr && c->is_object() ? *c : empty;
  }
  const json& raw() const { return m_; }

 private:
  static const json* find(const json& j, const std::string& key) {
    if (!j.is_object()) return nullptr;
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what, const json& got) const {
    throw InputError(SourceLocation{file_, 0, 0, key},
                     "expected " + what + ", got " + (got.is_null() ? "nothing" : got.dump()));
  }
  const json& m_;
  std::string file_;
};

struct Property {
  const char* name;  ///< "<name> <TYPE>", as the log declares it
  std::string (*value)(const RunRecord&);
};

// The run properties, in the order they are written. Names follow OMPL's where the
// meaning is the same (time, solved, status); spaces become underscores in the database.
const std::vector<Property>& runProperties() {
  static const std::vector<Property> p = {
      {"time REAL", [](const RunRecord& r) { return real(r.time_s); }},
      {"solved BOOLEAN", [](const RunRecord& r) { return std::string(r.success ? "1" : "0"); }},
      {"status ENUM",
       [](const RunRecord& r) { return std::to_string(static_cast<int>(r.status)); }},
      {"seed INTEGER", [](const RunRecord& r) { return std::to_string(r.seed); }},
      {"cost REAL", [](const RunRecord& r) { return real(r.cost.total); }},
      {"transport cost REAL", [](const RunRecord& r) { return real(r.cost.transport); }},
      {"reconfiguration cost REAL",
       [](const RunRecord& r) { return real(r.cost.reconfiguration); }},
      {"iterations INTEGER", [](const RunRecord& r) { return std::to_string(r.iterations); }},
      {"restarts INTEGER", [](const RunRecord& r) { return std::to_string(r.restarts); }},
      {"optimize time REAL", [](const RunRecord& r) { return real(r.time.optimize_s); }},
      {"cost map time REAL", [](const RunRecord& r) { return real(r.time.cost_map_s); }},
      {"validate time REAL", [](const RunRecord& r) { return real(r.time.validate_s); }},
      {"grasp x REAL", [](const RunRecord& r) { return real(r.grasp_pose.x); }},
      {"grasp y REAL", [](const RunRecord& r) { return real(r.grasp_pose.y); }},
      {"grasp theta REAL", [](const RunRecord& r) { return real(r.grasp_pose.theta); }},
      {"waypoints INTEGER", [](const RunRecord& r) { return std::to_string(r.trajectory.rows()); }},
      {"push poses INTEGER", [](const RunRecord& r) { return std::to_string(r.push_path.size()); }},
  };
  return p;
}

constexpr int kStatusCount = static_cast<int>(RunStatus::Error) + 1;

struct Group {
  std::string scene;
  TaskType task = TaskType::Book;
  Protocol protocol = Protocol::Single;
  double alpha = 0.0;
  std::vector<const RunRecord*> records;
};

// The time limit of a run: the largest options.chomp.time_limit_s the runs echo, else
// the configuration's, else 0 (not stated).
double timeLimit(const Group& g, const Manifest& m) {
  double limit = -1;
  for (const RunRecord* r : g.records) {
    const json& o = r->options;
    if (o.is_object() && o.contains("chomp") && o["chomp"].is_object() &&
        o["chomp"].contains("time_limit_s") && o["chomp"]["time_limit_s"].is_number()) {
      limit = std::max(limit, o["chomp"]["time_limit_s"].get<double>());
    }
  }
  if (limit >= 0) return limit;
  const json& c = m.config();
  if (c.contains("chomp") && c["chomp"].is_object() && c["chomp"].contains("time_limit_s") &&
      c["chomp"]["time_limit_s"].is_number()) {
    return c["chomp"]["time_limit_s"].get<double>();
  }
  return 0.0;
}

// The experiment's header: version, properties, host, the setup block (how the runs were made,
// from the manifest), the limits and the status enum.
void writeHeader(std::ostream& out, const Group& g, const Manifest& m,
                 const std::string& experiment) {
  out << "pregrasp-bench version " << token(m.string("tool_version"), false) << "\n";
  out << "Experiment " << experiment << "\n";
  std::set<int> seeds;
  double total_time = 0;
  for (const RunRecord* r : g.records) {
    seeds.insert(r->seed);
    if (std::isfinite(r->time_s)) total_time += r->time_s;
  }
  std::vector<std::pair<std::string, std::string>> exp_props = {
      {"alpha REAL", real(g.alpha)}, {"cases INTEGER", std::to_string(seeds.size())}};
  const json& config = m.config();
  if (config.contains("cost_scale_per_m") && config["cost_scale_per_m"].is_number()) {
    exp_props.emplace_back("cost_scale_per_m REAL", real(config["cost_scale_per_m"].get<double>()));
  }
  out << exp_props.size() << " experiment properties\n";
  for (const auto& [name, value] : exp_props) out << name << " = " << value << "\n";

  out << "Running on " << token(m.string("host"), false) << "\n";
  out << "Starting at " << oneLine(m.string("date")) << "\n";
  out << "<<<|\n";
  out << "tool pregrasp-bench " << oneLine(m.string("tool_version")) << " (git "
      << oneLine(m.string("git_sha", "unknown")) << ")\n";
  out << "command line: " << oneLine(m.string("command_line", "")) << "\n";
  out << "scene " << g.scene << ", task " << pgb::toString(g.task) << ", protocol "
      << toString(g.protocol) << ", alpha " << real(g.alpha) << "\n";
  const json& seed_files = m.raw().contains("seed_files") ? m.raw()["seed_files"] : json::array();
  if (seed_files.is_array()) {
    for (const json& f : seed_files) {
      if (f.is_object() && f.contains("path") && f["path"].is_string()) {
        out << "seed file " << oneLine(f["path"].get<std::string>()) << " hash "
            << oneLine(f.value("hash", std::string("unknown"))) << "\n";
      }
    }
  }
  if (m.raw().contains("config_hash") && m.raw()["config_hash"].is_string()) {
    out << "config hash " << oneLine(m.raw()["config_hash"].get<std::string>()) << "\n";
  }
  out << "config " << oneLine(config.dump()) << "\n";
  out << "|>>>\n";
  const std::string cpu = m.string("cpu", "");
  if (!cpu.empty()) out << "<<<|\n" << oneLine(cpu) << "\n|>>>\n";

  out << m.masterSeed() << " is the random seed\n";
  out << real(timeLimit(g, m)) << " seconds per run\n";
  out << "0 MB per run\n";  // memory is neither limited nor measured
  out << seeds.size() << " runs per planner\n";
  out << real(total_time) << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (int s = 0; s < kStatusCount; ++s) out << "|" << toString(static_cast<RunStatus>(s));
  out << "\n";
}

// The options every run of a planner used alike.
std::map<std::string, std::string> commonProperties(const std::vector<const RunRecord*>& rs) {
  std::map<std::string, std::string> common;
  flatten(rs.front()->options, "", &common);
  for (std::size_t i = 1; i < rs.size(); ++i) {
    std::map<std::string, std::string> other;
    flatten(rs[i]->options, "", &other);
    for (auto it = common.begin(); it != common.end();) {
      const auto o = other.find(it->first);
      it = (o == other.end() || o->second != it->second) ? common.erase(it) : std::next(it);
    }
  }
  return common;
}

// Planners: the algorithms in the order they first appear; runs by seed.
void writePlanners(std::ostream& out, const Group& g) {
  std::vector<std::string> planners;
  std::map<std::string, std::vector<const RunRecord*>> runs;
  for (const RunRecord* r : g.records) {
    if (!runs.count(r->algorithm)) planners.push_back(r->algorithm);
    runs[r->algorithm].push_back(r);
  }
  out << planners.size() << " planners\n";
  for (const std::string& p : planners) {
    std::vector<const RunRecord*>& rs = runs[p];
    std::stable_sort(rs.begin(), rs.end(),
                     [](const RunRecord* a, const RunRecord* b) { return a->seed < b->seed; });
    out << token(p, false) << "\n";
    const std::map<std::string, std::string> common = commonProperties(rs);
    out << common.size() << " common properties\n";
    for (const auto& [name, value] : common) out << name << " = " << value << "\n";
    out << runProperties().size() << " properties for each run\n";
    for (const Property& prop : runProperties()) out << prop.name << "\n";
    out << rs.size() << " runs\n";
    for (const RunRecord* r : rs) {
      for (const Property& prop : runProperties()) out << prop.value(*r) << "; ";
      out << "\n";
    }
    out << ".\n";
  }
}

std::string logText(const Group& g, const Manifest& m, const std::string& experiment) {
  std::ostringstream out;
  writeHeader(out, g, m, experiment);
  writePlanners(out, g);
  return out.str();
}

}  // namespace

std::vector<OmplLog> omplLogs(const std::vector<RunRecord>& records, const json& manifest,
                              const std::string& manifest_file) {
  if (records.empty()) throw InputError("no run records to export");
  const Manifest m(manifest, manifest_file);
  std::vector<Group> groups;
  for (const RunRecord& r : records) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.scene == r.scene && g.protocol == r.protocol && g.alpha == r.alpha;
    });
    if (it == groups.end()) {
      groups.push_back(Group{r.scene, r.task, r.protocol, r.alpha, {}});
      it = std::prev(groups.end());
    }
    it->records.push_back(&r);
  }
  std::vector<OmplLog> logs;
  for (const Group& g : groups) {
    OmplLog log;
    log.scene = g.scene;
    log.protocol = g.protocol;
    log.alpha = g.alpha;
    log.experiment = token(g.scene, false) + "/" + toString(g.protocol) + "/alpha=" + real(g.alpha);
    log.text = logText(g, m, log.experiment);
    logs.push_back(std::move(log));
  }
  return logs;
}

std::vector<std::string> omplLogFiles(const std::vector<OmplLog>& logs, const std::string& out) {
  if (logs.size() == 1) return {out};
  std::string stem = out;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".log") == 0) {
    stem.resize(stem.size() - 4);
  }
  std::vector<std::string> files;
  for (const OmplLog& l : logs) {
    files.push_back(stem + "_" + token(l.scene, true) + "_" + toString(l.protocol) + "_alpha" +
                    token(real(l.alpha), true) + ".log");
  }
  return files;
}

std::vector<std::string> exportOmpl(const std::string& dir, const std::string& out) {
  namespace fs = std::filesystem;
  const std::string manifest_file = (fs::path(dir) / "manifest.json").string();
  const std::string log_file = (fs::path(dir) / "runs.jsonl").string();
  const RunLogContents contents = readRunLog(log_file);
  if (contents.records.empty()) {
    throw InputError(SourceLocation{log_file, 0, 0, ""},
                     "expected at least one run record, got none");
  }
  const json manifest = loadJsonFile(manifest_file);
  const std::vector<OmplLog> logs = omplLogs(contents.records, manifest, manifest_file);
  const std::vector<std::string> files = omplLogFiles(logs, out);
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const fs::path parent = fs::path(files[i]).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    writeFileAtomic(files[i], logs[i].text);
  }
  return files;
}

}  // namespace pgb::bench
