#include "batch/sweep.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <set>

#include "core/error.h"
#include "records/option_io.h"
#include "scene/yaml_reader.h"

namespace pgb::bench {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> globFiles(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      if (fs::is_regular_file(g.gl_pathv[i])) out.emplace_back(g.gl_pathv[i]);
  }
  globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

std::string render(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// A config document holding `overrides` ((dotted key, value node) pairs), in YAML text.
std::string overrideDocument(const std::vector<std::pair<std::string, YAML::Node>>& overrides) {
  YAML::Node doc(YAML::NodeType::Map);
  for (const auto& [key, value] : overrides) {
    // "drill.chomp.lambda" -> doc[drill][chomp][lambda]; reset() rebinds, = would copy.
    YAML::Node map = doc;
    std::size_t from = 0;
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', from)) {
      YAML::Node next = map[key.substr(from, dot - from)];
      map.reset(next);
      from = dot + 1;
    }
    map[key.substr(from)] = value;
  }
  YAML::Emitter e;
  e << doc;
  return e.c_str();
}

std::string safeName(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' || c == '=';
    out += ok ? c : '_';
  }
  return out;
}

}  // namespace

std::vector<std::string> sweepableKeys() {
  std::vector<std::string> keys;
  for (const std::string& k : runnerOptionKeys())
    if (k != "chomp" && k != "drill" && k != "ompl" && k != "push" && k != "push_arm" &&
        k != "context")
      keys.push_back(k);
  for (const std::string& k : chompOptionKeys()) keys.push_back("chomp." + k);
  for (const std::string& k : drillOptionKeys())
    if (k != "chomp") keys.push_back("drill." + k);
  for (const std::string& k : chompOptionKeys()) keys.push_back("drill.chomp." + k);
  for (const std::string& k : omplOptionKeys()) keys.push_back("ompl." + k);
  const auto add = [&](const std::string& prefix, const std::vector<std::string>& names) {
    for (const std::string& k : names) keys.push_back(prefix + k);
  };
  add("push.", fieldNames(PushOptions::fields()));
  add("push_arm.", fieldNames(PushArmOptions::fields()));
  add("context.", fieldNames(ContextOptions::fields()));
  keys.push_back("context.surface");
  add("context.spheres.", fieldNames(SphereOptions::fields()));
  add("context.sdf.", fieldNames(SdfOptions::fields()));
  add("context.ik.", fieldNames(IkOptions::fields()));
  return keys;
}

namespace {

// The scene files of the `scenes` list, patterns expanded, each once, in order.
std::vector<std::string> sweepScenes(
    const YamlNode& root, const std::function<std::string(const std::string&)>& resolve) {
  const YamlNode scenes = root.get("scenes", "a list of scene files or patterns");
  if (!scenes.isSequence() || scenes.size() == 0)
    scenes.fail("a non-empty list of scene files or patterns");
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const YamlNode& n : scenes.items()) {
    const std::vector<std::string> files = globFiles(resolve(n.string()));
    if (files.empty())
      n.fail("a scene file or a pattern matching one (relative to the sweep file)");
    for (const std::string& f : files)
      if (seen.insert(f).second) out.push_back(f);
  }
  return out;
}

// Each key's values, every value checked on its own as the config reader checks it (over
// `base`), placed in this file.
std::vector<std::vector<YamlNode>> gridValues(const YamlNode& grid,
                                              const std::vector<std::string>& keys,
                                              const RunnerOptions& base, const std::string& file) {
  std::vector<std::vector<YamlNode>> values;
  for (const std::string& key : keys) {
    const YamlNode list = grid.get(key);
    if (!list.isSequence() || list.size() == 0) list.fail("a non-empty list of values");
    std::set<std::string> written;
    for (const YamlNode& v : list.items()) {
      if (!written.insert(render(v.raw())).second) v.fail("values that are all different");
      try {
        runnerOptionsFromYaml(
            YamlNode::parse(overrideDocument({{key, v.raw()}}), file + " (grid value)"), base);
      } catch (const InputError& e) {
        v.error(e.message());
      }
    }
    values.push_back(list.items());
  }
  return values;
}

// The grid point of one value per key (index[k] of key k): its name, directory and options.
SweepPoint sweepPoint(const std::vector<std::string>& keys,
                      const std::vector<std::vector<YamlNode>>& values,
                      const std::vector<std::size_t>& index, const RunnerOptions& base,
                      const std::string& file, const YamlNode& grid) {
  SweepPoint point;
  std::vector<std::pair<std::string, YAML::Node>> overrides;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const YamlNode& v = values[k][index[k]];
    overrides.emplace_back(keys[k], v.raw());
    point.overrides.emplace_back(keys[k], render(v.raw()));
    point.name += (k ? "," : "") + keys[k] + "=" + render(v.raw());
    point.dir += (k ? "__" : "") + safeName(keys[k] + "=" + render(v.raw()));
  }
  try {
    point.options = runnerOptionsFromYaml(
        YamlNode::parse(overrideDocument(overrides), file + " (" + point.name + ")"), base);
  } catch (const InputError& e) {
    throw InputError(SourceLocation{file, grid.line(), grid.column(), "grid"},
                     "point " + point.name + ": " + e.message());
  }
  return point;
}

}  // namespace

SweepSpec loadSweep(const std::string& path) {
  const YamlNode root = YamlNode::load(path);
  if (!root.isMap()) root.fail("a map {scenes, config, protocol, grid}");
  root.checkKeys({"scenes", "config", "protocol", "grid"});
  const fs::path dir = fs::path(path).parent_path();
  const auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
  };
  SweepSpec spec;
  spec.file = path;
  spec.scenes = sweepScenes(root, resolve);
  RunnerOptions base;
  if (auto c = root.find("config")) {
    spec.config = resolve(c->string());
    if (!fs::is_regular_file(spec.config))
      c->fail("a runner config file (relative to the sweep file)");
    base = loadRunnerOptions(spec.config);
  }
  if (auto p = root.find("protocol")) {
    const auto protocol = protocolFromString(p->string());
    if (!protocol) p->fail("single, time_matched, equal_iterations or alpha_sweep");
    spec.protocol = *protocol;
  }
  const YamlNode grid = root.get("grid", "a map of option -> list of values");
  if (!grid.isMap() || grid.keys().empty())
    grid.fail("a non-empty map of option -> list of values");
  grid.checkKeys(sweepableKeys());
  const std::vector<std::string> keys = grid.keys();
  const std::vector<std::vector<YamlNode>> values = gridValues(grid, keys, base, spec.file);
  // The cartesian product, last key fastest.
  std::vector<std::size_t> index(keys.size(), 0);
  while (true) {
    spec.points.push_back(sweepPoint(keys, values, index, base, spec.file, grid));
    std::size_t k = keys.size();
    while (k > 0 && ++index[k - 1] == values[k - 1].size()) index[--k] = 0;
    if (k == 0) break;
  }
  return spec;
}

}  // namespace pgb::bench
