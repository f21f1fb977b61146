#include "records/runner_options.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.h"
#include "records/algorithm.h"
#include "records/option_io.h"

namespace pgb::bench {

namespace {

std::vector<std::string> namesOf(bool (*keep)(Algorithm)) {
  std::vector<std::string> out;
  for (Algorithm a : allAlgorithms())
    if (keep(a)) out.push_back(toString(a));
  return out;
}

}  // namespace

const std::vector<std::string>& defaultAlgorithms() {
  static const std::vector<std::string> names =
      namesOf([](Algorithm a) { return isChompVariant(a) || a == Algorithm::BestOf; });
  return names;
}

const std::vector<std::string>& omplBaselines() {
  static const std::vector<std::string> names =
      namesOf([](Algorithm a) { return isOmplBaseline(a); });
  return names;
}

const std::vector<std::string>& knownAlgorithms() {
  static const std::vector<std::string> names = namesOf([](Algorithm) { return true; });
  return names;
}

bool isOmplBaseline(const std::string& algorithm) {
  const std::optional<Algorithm> a = algorithmFromName(algorithm);
  return a && isOmplBaseline(*a);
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
    "chomp",       "beta_f",   "beta_d", "sweep", "torque_limit_fraction", "distance_smoothing_m",
    "fd_step_rad", "start_set"};

using Where = std::map<std::string, YamlNode>;

// The keys of a CHOMP map into `k`; each node is noted in `where` under prefix + key.
void readChomp(const YamlNode& c, ChompOptions& k, const std::string& prefix, Where& where) {
  if (!c.isMap()) c.fail("a map of CHOMP options");
  c.checkKeys(chompOptionKeys());
  readFields(c, k, ChompOptions::fields(), prefix, where);
  if (auto n = c.find("smoothness")) {
    try {
      k.smoothness = smoothnessTypeFromString(n->string());
    } catch (const InputError&) {
      n->fail("velocity or acceleration");
    }
  }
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
    for (const char* k : {"spheres", "sdf", "ik", "surface"}) keys.push_back(k);
    m->checkKeys(keys);
    readFields(*m, o.context, ContextOptions::fields(), "context.", where);
    if (auto n = m->find("surface")) {
      o.context.surface = n->isScalar() ? surfaceKindFromString(n->string()) : std::nullopt;
      if (!o.context.surface) n->fail("graspable or reachable");
    }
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
  readFields(d, o, DrillSettings::fields(), "drill.", where);
}

}  // namespace

void OmplOptions::validate() const { validateFields(*this, fields(), "OmplOptions"); }

void RunnerOptions::validate() const {
  chomp.validate();
  ompl.validate();
  validateFields(*this, fields(), "RunnerOptions");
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
  validateFields(drill, DrillSettings::fields(), "RunnerOptions.drill");
}

const OptionTable<RunnerOptions>& RunnerOptions::fields() {
  using O = RunnerOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"alpha", &O::alpha, "", 0, 1, false, false,
       "weighting of reconfiguration (1) against transport (0) cost, eq. 2"},
      {"cost_scale_per_m", &O::cost_scale_per_m, "1/m", 0, inf, true, false,
       "s, cost units per metre of pushing: total = alpha s u_R + (1 - alpha) U_T"},
      {"master_seed", &O::master_seed, "", 0, inf, false, false,
       "every run draws from Rng(deriveSeed(master_seed, run key))"},
      {"max_seeds", &O::max_seeds, "", 0, inf, false, false,
       "seeds per scene (the first of the seed file); 0 = all"},
      {"equal_iterations", &O::equal_iterations, "", 1, inf, false, false,
       "iteration budget of the equal_iterations protocol"},
      {"grasp_attempts", &O::grasp_attempts, "", 1, inf, false, false,
       "IK attempts for Pre-Grasp CHOMP's start at o_tau"},
      {"arm_aware_push", &O::arm_aware_push, "", -inf, inf, false, false,
       "the pushing lattice only with the sides some push arm can reach"},
      {"check_step_rad", &O::check_step_rad, "rad", 0, inf, true, false,
       "largest joint step between the exact collision checks of a trajectory"},
      {"joint_tolerance_rad", &O::joint_tolerance_rad, "rad", 0, inf, false, false,
       "joint-limit and goal tolerance of the validation"},
      {"constraint_tolerance", &O::constraint_tolerance, "", 0, inf, true, false,
       "start-constraint residual allowed by the validation"},
      {"run_time_limit_s", &O::run_time_limit_s, "s", 0, inf, false, false,
       "wall-clock limit of one run after the scene's shared data; 0 = none"},
  };
  return table;
}

const OptionTable<OmplOptions>& OmplOptions::fields() {
  using O = OmplOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"max_iterations", &O::max_iterations, "", 1, inf, false, false,
       "iterations of RRT-Connect before it gives up"},
      {"rrtstar_iterations", &O::rrtstar_iterations, "", 1, inf, false, false,
       "iterations of RRT* (a fixed count)"},
      {"time_limit_s", &O::time_limit_s, "s", 0, inf, true, false,
       "wall-clock backstop of one planner call"},
      {"start_states", &O::start_states, "", 1, inf, false, false,
       "start states of startset_rrtconnect (the seed's and draws on the surface)"},
      {"start_draws", &O::start_draws, "", 1, inf, false, false,
       "surface draws tried per extra start state"},
      {"range_rad", &O::range_rad, "rad", 0, inf, false, false,
       "largest extension of a tree; 0 = OMPL's default"},
      {"simplify", &O::simplify, "", -inf, inf, false, false,
       "run OMPL's PathSimplifier on the solution"},
  };
  return table;
}

