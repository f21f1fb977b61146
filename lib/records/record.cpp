#include "records/record.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"
#include "core/rng.h"

namespace pgb::bench {

using nlohmann::json;

namespace {

constexpr const char* kProtocolNames[] = {"single", "time_matched", "alpha_sweep",
                                          "equal_iterations"};
constexpr const char* kStatusNames[] = {"ok",        "collision",   "joint_limits", "constraint",
                                        "goal",      "unreachable", "push_arm",     "torque",
                                        "numerical", "timeout",     "error"};
constexpr int kStatusCount = static_cast<int>(sizeof kStatusNames / sizeof kStatusNames[0]);

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// Compact rendering of a value for messages, at most about 60 characters.
std::string describe(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

/// Field checks of one record; every failure names the field's key path.
class Reader {
 public:
  Reader(const std::string& file, int line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(SourceLocation{file_, line_, 0, key}, message);
  }
  [[noreturn]] void expected(const std::string& key, const std::string& what,
                             const json& got) const {
    fail(key, "expected " + what + ", got " + describe(got));
  }

  /// The object's fields must be exactly `names`.
  void checkFields(const json& obj, const std::string& prefix,
                   const std::vector<std::string>& names,
                   const std::vector<std::string>& optional = {}) const {
    const std::string where = prefix.empty() ? "record" : prefix;
    if (!obj.is_object()) expected(where, "a JSON object", obj);
    std::set<std::string> allowed(names.begin(), names.end());
    allowed.insert(optional.begin(), optional.end());
    for (const auto& item : obj.items()) {
      if (!allowed.count(item.key())) fail(join(prefix, item.key()), "unknown field");
    }
    for (const std::string& n : names) {
      if (!obj.contains(n)) fail(join(prefix, n), "missing field");
    }
  }

  static std::string join(const std::string& prefix, const std::string& name) {
    return prefix.empty() ? name : prefix + "." + name;
  }

  std::string string(const json& v, const std::string& key, bool allow_empty) const {
    if (!v.is_string()) expected(key, "a string", v);
    std::string s = v.get<std::string>();
    if (!allow_empty && s.empty()) expected(key, "a non-empty string", v);
    return s;
  }
  int integer(const json& v, const std::string& key, long long lo) const {
    if (!v.is_number_integer()) expected(key, "an integer", v);
    if (v.is_number_unsigned() ? v.get<unsigned long long>() > 2147483647ull
                               : v.get<long long>() < lo || v.get<long long>() > 2147483647ll) {
      expected(key, "an integer in [" + std::to_string(lo) + ", 2147483647]", v);
    }
    return static_cast<int>(v.get<long long>());
  }
  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) expected(key, "a number", v);
    return v.get<double>();
  }
  double nonNegative(const json& v, const std::string& key) const {
    const double x = number(v, key);
    if (x < 0) expected(key, "a number >= 0", v);
    return x;
  }
  /// null reads as NaN.
  double numberOrNull(const json& v, const std::string& key, bool non_negative) const {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number() || (non_negative && v.get<double>() < 0)) {
      expected(key, non_negative ? "a number >= 0 or null" : "a number or null", v);
    }
    return v.get<double>();
  }

 private:
  const std::string& file_;
  int line_;
};

}  // namespace

const char* toString(Protocol p) { return kProtocolNames[static_cast<int>(p)]; }
const char* toString(RunStatus s) { return kStatusNames[static_cast<int>(s)]; }

std::optional<Protocol> protocolFromString(std::string_view s) {
  for (int i = 0; i < 4; ++i) {
    if (s == kProtocolNames[i]) return static_cast<Protocol>(i);
  }
  return std::nullopt;
}

std::optional<RunStatus> statusFromString(std::string_view s) {
  for (int i = 0; i < kStatusCount; ++i) {
    if (s == kStatusNames[i]) return static_cast<RunStatus>(i);
  }
  return std::nullopt;
}

std::optional<TaskType> taskFromString(std::string_view s) {
  if (s == "book") return TaskType::Book;
  if (s == "drill") return TaskType::Drill;
  return std::nullopt;
}

