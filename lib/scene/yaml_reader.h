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
  /// The parsed document behind the nodes (internal to yaml_reader.cpp).
  struct Doc;

  /// Parses YAML text; a syntax error becomes an InputError at the parser's mark.
  /// `file` is only used in messages.
  static YamlNode parse(std::string text, const std::string& file);
  /// Reads (core/input_file.h: a regular file within the size bound) and parses a file; an
  /// unreadable file is an InputError naming it.
  static YamlNode load(const std::string& path);

  /// The node as a yaml-cpp node (built on demand; for emitting it and for its tag).
  YAML::Node raw() const;
  /// The node's tag: "?" for a plain scalar or a collection without one, "!" for a quoted
  /// scalar, "" for null, else the tag written.
  const std::string& tag() const;
  std::string path() const;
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

  bool isNull() const;
  bool isScalar() const;
  bool isSequence() const;
  bool isMap() const;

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
  // Doc: source text, file name and the parsed nodes, shared by all YamlNodes of a
  // document. The nodes are kept in flat arrays (about 28 bytes each, scalars in one buffer)
  // rather than yaml-cpp's node graph, which takes some 80 bytes of memory per byte of
  // input.
  enum class Step : std::uint8_t { Root, Index, Key };
  YamlNode(std::shared_ptr<const Doc> doc, std::uint32_t index, int line, int column);
  /// A child: node `index`, reached from this node by `step` (the index in a sequence or the
  /// key's node), placed as parse() places nodes; `key_node` is the key of a map value (its
  /// mark places an implicit null) or kNone.
  YamlNode child(std::uint32_t index, std::shared_ptr<const std::string> parent_path, Step step,
                 std::uint32_t step_value, std::uint32_t key_node) const;
  std::shared_ptr<const std::string> pathPointer() const;
  void requireMap() const;
  void requireSequence() const;

  std::shared_ptr<const Doc> doc_;
  std::uint32_t index_ = 0;  ///< the node in doc_; Doc::kNone for a missing one
  /// The parent's key path (null at the root) and the step from it, so that a list's items
  /// share their parent's path instead of holding one string each.
  std::shared_ptr<const std::string> parent_path_;
  Step step_ = Step::Root;
  std::uint32_t step_value_ = 0;
  int line_ = 0;
  int column_ = 0;
};

/// Formats a number for messages: shortest of %g with up to 6 significant digits.
std::string formatNumber(double v);

/// "[a, b, c]" of formatNumber()s.
std::string formatNumbers(const std::vector<double>& v);

}  // namespace pgb
