// An enum's names as one table, read both ways: each enum says once which name each value
// has, and toString / fromString are lookups in that table (a value missing from it has the
// name `unknown`; a name missing from it has no value).
//
//   constexpr EnumName<Color> kColors[] = {{Color::Red, "red"}, {Color::Blue, "blue"}};
//   const char* toString(Color c) { return nameIn(kColors, c); }
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace pgb {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E, std::size_t N>
constexpr const char* nameIn(const EnumName<E> (&table)[N], E value, const char* unknown = "?") {
  for (const EnumName<E>& n : table)
    if (n.value == value) return n.name;
  return unknown;
}

template <class E, std::size_t N>
std::optional<E> valueIn(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& n : table)
    if (name == n.name) return n.value;
  return std::nullopt;
}

/// The table's names, quoted and joined by ", " (for messages).
template <class E, std::size_t N>
std::string namesIn(const EnumName<E> (&table)[N]) {
  std::string s;
  for (const EnumName<E>& n : table) s += std::string(s.empty() ? "" : ", ") + n.name;
  return s;
}

}  // namespace pgb
