// Checks of command-line values that CLI11 lets through: a number must be finite (CLI11
// reads "nan" and "inf" as doubles) and a seed a plain non-negative integer (CLI11 wraps "-1"
// around to 2^64 - 1) and a path not empty (an unset shell variable, `--config "$CFG"`, would
// otherwise run the defaults). A value that fails is a usage error (exit 2) naming the option.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

namespace pgb::app {

/// Each value (of a list too) a finite number; what is no number at all is left to CLI11's
/// conversion, which names it.
inline CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (end == s.c_str()) return {};
        return std::isfinite(v) ? std::string() : "expected a finite number, got " + s;
      },
      "FINITE");
}

/// Decimal digits only.
inline CLI::Validator nonNegativeInteger() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : "expected a non-negative integer, got " + s;
      },
      "");
}

/// A path: not the empty string.
inline CLI::Validator nonEmptyPath() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        return s.empty() ? std::string("expected a path, got an empty string") : std::string();
      },
      "");
}

}  // namespace pgb::app
