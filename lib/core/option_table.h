// Option tables: each option struct is described once, field by field (name, type, unit,
// default, bounds, doc). The config reader, the JSON echo in records and manifests (and so
// the run keys), validate() and `pregrasp-bench options` are all made from the table.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/error.h"

namespace pgb {

/// One field of an option struct T. Numbers must be finite and lie in [lo, hi] (an end is
/// open when its flag says so); a list's entries each obey the bounds.
template <class T>
struct OptionField {
  using Member = std::variant<double T::*, int T::*, bool T::*, std::uint64_t T::*,
                              std::vector<double> T::*, std::array<bool, 4> T::*>;
  std::string name;
  Member member;
  std::string unit;  ///< "m", "rad", "s", "" (dimensionless), ...
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::string doc;
  /// false: echoed and validated, but not read from a config (set by the runner).
  bool settable = true;
};

template <class T>
using OptionTable = std::vector<OptionField<T>>;

namespace option_detail {

/// %.6g, -0 printed as 0 (as the YAML reader's messages print numbers).
inline std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v + 0.0);
  return buf;
}

inline std::string boundText(double v) {
  if (v == M_PI / 2) return "pi/2";
  return number(v);
}

}  // namespace option_detail

/// "a number in [0, 1]", "an integer >= 1", "a number > 0", ... from the field's bounds.
template <class T>
std::string ruleOf(const OptionField<T>& f) {
  const bool integral = std::holds_alternative<int T::*>(f.member) ||
                        std::holds_alternative<std::uint64_t T::*>(f.member);
  const std::string what = integral ? "an integer" : "a number";
  const bool has_lo = std::isfinite(f.lo), has_hi = std::isfinite(f.hi);
  using option_detail::boundText;
  if (has_lo && has_hi)
    return what + " in " + (f.lo_open ? "(" : "[") + boundText(f.lo) + ", " + boundText(f.hi) +
           (f.hi_open ? ")" : "]");
  if (has_lo) return what + (f.lo_open ? " > " : " >= ") + boundText(f.lo);
  if (has_hi) return what + (f.hi_open ? " < " : " <= ") + boundText(f.hi);
  return integral ? what : "a finite number";
}

/// True when v is finite and within the field's bounds.
template <class T>
bool withinBounds(const OptionField<T>& f, double v) {
  if (!std::isfinite(v)) return false;
  if (f.lo_open ? !(v > f.lo) : !(v >= f.lo)) return false;
  if (f.hi_open ? !(v < f.hi) : !(v <= f.hi)) return false;
  return true;
}

/// Throws InputError("<owner>.<field>: expected <rule>, got <value>") for the first field of
/// `o` out of its bounds (booleans have none).
template <class T>
void validateFields(const T& o, const OptionTable<T>& table, const std::string& owner) {
  const auto fail = [&](const OptionField<T>& f, double v) {
    throw InputError(owner + "." + f.name + ": expected " + ruleOf(f) + ", got " +
                     option_detail::number(v));
  };
  for (const OptionField<T>& f : table) {
    std::visit(
        [&](auto member) {
          using V = std::decay_t<decltype(o.*member)>;
          if constexpr (std::is_same_v<V, double> || std::is_same_v<V, int> ||
                        std::is_same_v<V, std::uint64_t>) {
            const double v = static_cast<double>(o.*member);
            if (!withinBounds(f, v)) fail(f, v);
          } else if constexpr (std::is_same_v<V, std::vector<double>>) {
            for (double v : o.*member)
              if (!withinBounds(f, v)) fail(f, v);
          }
        },
        f.member);
  }
}

/// The field's type as documented: "number", "integer", "boolean", "list of numbers",
/// "4 booleans".
template <class T>
std::string typeOf(const OptionField<T>& f) {
  return std::visit(
      [](auto member) -> std::string {
        using V = std::decay_t<decltype(std::declval<T>().*member)>;
        if constexpr (std::is_same_v<V, double>) return "number";
        if constexpr (std::is_same_v<V, int> || std::is_same_v<V, std::uint64_t>) return "integer";
        if constexpr (std::is_same_v<V, bool>) return "boolean";
        if constexpr (std::is_same_v<V, std::vector<double>>) return "list of numbers";
        return "4 booleans";
      },
      f.member);
}

}  // namespace pgb
