#include "bench/runner_options.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "bench/option_io.h"
#include "core/error.h"

namespace pgb::bench {

const std::vector<std::string>& defaultAlgorithms() {
  static const std::vector<std::string> names = {"reconfiguration_chomp", "pregrasp_chomp",
                                                 "startset_chomp", "best_of"};
  return names;
}

const std::vector<std::string>& omplBaselines() {
  static const std::vector<std::string> names = {"pregrasp_rrtconnect", "startset_rrtconnect",
                                                 "pregrasp_rrtstar"};
  return names;
}

const std::vector<std::string>& knownAlgorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = defaultAlgorithms();
    for (const std::string& b : omplBaselines()) all.push_back(b);
    return all;
  }();
  return names;
}

bool isOmplBaseline(const std::string& algorithm) {
  const auto& b = omplBaselines();
  return std::find(b.begin(), b.end(), algorithm) != b.end();
}

namespace {

constexpr const char* kAlgorithmChoice =
    "one of reconfiguration_chomp, pregrasp_chomp, startset_chomp, best_of, "
    "pregrasp_rrtconnect, startset_rrtconnect, pregrasp_rrtstar";

bool isKnownAlgorithm(const std::string& name) {
  const auto& k = knownAlgorithms();
  return std::find(k.begin(), k.end(), name) != k.end();
}

void require(bool ok, const std::string& field, double value, const char* rule) {
  if (!ok)
    throw InputError("RunnerOptions." + field + ": expected " + rule + ", got " +
                     formatNumber(value));
}

const std::vector<std::string> kChompKeys = {"n_points",
                                             "smoothness",
                                             "lambda",
                                             "epsilon_m",
                                             "obstacle_weight",
                                             "self_epsilon_m",
                                             "self_weight",
                                             "max_joint_step_rad",
                                             "max_iterations",
                                             "relative_tolerance",
                                             "time_limit_s",
                                             "collision_check_every",
                                             "constraint_tolerance",
                                             "max_newton_steps",
                                             "support_release_waypoints",
                                             "max_limit_corrections",
                                             "object_sphere_tolerance_m"};

const std::vector<std::string> kOmplKeys = {"max_iterations", "rrtstar_iterations", "time_limit_s",
                                            "start_states",   "start_draws",        "range_rad",
                                            "simplify"};

const std::vector<std::string> kTopKeys = {"chomp",
                                           "alpha",
                                           "cost_scale_per_m",
                                           "algorithms",
                                           "master_seed",
                                           "max_seeds",
                                           "alphas",
                                           "equal_iterations",
                                           "grasp_attempts",
                                           "arm_aware_push",
                                           "check_step_rad",
                                           "joint_tolerance_rad",
                                           "constraint_tolerance",
                                           "run_time_limit_s",
                                           "drill",
                                           "ompl",
                                           "push",
                                           "push_arm",
                                           "context"};

// "ChompOptions.lambda: ..." or "RunnerOptions.alpha: ..." -> the field's name.
std::string fieldOf(const std::string& message) {
  const auto dot = message.find('.');
  const auto colon = message.find(':');
  if (dot == std::string::npos || colon == std::string::npos || colon < dot) return "";
  return message.substr(dot + 1, colon - dot - 1);
}

const std::vector<std::string> kDrillKeys = {
    "chomp",      "beta_f", "beta_d", "sweep", "torque_limit_fraction", "distance_smoothing_m",
    "fd_step_rad"};

using Where = std::map<std::string, YamlNode>;

// The keys of a CHOMP map into `k`; each node is noted in `where` under prefix + key.
void readChomp(const YamlNode& c, ChompOptions& k, const std::string& prefix, Where& where) {
  if (!c.isMap()) c.fail("a map of CHOMP options");
  c.checkKeys(kChompKeys);
  const auto num = [&](const std::string& key, double& out) {
    if (auto n = c.find(key)) {
      out = n->number();
      where.emplace(prefix + key, *n);
    }
  };
  const auto integer = [&](const std::string& key, int& out) {
    if (auto n = c.find(key)) {
      out = n->integer();
      where.emplace(prefix + key, *n);
    }
  };
  integer("n_points", k.n_points);
  if (auto n = c.find("smoothness")) {
    try {
      k.smoothness = smoothnessTypeFromString(n->string());
    } catch (const InputError&) {
      n->fail("velocity or acceleration");
    }
  }
  num("lambda", k.lambda);
  num("epsilon_m", k.epsilon_m);
  num("obstacle_weight", k.obstacle_weight);
  num("self_epsilon_m", k.self_epsilon_m);
  num("self_weight", k.self_weight);
  num("max_joint_step_rad", k.max_joint_step_rad);
  integer("max_iterations", k.max_iterations);
  num("relative_tolerance", k.relative_tolerance);
  num("time_limit_s", k.time_limit_s);
  integer("collision_check_every", k.collision_check_every);
  num("constraint_tolerance", k.constraint_tolerance);
  integer("max_newton_steps", k.max_newton_steps);
  integer("support_release_waypoints", k.support_release_waypoints);
  integer("max_limit_corrections", k.max_limit_corrections);
  num("object_sphere_tolerance_m", k.object_sphere_tolerance_m);
}

// A number >= 0 or a non-empty list of distinct ones.
std::vector<double> readWeights(const YamlNode& n) {
  const char* rule = "a number >= 0 or a list of distinct numbers >= 0";
  std::vector<double> out;
  if (n.isSequence()) {
    if (n.size() == 0) n.fail(rule);
    for (const YamlNode& item : n.items()) {
      const double v = item.number();
      if (!(v >= 0) || !std::isfinite(v)) item.fail("a number >= 0");
      if (std::find(out.begin(), out.end(), v) != out.end())
        item.fail("a weight not listed before");
      out.push_back(v);
    }
    return out;
  }
  const double v = n.number();
  if (!(v >= 0) || !std::isfinite(v)) n.fail(rule);
  return {v};
}

// push, push_arm and context, from their tables.
void readPushAndContext(const YamlNode& root, RunnerOptions& o, Where& where) {
  if (auto m = root.find("push")) {
    if (!m->isMap()) m->fail("a map of pushing options");
    m->checkKeys(fieldNames(PushOptions::fields()));
    readFields(*m, o.push, PushOptions::fields(), "push.", where);
  }
  if (auto m = root.find("push_arm")) {
    if (!m->isMap()) m->fail("a map of push-arm options");
    m->checkKeys(fieldNames(PushArmOptions::fields()));
    readFields(*m, o.push_arm, PushArmOptions::fields(), "push_arm.", where);
  }
  if (auto m = root.find("context")) {
    if (!m->isMap()) m->fail("a map of task context options");
    std::vector<std::string> keys = fieldNames(ContextOptions::fields());
    for (const char* k : {"spheres", "sdf", "ik"}) keys.push_back(k);
    m->checkKeys(keys);
    readFields(*m, o.context, ContextOptions::fields(), "context.", where);
    const auto sub = [&](const char* key, auto& out, const auto& table) {
      if (auto n = m->find(key)) {
        if (!n->isMap()) n->fail(std::string("a map of ") + key + " options");
        n->checkKeys(fieldNames(table));
        readFields(*n, out, table, std::string("context.") + key + ".", where);
      }
    };
    sub("spheres", o.context.spheres, SphereOptions::fields());
    sub("sdf", o.context.sdf, SdfOptions::fields());
    sub("ik", o.context.ik, IkOptions::fields());
  }
}

void readDrill(const YamlNode& d, DrillSettings& o, Where& where) {
  if (!d.isMap()) d.fail("a map of drill options");
  d.checkKeys(kDrillKeys);
  if (auto c = d.find("chomp")) readChomp(*c, o.chomp, "drill.chomp.", where);
  if (auto n = d.find("beta_f")) o.beta_f = readWeights(*n);
  if (auto n = d.find("beta_d")) o.beta_d = readWeights(*n);
  if (auto n = d.find("sweep")) {
    o.sweep = n->string();
    where.emplace("drill.sweep", *n);
  }
  const auto num = [&](const std::string& key, double& out) {
    if (auto n = d.find(key)) {
      out = n->number();
      where.emplace("drill." + key, *n);
    }
  };
  num("torque_limit_fraction", o.torque_limit_fraction);
  num("distance_smoothing_m", o.distance_smoothing_m);
  num("fd_step_rad", o.fd_step_rad);
}

}  // namespace