json toJson(const RunRecord& r) {
  json traj = json::array();
  for (Eigen::Index i = 0; i < r.trajectory.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index k = 0; k < r.trajectory.cols(); ++k) row.push_back(r.trajectory(i, k));
    traj.push_back(std::move(row));
  }
  json push = json::array();
  for (const Pose2& p : r.push_path) push.push_back({p.x, p.y, p.theta});
  json j{
      {"schema", kSchemaVersion},
      {"key", r.key},
      {"scene", r.scene},
      {"task", pgb::toString(r.task)},
      {"seed", r.seed},
      {"algorithm", r.algorithm},
      {"protocol", toString(r.protocol)},
      {"alpha", r.alpha},
      {"success", r.success},
      {"status", toString(r.status)},
      {"message", r.message},
      {"cost",
       {{"total", finiteOrNull(r.cost.total)},
        {"transport", finiteOrNull(r.cost.transport)},
        {"reconfiguration", finiteOrNull(r.cost.reconfiguration)}}},
      {"grasp_pose", {{"x", r.grasp_pose.x}, {"y", r.grasp_pose.y}, {"theta", r.grasp_pose.theta}}},
      {"trajectory", std::move(traj)},
      {"push_path", std::move(push)},
      {"iterations", r.iterations},
      {"time_s", r.time_s},
      {"restarts", r.restarts},
      {"time",
       {{"optimize_s", finiteOrNull(r.time.optimize_s)},
        {"cost_map_s", finiteOrNull(r.time.cost_map_s)},
        {"validate_s", finiteOrNull(r.time.validate_s)}}},
      {"options", r.options},
  };
  if (!r.drill.is_null()) j["drill"] = r.drill;
  if (r.optimizer) {
    const OptimizerTrace& o = *r.optimizer;
    j["optimizer"] = {{"converged", o.converged},
                      {"objective_seed", finiteOrNull(o.objective_seed)},
                      {"objective", finiteOrNull(o.objective)},
                      {"objective_min", finiteOrNull(o.objective_min)},
                      {"rises", o.rises},
                      {"backtracks", o.backtracks},
                      {"recoveries", o.recoveries},
                      {"restarts", o.restarts}};
  }
  return j;
}

