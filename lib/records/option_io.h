// The config's YAML and the records' JSON of an option struct, made from its table
// (core/option_table.h): one reader and one writer for every struct with fields().
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "core/option_table.h"
#include "scene/yaml_reader.h"

namespace pgb::bench {

/// Field path (e.g. "push.resolution_m") -> the YAML node it was read from, to place
/// validate()'s complaints at file:line:column.
using OptionNodes = std::map<std::string, YamlNode>;

/// Reads the keys of `map` that name fields of `table` into `o` (other keys are the caller's
/// to check); each node is noted in `where` under prefix + name.
template <class T>
void readFields(const YamlNode& map, T& o, const OptionTable<T>& table, const std::string& prefix,
                OptionNodes& where) {
  for (const OptionField<T>& f : table) {
    if (!f.settable) continue;
    const auto n = map.find(f.name);
    if (!n) continue;
    std::visit(
        [&](auto member) {
          using V = std::decay_t<decltype(o.*member)>;
          if constexpr (std::is_same_v<V, double>) {
            o.*member = n->number();
          } else if constexpr (std::is_same_v<V, int>) {
            o.*member = n->integer();
          } else if constexpr (std::is_same_v<V, bool>) {
            o.*member = n->boolean();
          } else if constexpr (std::is_same_v<V, std::uint64_t>) {
            o.*member = n->unsignedInteger();
          } else if constexpr (std::is_same_v<V, std::vector<double>>) {
            if (!n->isSequence()) n->fail("a list of numbers");
            std::vector<double> v;
            for (const YamlNode& item : n->items()) v.push_back(item.number());
            o.*member = v;
          } else {
            if (!n->isSequence() || n->size() != 4) n->fail("a list of 4 booleans");
            V v{};
            for (std::size_t i = 0; i < 4; ++i) v[i] = n->items()[i].boolean();
            o.*member = v;
          }
        },
        f.member);
    where.emplace(prefix + f.name, *n);
  }
}

/// The names of a table's settable fields (the keys its map accepts).
template <class T>
std::vector<std::string> fieldNames(const OptionTable<T>& table) {
  std::vector<std::string> out;
  for (const OptionField<T>& f : table)
    if (f.settable) out.push_back(f.name);
  return out;
}

/// {name: value} of every field of the table.
template <class T>
nlohmann::json fieldsToJson(const T& o, const OptionTable<T>& table) {
  nlohmann::json j = nlohmann::json::object();
  for (const OptionField<T>& f : table) std::visit([&](auto m) { j[f.name] = o.*m; }, f.member);
  return j;
}

/// Copies the table's fields from `from` into `to` (the other members of `to` stay).
template <class T>
void copyFields(const T& from, T& to, const OptionTable<T>& table) {
  for (const OptionField<T>& f : table) std::visit([&](auto m) { to.*m = from.*m; }, f.member);
}

/// A Markdown table of the fields: name, type, unit, default (of `defaults`), bounds, doc.
template <class T>
std::string markdownTable(const T& defaults, const OptionTable<T>& table,
                          const std::string& prefix) {
  std::string s =
      "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const OptionField<T>& f : table) {
    std::string def;
    std::visit([&](auto m) { def = nlohmann::json(defaults.*m).dump(); }, f.member);
    const std::string type = typeOf(f);
    const std::string rule = type == "boolean" || type == "4 booleans" ? "" : ruleOf(f);
    s += "| `" + prefix + f.name + "` | " + type + " | " + f.unit + " | " + def + " | " + rule +
         " | " + f.doc + (f.settable ? "" : " (set by the runner, not by a config)") + " |\n";
  }
  return s;
}

}  // namespace pgb::bench
