// The parsed form of a YAML document behind YamlNode (internal to lib/scene): yaml-cpp's
// parser events stored in flat arrays (nodes, their children, the scalars' text), so a large
// file costs a few allocations rather than one yaml-cpp node each, and every node keeps its
// line and column. What the messages need of the source text is here too.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/yaml_reader.h"

namespace pgb {

struct YamlNode::Doc {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  enum Type : std::uint8_t { kUndefined, kNull, kScalar, kSequence, kMap };
  struct Node {
    Type type = kUndefined;
    std::uint32_t tag = 0;                 ///< index into tags
    int pos = -1, line = -1, column = -1;  ///< yaml-cpp's mark (0-based); -1: none
    /// Scalar: offset and length in `scalars`. Sequence: its items are kids[first, first +
    /// count). Map: kids[first, first + 2 count) alternate keys and values.
    std::uint32_t first = 0, count = 0;
  };
  std::string file;
  std::string text;
  std::deque<Node> nodes;  // a deque: growing it never copies it (no transient peak)
  std::deque<std::uint32_t> kids;
  std::string scalars;
  std::vector<std::string> tags = {"", "?", "!"};
  std::uint32_t root = kNone;

  const Node& node(std::uint32_t i) const {
    static const Node undefined;
    return i == kNone ? undefined : nodes[i];
  }
  std::string scalar(std::uint32_t i) const {
    const Node& n = node(i);
    return n.type == kScalar ? scalars.substr(n.first, n.count) : std::string();
  }
  std::uint32_t kid(std::uint32_t i, std::size_t k) const { return kids[node(i).first + k]; }
};

/// Longest rendering of a value in a message, characters.
constexpr std::size_t kMaxDescribe = 60;

/// A second YAML document with content after the first (a "---" line starts it).
class ExtraDocument : public YAML::ParserException {
 public:
  explicit ExtraDocument(const YAML::Mark& at)
      : YAML::ParserException(at, "a second YAML document") {}
};

/// Parses d.text's first document (as YAML::Load) into d; throws YAML::Exception, and
/// ExtraDocument when another document with content follows.
void parseDocument(YamlNode::Doc& d);

/// Flow-style rendering for messages, at most about `budget` characters: long collections are
/// cut short with ", ..." (so a cut list never looks complete); describe() then cuts the text
/// itself. The budget also bounds the recursion.
std::string renderFlow(const YamlNode::Doc& d, std::uint32_t i, std::size_t budget);

/// The node as a yaml-cpp node; shared nodes (aliases) stay shared, and so does a node that
/// holds itself (registered before its children). `done`: the nodes converted so far.
YAML::Node toYaml(const YamlNode::Doc& d, std::uint32_t i,
                  std::unordered_map<std::uint32_t, YAML::Node>& done);

/// Whether the text at pos is an explicit null (~, null, Null, NULL).
bool isExplicitNull(const std::string& text, int pos);

/// yaml-cpp places an empty (implicit null) sequence entry at the token after it, often on a
/// later line. Finds the "-" that introduced it: the last character of the closest preceding
/// line that is not blank or a comment. Returns -1 if none; else *newlines is the number of
/// line breaks between the dash and pos.
int dashBefore(const std::string& text, int pos, int* newlines);

}  // namespace pgb