namespace {

// recordFromJson's parts, in the order the fields are checked.
void readIdentity(const Reader& in, const json& j, RunRecord& r) {
  r.key = in.string(j["key"], "key", false);
  r.scene = in.string(j["scene"], "scene", false);
  if (r.scene.find('/') != std::string::npos)
    in.expected("scene", "a scene name without '/' (it names files)", j["scene"]);
  const auto task = taskFromString(in.string(j["task"], "task", false));
  if (!task) in.expected("task", "\"book\" or \"drill\"", j["task"]);
  r.task = *task;
  r.seed = in.integer(j["seed"], "seed", -2147483647ll - 1);
  r.algorithm = in.string(j["algorithm"], "algorithm", false);
  const auto protocol = protocolFromString(in.string(j["protocol"], "protocol", false));
  if (!protocol) {
    in.expected("protocol", "one of single, time_matched, alpha_sweep, equal_iterations",
                j["protocol"]);
  }
  r.protocol = *protocol;
  r.alpha = in.number(j["alpha"], "alpha");
  if (!(r.alpha >= 0.0 && r.alpha <= 1.0)) in.expected("alpha", "a number in [0, 1]", j["alpha"]);
}

void readOutcome(const Reader& in, const json& j, RunRecord& r) {
  if (!j["success"].is_boolean()) in.expected("success", "true or false", j["success"]);
  r.success = j["success"].get<bool>();
  const auto status = statusFromString(in.string(j["status"], "status", false));
  if (!status) {
    in.expected("status",
                "one of ok, collision, joint_limits, constraint, goal, unreachable, push_arm, "
                "torque, numerical, timeout, error",
                j["status"]);
  }
  r.status = *status;
  if (r.success != (r.status == RunStatus::Ok)) {
    in.fail("status", std::string("\"") + toString(r.status) + "\" contradicts success = " +
                          (r.success ? "true" : "false") + " (\"ok\" if and only if success)");
  }
  r.message = in.string(j["message"], "message", true);

  const json& cost = j["cost"];
  in.checkFields(cost, "cost", {"total", "transport", "reconfiguration"});
  r.cost.total = in.numberOrNull(cost["total"], "cost.total", false);
  r.cost.transport = in.numberOrNull(cost["transport"], "cost.transport", false);
  r.cost.reconfiguration = in.numberOrNull(cost["reconfiguration"], "cost.reconfiguration", false);
  if (r.success && !std::isfinite(r.cost.total)) {
    in.fail("cost.total", "a successful run needs a total cost, got null");
  }
}

// The grasp pose, the trajectory and the push path.
void readPaths(const Reader& in, const json& j, RunRecord& r) {
  const json& g = j["grasp_pose"];
  in.checkFields(g, "grasp_pose", {"x", "y", "theta"});
  r.grasp_pose = {in.number(g["x"], "grasp_pose.x"), in.number(g["y"], "grasp_pose.y"),
                  in.number(g["theta"], "grasp_pose.theta")};

  const json& traj = j["trajectory"];
  if (!traj.is_array()) in.expected("trajectory", "a list of joint lists", traj);
  if (!traj.empty()) {
    const std::size_t dof = traj[0].is_array() ? traj[0].size() : 0;
    r.trajectory.resize(static_cast<Eigen::Index>(traj.size()), static_cast<Eigen::Index>(dof));
    for (std::size_t i = 0; i < traj.size(); ++i) {
      const std::string key = "trajectory[" + std::to_string(i) + "]";
      if (!traj[i].is_array() || traj[i].empty() || traj[i].size() != dof) {
        in.expected(key, "a list of " + std::to_string(dof == 0 ? 1 : dof) + " joint values",
                    traj[i]);
      }
      for (std::size_t k = 0; k < dof; ++k) {
        r.trajectory(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
            in.number(traj[i][k], key + "[" + std::to_string(k) + "]");
      }
    }
  }

  const json& push = j["push_path"];
  if (!push.is_array()) in.expected("push_path", "a list of [x, y, theta]", push);
  for (std::size_t i = 0; i < push.size(); ++i) {
    const std::string key = "push_path[" + std::to_string(i) + "]";
    const json& p = push[i];
    if (!p.is_array() || p.size() != 3) in.expected(key, "[x, y, theta]", p);
    r.push_path.push_back(
        {in.number(p[0], key + "[0]"), in.number(p[1], key + "[1]"), in.number(p[2], key + "[2]")});
  }
}

// Iterations, restarts, times, options and the drill's trace.
void readEffort(const Reader& in, const json& j, RunRecord& r) {
  r.iterations = in.integer(j["iterations"], "iterations", 0);
  r.time_s = in.nonNegative(j["time_s"], "time_s");
  r.restarts = in.integer(j["restarts"], "restarts", 0);
  const json& t = j["time"];
  in.checkFields(t, "time", {"optimize_s", "cost_map_s", "validate_s"});
  r.time.optimize_s = in.numberOrNull(t["optimize_s"], "time.optimize_s", true);
  r.time.cost_map_s = in.numberOrNull(t["cost_map_s"], "time.cost_map_s", true);
  r.time.validate_s = in.numberOrNull(t["validate_s"], "time.validate_s", true);
  if (!j["options"].is_object()) in.expected("options", "a JSON object", j["options"]);
  r.options = j["options"];
  if (j.contains("drill")) {
    if (!j["drill"].is_object()) in.expected("drill", "a JSON object", j["drill"]);
    r.drill = j["drill"];
  }
}

OptimizerTrace readOptimizer(const Reader& in, const json& o) {
  in.checkFields(
      o, "optimizer",
      {"converged", "objective_seed", "objective", "objective_min", "rises", "backtracks"},
      {"recoveries", "restarts"});
  if (!o["converged"].is_boolean())
    in.expected("optimizer.converged", "true or false", o["converged"]);
  OptimizerTrace ot;
  ot.converged = o["converged"].get<bool>();
  ot.objective_seed = in.numberOrNull(o["objective_seed"], "optimizer.objective_seed", false);
  ot.objective = in.numberOrNull(o["objective"], "optimizer.objective", false);
  ot.objective_min = in.numberOrNull(o["objective_min"], "optimizer.objective_min", false);
  ot.rises = in.integer(o["rises"], "optimizer.rises", 0);
  ot.backtracks = in.integer(o["backtracks"], "optimizer.backtracks", 0);
  if (o.contains("recoveries"))
    ot.recoveries = in.integer(o["recoveries"], "optimizer.recoveries", 0);
  if (o.contains("restarts")) ot.restarts = in.integer(o["restarts"], "optimizer.restarts", 0);
  return ot;
}

}  // namespace

RunRecord recordFromJson(const json& j, const std::string& file, int line) {
  const Reader in(file, line);
  in.checkFields(
      j, "", {"schema",    "key",        "scene",  "task",     "seed", "algorithm",  "protocol",
              "alpha",     "success",    "status", "message",  "cost", "grasp_pose", "trajectory",
              "push_path", "iterations", "time_s", "restarts", "time", "options"},
      {"drill", "optimizer"});
  if (j["schema"] != json(kSchemaVersion)) {
    in.expected("schema", "schema version " + std::to_string(kSchemaVersion), j["schema"]);
  }
  RunRecord r;
  readIdentity(in, j, r);
  readOutcome(in, j, r);
  readPaths(in, j, r);
  readEffort(in, j, r);
  if (j.contains("optimizer")) r.optimizer = readOptimizer(in, j["optimizer"]);
  return r;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string runKey(const std::string& scene, int seed, const std::string& algorithm,
                   Protocol protocol, double alpha, const std::string& config_hash,
                   const std::string& scene_hash) {
  // The unit separator cannot appear in names, so distinct fields never concatenate to the
  // same text; +0.0 folds -0 into 0.
  const char sep = '\x1f';
  std::string text = "pgb-run-key-v1";
  for (const std::string& part :
       {scene, std::to_string(seed), algorithm, std::string(toString(protocol)),
        json(alpha + 0.0).dump(), config_hash}) {
    text += sep;
    text += part;
  }
  if (!scene_hash.empty()) {
    text += sep;
    text += scene_hash;
  }
  return hex64(stableHash(text));
}

std::string configHash(const json& config) { return hex64(stableHash(config.dump())); }

}  // namespace pgb::bench