const OptionTable<DrillSettings>& DrillSettings::fields() {
  using O = DrillSettings;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"torque_limit_fraction", &O::torque_limit_fraction, "", 0, inf, true, false,
       "share of the URDF effort limits a lift may use"},
      {"distance_smoothing_m", &O::distance_smoothing_m, "m", 0, inf, true, false, "delta of u_d"},
      {"fd_step_rad", &O::fd_step_rad, "rad", 0, 0.1, true, true,
       "central-difference step of grad u_f"},
      {"start_set", &O::start_set, "", -inf, inf, false, false,
       "also Start-Set CHOMP on every case (free start, no start cost)"},
  };
  return table;
}

ChompOptions drillChompDefaults() {
  ChompOptions o;
  o.max_start_step_m = 0.0;
  return o;
}

std::vector<DrillWeights> DrillSettings::weights() const {
  std::vector<DrillWeights> out;
  if (start_set) out.push_back({0.0, 0.0});
  for (double f : beta_f)
    for (double d : beta_d)
      if (!(start_set && f == 0.0 && d == 0.0)) out.push_back({f, d});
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
const std::vector<std::string>& chompOptionKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = fieldNames(ChompOptions::fields());
    k.insert(k.begin() + 1, "smoothness");  // after n_points, as configs/book.yaml
    return k;
  }();
  return keys;
}
const std::vector<std::string>& drillOptionKeys() { return kDrillKeys; }
const std::vector<std::string>& omplOptionKeys() {
  static const std::vector<std::string> keys = fieldNames(OmplOptions::fields());
  return keys;
}

RunnerOptions runnerOptionsFromYaml(const YamlNode& root) {
  return runnerOptionsFromYaml(root, RunnerOptions{});
}

RunnerOptions runnerOptionsFromYaml(const YamlNode& root, const RunnerOptions& base) {
  if (!root.isMap()) root.fail("a map of runner options");
  root.checkKeys(kTopKeys);
  RunnerOptions o = base;
  std::map<std::string, YamlNode> where;  // field -> node, to place validate()'s complaints
  if (auto c = root.find("chomp")) readChomp(*c, o.chomp, "", where);
  // Top-level names after the CHOMP ones: constraint_tolerance exists in both, and a
  // RunnerOptions complaint names the top-level key.
  std::map<std::string, YamlNode> chomp_where;
  chomp_where.swap(where);
  if (auto c = root.find("ompl")) {
    if (!c->isMap()) c->fail("a map of OMPL baseline options");
    c->checkKeys(omplOptionKeys());
    readFields(*c, o.ompl, OmplOptions::fields(), "", where);
  }
  std::map<std::string, YamlNode> ompl_where;
  ompl_where.swap(where);
  readFields(root, o, RunnerOptions::fields(), "", where);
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
  nlohmann::json j = fieldsToJson(o, ChompOptions::fields());
  j["smoothness"] = toString(o.smoothness);
  return j;
}

nlohmann::json toJson(const OmplOptions& o) { return fieldsToJson(o, OmplOptions::fields()); }

nlohmann::json toJson(const RunnerOptions& o) {
  nlohmann::json j = fieldsToJson(o, RunnerOptions::fields());
  j["chomp"] = toJson(o.chomp);
  j["algorithms"] = o.algorithms;
  j["alphas"] = o.alphas;
  // Only when set: runs without a limit keep the keys they had before the option existed.
  if (!(o.run_time_limit_s > 0)) j.erase("run_time_limit_s");
  j["drill"] = toJson(o.drill);
  j["push"] = fieldsToJson(o.push, PushOptions::fields());
  j["push_arm"] = fieldsToJson(o.push_arm, PushArmOptions::fields());
  j["context"] = fieldsToJson(o.context, ContextOptions::fields());
  j["context"]["spheres"] = fieldsToJson(o.context.spheres, SphereOptions::fields());
  j["context"]["sdf"] = fieldsToJson(o.context.sdf, SdfOptions::fields());
  j["context"]["ik"] = fieldsToJson(o.context.ik, IkOptions::fields());
  // Only when set: runs on the scenes' own surfaces keep the keys they had before.
  if (o.context.surface) j["context"]["surface"] = toString(*o.context.surface);
  // Only with a baseline: the CHOMP runs keep their keys.
  if (std::any_of(o.algorithms.begin(), o.algorithms.end(),
                  [](const std::string& a) { return isOmplBaseline(a); }))
    j["ompl"] = toJson(o.ompl);
  return j;
}

nlohmann::json toJson(const DrillSettings& o) {
  nlohmann::json j = fieldsToJson(o, DrillSettings::fields());
  j["chomp"] = toJson(o.chomp);
  j["beta_f"] = o.beta_f;
  j["beta_d"] = o.beta_d;
  j["sweep"] = o.sweep;
  return j;
}

}  // namespace pgb::bench
