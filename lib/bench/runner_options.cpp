#include "bench/runner_options.h"

#include <cmath>
#include <map>

#include "core/error.h"

namespace pgb::bench {

const std::vector<std::string>& knownAlgorithms() {
  static const std::vector<std::string> names = {"reconfiguration_chomp", "pregrasp_chomp",
                                                 "startset_chomp", "best_of"};
  return names;
}

namespace {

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
                                           "constraint_tolerance"};

// "ChompOptions.lambda: ..." or "RunnerOptions.alpha: ..." -> the field's name.
std::string fieldOf(const std::string& message) {
  const auto dot = message.find('.');
  const auto colon = message.find(':');
  if (dot == std::string::npos || colon == std::string::npos || colon < dot) return "";
  return message.substr(dot + 1, colon - dot - 1);
}

}  // namespace

void RunnerOptions::validate() const {
  chomp.validate();
  require(std::isfinite(alpha) && alpha >= 0 && alpha <= 1, "alpha", alpha, "in [0, 1]");
  require(std::isfinite(cost_scale_per_m) && cost_scale_per_m > 0, "cost_scale_per_m",
          cost_scale_per_m, "> 0");
  if (algorithms.empty()) throw InputError("RunnerOptions.algorithms: expected at least one");
  for (const std::string& a : algorithms) {
    bool known = false;
    for (const std::string& k : knownAlgorithms()) known = known || a == k;
    if (!known)
      throw InputError(
          "RunnerOptions.algorithms: expected reconfiguration_chomp, "
          "pregrasp_chomp, startset_chomp or best_of, got '" +
          a + "'");
  }
  if (alphas.empty()) throw InputError("RunnerOptions.alphas: expected at least one");
  for (double a : alphas) require(std::isfinite(a) && a >= 0 && a <= 1, "alphas", a, "in [0, 1]");
  require(max_seeds >= 0, "max_seeds", max_seeds, ">= 0");
  require(equal_iterations >= 1, "equal_iterations", equal_iterations, ">= 1");
  require(grasp_attempts >= 1, "grasp_attempts", grasp_attempts, ">= 1");
  require(std::isfinite(check_step_rad) && check_step_rad > 0, "check_step_rad", check_step_rad,
          "> 0");
  require(std::isfinite(joint_tolerance_rad) && joint_tolerance_rad >= 0, "joint_tolerance_rad",
          joint_tolerance_rad, ">= 0");
  require(std::isfinite(constraint_tolerance) && constraint_tolerance > 0, "constraint_tolerance",
          constraint_tolerance, "> 0");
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
  if (auto c = root.find("chomp")) {
    if (!c->isMap()) c->fail("a map of CHOMP options");
    c->checkKeys(kChompKeys);
    ChompOptions& k = o.chomp;
    integer(*c, "n_points", k.n_points);
    if (auto n = c->find("smoothness")) {
      try {
        k.smoothness = smoothnessTypeFromString(n->string());
      } catch (const InputError& e) {
        n->error(e.message());
      }
    }
    num(*c, "lambda", k.lambda);
    num(*c, "epsilon_m", k.epsilon_m);
    num(*c, "obstacle_weight", k.obstacle_weight);
    num(*c, "self_epsilon_m", k.self_epsilon_m);
    num(*c, "self_weight", k.self_weight);
    num(*c, "max_joint_step_rad", k.max_joint_step_rad);
    integer(*c, "max_iterations", k.max_iterations);
    num(*c, "relative_tolerance", k.relative_tolerance);
    num(*c, "time_limit_s", k.time_limit_s);
    integer(*c, "collision_check_every", k.collision_check_every);
    num(*c, "constraint_tolerance", k.constraint_tolerance);
    integer(*c, "max_newton_steps", k.max_newton_steps);
    integer(*c, "support_release_waypoints", k.support_release_waypoints);
    integer(*c, "max_limit_corrections", k.max_limit_corrections);
    num(*c, "object_sphere_tolerance_m", k.object_sphere_tolerance_m);
  }
  // Top-level names after the CHOMP ones: constraint_tolerance exists in both, and a
  // RunnerOptions complaint names the top-level key.
  std::map<std::string, YamlNode> chomp_where;
  chomp_where.swap(where);
  num(root, "alpha", o.alpha);
  num(root, "cost_scale_per_m", o.cost_scale_per_m);
  if (auto a = root.find("algorithms")) {
    o.algorithms.clear();
    for (const YamlNode& n : a->items()) o.algorithms.push_back(n.string());
    where.emplace("algorithms", *a);
  }
  if (auto a = root.find("alphas")) {
    o.alphas = a->numbers();
    where.emplace("alphas", *a);
  }
  if (auto n = root.find("master_seed")) {
    const int v = n->integer();
    if (v < 0) n->fail("an integer >= 0");
    o.master_seed = static_cast<std::uint64_t>(v);
  }
  integer(root, "max_seeds", o.max_seeds);
  integer(root, "equal_iterations", o.equal_iterations);
  integer(root, "grasp_attempts", o.grasp_attempts);
  if (auto n = root.find("arm_aware_push")) o.arm_aware_push = n->boolean();
  num(root, "check_step_rad", o.check_step_rad);
  num(root, "joint_tolerance_rad", o.joint_tolerance_rad);
  num(root, "constraint_tolerance", o.constraint_tolerance);
  try {
    o.validate();
  } catch (const InputError& e) {
    const std::string msg = e.message();
    const bool chomp_field = msg.rfind("ChompOptions.", 0) == 0;
    const auto& table = chomp_field ? chomp_where : where;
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

nlohmann::json toJson(const RunnerOptions& o) {
  return {{"chomp", toJson(o.chomp)},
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
}

}  // namespace pgb::bench