void OmplOptions::validate() const {
  const auto need = [](bool ok, const std::string& field, double value, const char* rule) {
    if (!ok)
      throw InputError("OmplOptions." + field + ": expected " + rule + ", got " +
                       formatNumber(value));
  };
  need(max_iterations >= 1, "max_iterations", max_iterations, ">= 1");
  need(rrtstar_iterations >= 1, "rrtstar_iterations", rrtstar_iterations, ">= 1");
  need(std::isfinite(time_limit_s) && time_limit_s > 0, "time_limit_s", time_limit_s,
       "a finite number > 0");
  need(start_states >= 1, "start_states", start_states, ">= 1");
  need(start_draws >= 1, "start_draws", start_draws, ">= 1");
  need(std::isfinite(range_rad) && range_rad >= 0, "range_rad", range_rad,
       ">= 0 (0 = OMPL's default)");
}

void RunnerOptions::validate() const {
  chomp.validate();
  ompl.validate();
  require(std::isfinite(alpha) && alpha >= 0 && alpha <= 1, "alpha", alpha, "a number in [0, 1]");
  require(std::isfinite(cost_scale_per_m) && cost_scale_per_m > 0, "cost_scale_per_m",
          cost_scale_per_m, "> 0");
  if (algorithms.empty()) throw InputError("RunnerOptions.algorithms: expected at least one");
  for (std::size_t i = 0; i < algorithms.size(); ++i) {
    const std::string& a = algorithms[i];
    if (!isKnownAlgorithm(a))
      throw InputError("RunnerOptions.algorithms: expected " + std::string(kAlgorithmChoice) +
                       ", got '" + a + "'");
    if (std::find(algorithms.begin(), algorithms.begin() + i, a) != algorithms.begin() + i)
      throw InputError("RunnerOptions.algorithms: expected each algorithm once, got '" + a +
                       "' twice");
  }
  if (alphas.empty()) throw InputError("RunnerOptions.alphas: expected at least one");
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    const double a = alphas[i];
    require(std::isfinite(a) && a >= 0 && a <= 1, "alphas", a, "numbers in [0, 1]");
    if (std::find(alphas.begin(), alphas.begin() + i, a) != alphas.begin() + i)
      throw InputError("RunnerOptions.alphas: expected each weighting once, got " +
                       formatNumber(a) + " twice");
  }
  require(max_seeds >= 0, "max_seeds", max_seeds, ">= 0");
  require(equal_iterations >= 1, "equal_iterations", equal_iterations, ">= 1");
  require(grasp_attempts >= 1, "grasp_attempts", grasp_attempts, ">= 1");
  require(std::isfinite(check_step_rad) && check_step_rad > 0, "check_step_rad", check_step_rad,
          "> 0");
  require(std::isfinite(joint_tolerance_rad) && joint_tolerance_rad >= 0, "joint_tolerance_rad",
          joint_tolerance_rad, ">= 0");
  require(std::isfinite(constraint_tolerance) && constraint_tolerance > 0, "constraint_tolerance",
          constraint_tolerance, "> 0");
  require(std::isfinite(run_time_limit_s) && run_time_limit_s >= 0, "run_time_limit_s",
          run_time_limit_s, ">= 0 (0 = no limit)");
  try {
    drill.chomp.validate();
  } catch (const InputError& e) {
    // "ChompOptions.lambda: ..." -> "RunnerOptions.drill.chomp.lambda: ...".
    const std::string msg = e.message();
    throw InputError("RunnerOptions.drill.chomp." + msg.substr(msg.find('.') + 1));
  }
  for (const auto* list : {&drill.beta_f, &drill.beta_d}) {
    const char* name = list == &drill.beta_f ? "drill.beta_f" : "drill.beta_d";
    if (list->empty())
      throw InputError(std::string("RunnerOptions.") + name + ": expected at least one");
    for (double v : *list) require(std::isfinite(v) && v >= 0, name, v, "numbers >= 0");
  }
  if (drill.sweep.empty())
    throw InputError("RunnerOptions.drill.sweep: expected a non-empty label");
  require(std::isfinite(drill.torque_limit_fraction) && drill.torque_limit_fraction > 0,
          "drill.torque_limit_fraction", drill.torque_limit_fraction, "> 0");
  require(std::isfinite(drill.distance_smoothing_m) && drill.distance_smoothing_m > 0,
          "drill.distance_smoothing_m", drill.distance_smoothing_m, "> 0");
  require(std::isfinite(drill.fd_step_rad) && drill.fd_step_rad > 0 && drill.fd_step_rad < 0.1,
          "drill.fd_step_rad", drill.fd_step_rad, "in (0, 0.1)");
}

