#include "scene/yaml_document.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <istream>
#include <optional>
#include <streambuf>

namespace pgb {
namespace {

using Doc = YamlNode::Doc;

// The events of yaml-cpp's parser into a Doc's arrays.
class Builder : public YAML::EventHandler {
 public:
  explicit Builder(Doc& doc) : d_(doc) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    add(make(Doc::kNull, "", mark, anchor));
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override {
    // The anchored node itself, shared, as yaml-cpp's own node builder does.
    if (anchor == 0 || anchor > anchors_.size())
      throw YAML::ParserException(YAML::Mark::null_mark(), "unknown anchor");
    add(anchors_[anchor - 1]);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    const std::uint32_t n = make(Doc::kScalar, tag, mark, anchor);
    d_.nodes[n].first = static_cast<std::uint32_t>(d_.scalars.size());
    d_.nodes[n].count = static_cast<std::uint32_t>(value.size());
    d_.scalars += value;
    add(n);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(make(Doc::kSequence, tag, mark, anchor));
  }
  void OnSequenceEnd() override { close(1); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(make(Doc::kMap, tag, mark, anchor));
  }
  void OnMapEnd() override { close(2); }

 private:
  std::uint32_t tagId(const std::string& tag) {
    if (tag.empty()) return 0;
    if (tag == "?") return 1;
    if (tag == "!") return 2;
    const auto [it, fresh] = tag_ids_.emplace(tag, static_cast<std::uint32_t>(d_.tags.size()));
    if (fresh) d_.tags.push_back(tag);
    return it->second;
  }
  std::uint32_t make(Doc::Type type, const std::string& tag, const YAML::Mark& mark,
                     YAML::anchor_t anchor) {
    Doc::Node n;
    n.type = type;
    n.tag = tagId(tag);
    if (!mark.is_null()) {
      n.pos = mark.pos;
      n.line = mark.line;
      n.column = mark.column;
    }
    d_.nodes.push_back(n);
    const auto index = static_cast<std::uint32_t>(d_.nodes.size() - 1);
    if (anchor != 0) {
      if (anchors_.size() < anchor) anchors_.resize(anchor, Doc::kNone);
      anchors_[anchor - 1] = index;
    }
    return index;
  }
  // A node into the open collection (or as the root).
  void add(std::uint32_t n) {
    if (open_.empty()) {
      if (d_.root == Doc::kNone) d_.root = n;
      return;
    }
    stack_.push_back(n);
  }
  void open(std::uint32_t n) {
    add(n);
    open_.emplace_back(n, stack_.size());
  }
  // The open collection's children, from the stack into kids.
  void close(std::size_t per_entry) {
    const auto [n, from] = open_.back();
    open_.pop_back();
    d_.nodes[n].first = static_cast<std::uint32_t>(d_.kids.size());
    d_.nodes[n].count = static_cast<std::uint32_t>((stack_.size() - from) / per_entry);
    d_.kids.insert(d_.kids.end(), stack_.begin() + static_cast<std::ptrdiff_t>(from), stack_.end());
    stack_.resize(from);
  }

  Doc& d_;
  std::unordered_map<std::string, std::uint32_t> tag_ids_;   // tags other than "", "?", "!"
  std::vector<std::uint32_t> anchors_;                       // anchor (from 1) -> node
  std::vector<std::pair<std::uint32_t, std::size_t>> open_;  // collection, start in stack_
  std::vector<std::uint32_t> stack_;                         // children of the open collections
};

// An istream over the text, without copying it.
class TextBuffer : public std::streambuf {
 public:
  explicit TextBuffer(std::string& text) {
    setg(text.data(), text.data(), text.data() + text.size());
  }
};

}  // namespace

namespace {
// Where a document has its first node (none: an empty document, as a trailing "---").
class FirstNode : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> mark;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m) {
    if (!mark) mark = m;
  }
};
}  // namespace

void parseDocument(Doc& d) {
  TextBuffer buffer(d.text);
  std::istream in(&buffer);
  YAML::Parser parser(in);
  Builder builder(d);
  parser.HandleNextDocument(builder);  // the first document, as YAML::Load
  // YAML::Load ignores the rest; a second document with content would be lost silently. The
  // next document only: on some malformed streams yaml-cpp reports empty documents without
  // end (found by the scene loader's fuzz target), so no loop over them.
  FirstNode next;
  parser.HandleNextDocument(next);
  if (next.mark) throw ExtraDocument(*next.mark);
}

