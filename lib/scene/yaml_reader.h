// Strict reading of YAML input files (scenes, seeds, configs, sweeps) on top of
// yaml-cpp. Every value carries its key path and its position in the file, so that
// any complaint can say where it is and what was wrong:
//   scenes/book_3.yaml:14:7: object.size: expected 3 positive numbers, got [0.2, -0.1, 0.3]
// All errors are pgb::InputError; yaml-cpp exceptions never escape.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace pgb {

/// One node of a parsed YAML document with its key path ("robot.home[2]"), file and
/// 1-based line and column. Cheap to copy. Getters are strict: a number must be a
/// plain (unquoted) finite number, a bool must be true or false, a map may only hold
/// the keys allowed by checkKeys(), and so on.
class YamlNode {
 public:
  /// Parses YAML text; a syntax error becomes an InputError at the parser's mark.
  /// `file` is only used in messages.
  static YamlNode parse(const std::string& text, const std::string& file);
  /// Reads and parses a file; an unreadable file is an InputError naming it.
  static YamlNode load(const std::string& path);

  const YAML::Node& raw() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const;
  int line() const { return line_; }      ///< 1-based; 0 if unknown
  int column() const { return column_; }  ///< 1-based; 0 if unknown
  SourceLocation where() const;

  /// Throws "<where>: expected <expected>, got <describe()>[ (<note>)]".
  [[noreturn]] void fail(const std::string& expected, const std::string& note = "") const;
  /// Throws "<where>: <message>".
  [[noreturn]] void error(const std::string& message) const;
  /// Compact flow-style rendering of the node for messages, e.g. [0.2, -0.1, 0.3],
  /// "quoted", null; "nothing" for a missing key. At most about 60 characters.
  std::string describe() const;

  bool isNull() const { return node_.IsNull(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isMap() const { return node_.IsMap(); }

  // Scalars. Each fails unless the node has exactly that form.
  double number() const;  ///< finite; YAML 1.2 core float/int syntax; .nan/.inf rejected
  int integer() const;    ///< decimal integer within int range
  std::uint64_t unsignedInteger() const;  ///< decimal integer in [0, 2^64)
  std::string string() const;             ///< any scalar, quoted or not
  bool boolean() const;                   ///< true / false (also True, TRUE, False, FALSE)

  // Sequences. Each fails unless the node is a sequence.
  std::size_t size() const;
  YamlNode at(std::size_t i) const;
  std::vector<YamlNode> items() const;
  std::vector<double> numbers() const;               ///< any length, each finite
  std::vector<double> numbers(std::size_t n) const;  ///< exactly n, each finite

  // Maps. Each fails unless the node is a map.
  bool has(const std::string& key) const;
  /// The value of a required key; if missing, fails with
  /// "<map's where>.<key>: expected <what> (required key), got nothing".
  YamlNode get(const std::string& key, const std::string& what = "a value") const;
  std::optional<YamlNode> find(const std::string& key) const;
  /// Fails on the first key not in `allowed` (listing the allowed keys), on a
  /// repeated key, and on a key that is not a scalar.
  void checkKeys(const std::vector<std::string>& allowed) const;
  /// Keys in document order (after checkKeys, each once).
  std::vector<std::string> keys() const;

  // Shorthands for map entries: required, or optional with a default.
  double getNumber(const std::string& key) const;
  double getNumber(const std::string& key, double fallback) const;
  int getInt(const std::string& key) const;
  int getInt(const std::string& key, int fallback) const;
  std::string getString(const std::string& key) const;
  std::string getString(const std::string& key, const std::string& fallback) const;
  bool getBool(const std::string& key) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::vector<double> getNumbers(const std::string& key) const;
  std::vector<double> getNumbers(const std::string& key, std::size_t n) const;

 private:
  struct Doc;  // source text and file name shared by all nodes of one document
  YamlNode(YAML::Node node, std::string path, std::shared_ptr<const Doc> doc, int line, int column);
  YamlNode child(const YAML::Node& node, std::string path, const YAML::Mark* fallback) const;
  void requireMap() const;
  void requireSequence() const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const Doc> doc_;
  int line_ = 0;
  int column_ = 0;
};

/// Formats a number for messages: shortest of %g with up to 6 significant digits.
std::string formatNumber(double v);

/// "[a, b, c]" of formatNumber()s.
std::string formatNumbers(const std::vector<double>& v);

}  // namespace pgb