ChompOptions drillChompDefaults() {
  ChompOptions o;
  o.lambda = 1000.0;
  return o;
}

std::vector<DrillWeights> DrillSettings::weights() const {
  std::vector<DrillWeights> out;
  for (double f : beta_f)
    for (double d : beta_d) out.push_back({f, d});
  return out;
}

ChompOptions RunnerOptions::chompFor(Protocol protocol) const {
  ChompOptions o = chomp;
  if (protocol == Protocol::EqualIterations) {
    // Deterministic: the same iteration count whatever the machine's speed.
    o.max_iterations = equal_iterations;
    o.relative_tolerance = 0.0;
    o.time_limit_s = 1e9;
  }
  return o;
}

const std::vector<std::string>& runnerOptionKeys() { return kTopKeys; }
const std::vector<std::string>& chompOptionKeys() { return kChompKeys; }
const std::vector<std::string>& drillOptionKeys() { return kDrillKeys; }
const std::vector<std::string>& omplOptionKeys() { return kOmplKeys; }

RunnerOptions runnerOptionsFromYaml(const YamlNode& root) {
  return runnerOptionsFromYaml(root, RunnerOptions{});
}

RunnerOptions runnerOptionsFromYaml(const YamlNode& root, const RunnerOptions& base) {
  if (!root.isMap()) root.fail("a map of runner options");
  root.checkKeys(kTopKeys);
  RunnerOptions o = base;
  std::map<std::string, YamlNode> where;  // field -> node, to place validate()'s complaints
  const auto num = [&](const YamlNode& m, const std::string& key, double& out) {
    if (auto n = m.find(key)) {
      out = n->number();
      where.emplace(key, *n);
    }
  };
  const auto integer = [&](const YamlNode& m, const std::string& key, int& out) {
    if (auto n = m.find(key)) {
      out = n->integer();
      where.emplace(key, *n);
    }
  };
  if (auto c = root.find("chomp")) readChomp(*c, o.chomp, "", where);
  // Top-level names after the CHOMP ones: constraint_tolerance exists in both, and a
  // RunnerOptions complaint names the top-level key.
  std::map<std::string, YamlNode> chomp_where;
  chomp_where.swap(where);
  if (auto c = root.find("ompl")) {
    if (!c->isMap()) c->fail("a map of OMPL baseline options");
    c->checkKeys(kOmplKeys);
    OmplOptions& k = o.ompl;
    integer(*c, "max_iterations", k.max_iterations);
    integer(*c, "rrtstar_iterations", k.rrtstar_iterations);
    num(*c, "time_limit_s", k.time_limit_s);
    integer(*c, "start_states", k.start_states);
    integer(*c, "start_draws", k.start_draws);
    num(*c, "range_rad", k.range_rad);
    if (auto n = c->find("simplify")) k.simplify = n->boolean();
  }
  std::map<std::string, YamlNode> ompl_where;
  ompl_where.swap(where);
  num(root, "alpha", o.alpha);
  num(root, "cost_scale_per_m", o.cost_scale_per_m);
  if (auto a = root.find("algorithms")) {
    if (!a->isSequence() || a->size() == 0) a->fail("a list of 1 or more algorithms");
    o.algorithms.clear();
    for (const YamlNode& n : a->items()) {
      const std::string name = n.isScalar() && n.raw().Tag() != "!" ? n.string() : "";
      if (!isKnownAlgorithm(name)) n.fail(kAlgorithmChoice);
      if (std::find(o.algorithms.begin(), o.algorithms.end(), name) != o.algorithms.end())
        n.fail("an algorithm not listed before");
      o.algorithms.push_back(name);
    }
    where.emplace("algorithms", *a);
  }
  if (auto a = root.find("alphas")) {
    if (!a->isSequence() || a->size() == 0) a->fail("a list of 1 or more numbers in [0, 1]");
    o.alphas.clear();
    for (const YamlNode& n : a->items()) {
      const double v = n.number();
      if (!(v >= 0 && v <= 1)) n.fail("a number in [0, 1]");
      if (std::find(o.alphas.begin(), o.alphas.end(), v) != o.alphas.end())
        n.fail("a weighting not listed before");
      o.alphas.push_back(v);
    }
    where.emplace("alphas", *a);
  }
  if (auto n = root.find("master_seed")) o.master_seed = n->unsignedInteger();
  integer(root, "max_seeds", o.max_seeds);
  integer(root, "equal_iterations", o.equal_iterations);
  integer(root, "grasp_attempts", o.grasp_attempts);
  if (auto n = root.find("arm_aware_push")) o.arm_aware_push = n->boolean();
  num(root, "check_step_rad", o.check_step_rad);
  num(root, "joint_tolerance_rad", o.joint_tolerance_rad);
  num(root, "constraint_tolerance", o.constraint_tolerance);
  num(root, "run_time_limit_s", o.run_time_limit_s);
  if (auto d = root.find("drill")) readDrill(*d, o.drill, where);
  readPushAndContext(root, o, where);
  try {
    o.validate();
    o.push.validate();
    o.push_arm.validate();
    o.context.validate();
  } catch (const InputError& e) {
    const std::string msg = e.message();
    // "ChompOptions.<key>" is of the top-level chomp map (drill.chomp's are renamed).
    const bool chomp_field = msg.rfind("ChompOptions.", 0) == 0;
    const bool ompl_field = msg.rfind("OmplOptions.", 0) == 0;
    const auto& table = chomp_field ? chomp_where : ompl_field ? ompl_where : where;
    // push.*, push_arm.* and context.* complaints name the field by its path in the config.
    const auto path = where.find(msg.substr(0, msg.find(':')));
    if (path != where.end()) path->second.error(msg.substr(msg.find(':') + 2));
    const auto it = table.find(fieldOf(msg));
    if (it != table.end()) it->second.error(msg.substr(msg.find(':') + 2));
    root.error(msg);
  }
  return o;
}