bool isExplicitNull(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size()) return false;
  const std::string rest = text.substr(static_cast<std::size_t>(pos), 4);
  return rest[0] == '~' || rest == "null" || rest == "Null" || rest == "NULL";
}

int dashBefore(const std::string& text, int pos, int* newlines) {
  if (pos < 0 || static_cast<std::size_t>(pos) > text.size()) return -1;
  std::size_t line_start = text.rfind('\n', pos == 0 ? 0 : static_cast<std::size_t>(pos - 1));
  *newlines = 0;
  while (line_start != std::string::npos && line_start > 0) {
    ++*newlines;
    const std::size_t prev_start = text.rfind('\n', line_start - 1);
    const std::size_t begin = prev_start == std::string::npos ? 0 : prev_start + 1;
    std::size_t end = line_start;
    for (std::size_t i = begin; i < line_start; ++i) {
      if (text[i] == '#' && (i == begin || text[i - 1] == ' ' || text[i - 1] == '\t')) {
        end = i;
        break;
      }
    }
    while (end > begin && (text[end - 1] == ' ' || text[end - 1] == '\t' || text[end - 1] == '\r'))
      --end;
    if (end > begin) return text[end - 1] == '-' ? static_cast<int>(end - 1) : -1;
    if (prev_start == std::string::npos) break;
    line_start = prev_start;
  }
  return -1;
}

std::string renderFlow(const Doc& d, std::uint32_t i, std::size_t budget) {
  const Doc::Node& n = d.node(i);
  switch (n.type) {
    case Doc::kUndefined:
      return "nothing";
    case Doc::kNull:
      return "null";
    case Doc::kScalar: {
      const std::string v = d.scalars.substr(n.first, std::min<std::size_t>(n.count, budget + 4));
      return d.tags[n.tag] == "!" ? "\"" + v + "\"" : v;
    }
    case Doc::kSequence: {
      std::string s = "[";
      std::size_t k = 0;
      for (; k < n.count && s.size() <= kMaxDescribe && s.size() <= budget; ++k)
        s += (k ? ", " : "") + renderFlow(d, d.kid(i, k), budget - std::min(budget, s.size()));
      return s + (k < n.count ? ", ...]" : "]");
    }
    case Doc::kMap: {
      std::string s = "{";
      std::size_t k = 0;
      for (; k < n.count && s.size() <= kMaxDescribe && s.size() <= budget; ++k) {
        s += (k ? ", " : "") + renderFlow(d, d.kid(i, 2 * k), budget - std::min(budget, s.size()));
        s += ": " + renderFlow(d, d.kid(i, 2 * k + 1), budget - std::min(budget, s.size()));
      }
      return s + (k < n.count ? ", ...}" : "}");
    }
  }
  return "?";
}

YAML::Node toYaml(const Doc& d, std::uint32_t i,
                  std::unordered_map<std::uint32_t, YAML::Node>& done) {
  if (i == Doc::kNone) return YAML::Node();
  const auto found = done.find(i);
  if (found != done.end()) return found->second;
  const Doc::Node& n = d.node(i);
  YAML::Node out;
  switch (n.type) {
    case Doc::kUndefined:
    case Doc::kNull:
      out = YAML::Node(YAML::NodeType::Null);
      break;
    case Doc::kScalar:
      out = YAML::Node(d.scalar(i));
      break;
    case Doc::kSequence:
      out = YAML::Node(YAML::NodeType::Sequence);
      break;
    case Doc::kMap:
      out = YAML::Node(YAML::NodeType::Map);
      break;
  }
  if (!d.tags[n.tag].empty()) out.SetTag(d.tags[n.tag]);
  done.emplace(i, out);
  for (std::size_t k = 0; n.type == Doc::kSequence && k < n.count; ++k)
    out.push_back(toYaml(d, d.kid(i, k), done));
  for (std::size_t k = 0; n.type == Doc::kMap && k < n.count; ++k)
    out.force_insert(toYaml(d, d.kid(i, 2 * k), done), toYaml(d, d.kid(i, 2 * k + 1), done));
  return out;
}

}  // namespace pgb