RunnerOptions loadRunnerOptions(const std::string& path) {
  return runnerOptionsFromYaml(YamlNode::load(path));
}

nlohmann::json toJson(const ChompOptions& o) {
  return {{"n_points", o.n_points},
          {"smoothness", toString(o.smoothness)},
          {"lambda", o.lambda},
          {"epsilon_m", o.epsilon_m},
          {"obstacle_weight", o.obstacle_weight},
          {"self_epsilon_m", o.self_epsilon_m},
          {"self_weight", o.self_weight},
          {"start_cost_weight", o.start_cost_weight},
          {"max_joint_step_rad", o.max_joint_step_rad},
          {"max_iterations", o.max_iterations},
          {"relative_tolerance", o.relative_tolerance},
          {"time_limit_s", o.time_limit_s},
          {"collision_check_every", o.collision_check_every},
          {"constraint_tolerance", o.constraint_tolerance},
          {"max_newton_steps", o.max_newton_steps},
          {"support_release_waypoints", o.support_release_waypoints},
          {"max_limit_corrections", o.max_limit_corrections},
          {"object_sphere_tolerance_m", o.object_sphere_tolerance_m}};
}

nlohmann::json toJson(const OmplOptions& o) {
  return {{"max_iterations", o.max_iterations},
          {"rrtstar_iterations", o.rrtstar_iterations},
          {"time_limit_s", o.time_limit_s},
          {"start_states", o.start_states},
          {"start_draws", o.start_draws},
          {"range_rad", o.range_rad},
          {"simplify", o.simplify}};
}

nlohmann::json toJson(const RunnerOptions& o) {
  nlohmann::json j = {{"chomp", toJson(o.chomp)},
                      {"alpha", o.alpha},
                      {"cost_scale_per_m", o.cost_scale_per_m},
                      {"algorithms", o.algorithms},
                      {"alphas", o.alphas},
                      {"master_seed", o.master_seed},
                      {"max_seeds", o.max_seeds},
                      {"equal_iterations", o.equal_iterations},
                      {"grasp_attempts", o.grasp_attempts},
                      {"arm_aware_push", o.arm_aware_push},
                      {"check_step_rad", o.check_step_rad},
                      {"joint_tolerance_rad", o.joint_tolerance_rad},
                      {"constraint_tolerance", o.constraint_tolerance}};
  // Only when set: runs without a limit keep the keys they had before the option existed.
  if (o.run_time_limit_s > 0) j["run_time_limit_s"] = o.run_time_limit_s;
  j["drill"] = toJson(o.drill);
  j["push"] = fieldsToJson(o.push, PushOptions::fields());
  j["push_arm"] = fieldsToJson(o.push_arm, PushArmOptions::fields());
  j["context"] = fieldsToJson(o.context, ContextOptions::fields());
  j["context"]["spheres"] = fieldsToJson(o.context.spheres, SphereOptions::fields());
  j["context"]["sdf"] = fieldsToJson(o.context.sdf, SdfOptions::fields());
  j["context"]["ik"] = fieldsToJson(o.context.ik, IkOptions::fields());
  // Only with a baseline: the CHOMP runs keep their keys.
  if (std::any_of(o.algorithms.begin(), o.algorithms.end(), isOmplBaseline))
    j["ompl"] = toJson(o.ompl);
  return j;
}

nlohmann::json toJson(const DrillSettings& o) {
  return {{"chomp", toJson(o.chomp)},
          {"beta_f", o.beta_f},
          {"beta_d", o.beta_d},
          {"sweep", o.sweep},
          {"torque_limit_fraction", o.torque_limit_fraction},
          {"distance_smoothing_m", o.distance_smoothing_m},
          {"fd_step_rad", o.fd_step_rad}};
}

}  // namespace pgb::bench
