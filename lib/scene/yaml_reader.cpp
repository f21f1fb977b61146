#include "scene/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <istream>
#include <limits>
#include <set>
#include <streambuf>
#include <unordered_map>

#include "core/input_file.h"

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

namespace {

using Doc = YamlNode::Doc;

constexpr std::size_t kMaxDescribe = 60;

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

bool isExplicitNull(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size()) return false;
  const std::string rest = text.substr(static_cast<std::size_t>(pos), 4);
  return rest[0] == '~' || rest == "null" || rest == "Null" || rest == "NULL";
}

// yaml-cpp places an empty (implicit null) sequence entry at the token after it,
// often on a later line. Find the "-" that introduced it: the last character of the
// closest preceding line that is not blank or a comment. Returns -1 if none; else
// *newlines is the number of line breaks between the dash and pos.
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

// Flow-style rendering for messages, at most about `budget` characters: long collections are
// cut short with ", ..." (so a cut list never looks complete); describe() then cuts the
// text itself. The budget also bounds the recursion.
std::string render(const Doc& d, std::uint32_t i, std::size_t budget) {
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
        s += (k ? ", " : "") + render(d, d.kid(i, k), budget - std::min(budget, s.size()));
      return s + (k < n.count ? ", ...]" : "]");
    }
    case Doc::kMap: {
      std::string s = "{";
      std::size_t k = 0;
      for (; k < n.count && s.size() <= kMaxDescribe && s.size() <= budget; ++k) {
        s += (k ? ", " : "") + render(d, d.kid(i, 2 * k), budget - std::min(budget, s.size()));
        s += ": " + render(d, d.kid(i, 2 * k + 1), budget - std::min(budget, s.size()));
      }
      return s + (k < n.count ? ", ...}" : "}");
    }
  }
  return "?";
}

// The node as a yaml-cpp node; shared nodes (aliases) stay shared, and so does a node that
// holds itself (registered before its children).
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

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// Scanners of the scalar forms, one pass each (std::regex recurses per character and
// overflows the stack on long input).
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Advances i over one or more digits; false when there is none.
bool digits(const std::string& s, std::size_t& i) {
  const std::size_t from = i;
  while (i < s.size() && isDigit(s[i])) ++i;
  return i > from;
}

// YAML 1.2 core schema int and float (decimal forms):
// [-+]? ( \.[0-9]+ | [0-9]+ (\.[0-9]*)? ) ([eE][-+]?[0-9]+)?
bool isNumberSyntax(const std::string& s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits(s, i)) return false;
  } else {
    if (!digits(s, i)) return false;
    if (i < s.size() && s[i] == '.') {
      ++i;
      digits(s, i);
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (!digits(s, i)) return false;
  }
  return i == s.size();
}

// [-+]?\.(inf|Inf|INF) | \.(nan|NaN|NAN)
bool isNonFiniteSyntax(const std::string& s) {
  for (const char* form : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "-.inf", "-.Inf",
                           "-.INF", ".nan", ".NaN", ".NAN"})
    if (s == form) return true;
  return false;
}

// [-+]?[0-9]+, or \+?[0-9]+ when !allow_minus.
bool isIntegerSyntax(const std::string& s, bool allow_minus) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || (allow_minus && s[i] == '-'))) ++i;
  return digits(s, i) && i == s.size();
}

}  // namespace

YamlNode::YamlNode(std::shared_ptr<const Doc> doc, std::uint32_t index, int line, int column)
    : doc_(std::move(doc)), index_(index), line_(line), column_(column) {}

YamlNode YamlNode::parse(std::string text, const std::string& file) {
  auto doc = std::make_shared<Doc>();
  doc->file = file;
  doc->text = std::move(text);
  try {
    TextBuffer buffer(doc->text);
    std::istream in(&buffer);
    YAML::Parser parser(in);
    Builder builder(*doc);
    parser.HandleNextDocument(builder);  // the first document, as YAML::Load
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, e.mark.is_null() ? 0 : e.mark.line + 1,
                         e.mark.is_null() ? 0 : e.mark.column + 1, ""};
    throw InputError(where, "expected valid YAML, got a syntax error: " + e.msg);
  }
  // An empty document is null.
  if (doc->root == Doc::kNone) {
    doc->nodes.push_back(Doc::Node{Doc::kNull, 0, -1, -1, -1, 0, 0});
    doc->root = static_cast<std::uint32_t>(doc->nodes.size() - 1);
  }
  const Doc::Node& r = doc->node(doc->root);
  int line = 1;
  int column = 1;
  if (r.type != Doc::kNull && r.line >= 0) {
    line = r.line + 1;
    column = r.column + 1;
  }
  const std::uint32_t root = doc->root;
  return YamlNode(std::move(doc), root, line, column);
}

YamlNode YamlNode::load(const std::string& path) { return parse(readInputFile(path), path); }

YAML::Node YamlNode::raw() const {
  std::unordered_map<std::uint32_t, YAML::Node> done;
  return toYaml(*doc_, index_, done);
}

const std::string& YamlNode::tag() const { return doc_->tags[doc_->node(index_).tag]; }

std::string YamlNode::path() const {
  const std::string parent = parent_path_ ? *parent_path_ : std::string();
  switch (step_) {
    case Step::Root:
      return parent;
    case Step::Index:
      return parent + "[" + std::to_string(step_value_) + "]";
    case Step::Key: {
      const std::string key = doc_->scalar(step_value_);
      return parent.empty() ? key : parent + "." + key;
    }
  }
  return parent;
}

std::shared_ptr<const std::string> YamlNode::pathPointer() const {
  if (step_ == Step::Root && parent_path_) return parent_path_;
  return std::make_shared<const std::string>(path());
}

bool YamlNode::isNull() const { return doc_->node(index_).type == Doc::kNull; }
bool YamlNode::isScalar() const { return doc_->node(index_).type == Doc::kScalar; }
bool YamlNode::isSequence() const { return doc_->node(index_).type == Doc::kSequence; }
bool YamlNode::isMap() const { return doc_->node(index_).type == Doc::kMap; }

const std::string& YamlNode::file() const { return doc_->file; }

SourceLocation YamlNode::where() const {
  return SourceLocation{doc_->file, line_, column_, path()};
}

void YamlNode::fail(const std::string& expected, const std::string& note) const {
  std::string msg = "expected " + expected + ", got " + describe();
  if (!note.empty()) msg += " (" + note + ")";
  throw InputError(where(), msg);
}

void YamlNode::error(const std::string& message) const { throw InputError(where(), message); }

std::string YamlNode::describe() const {
  std::string s = render(*doc_, index_, kMaxDescribe + 4);
  if (s.size() > kMaxDescribe + 3) s = s.substr(0, kMaxDescribe) + "...";
  return s;
}

YamlNode YamlNode::child(std::uint32_t index, std::shared_ptr<const std::string> parent_path,
                         Step step, std::uint32_t step_value, std::uint32_t key_node) const {
  const Doc::Node& n = doc_->node(index);
  int pos = n.pos, mark_line = n.line, mark_column = n.column;
  int line = line_;
  int column = column_;
  bool placed = false;
  if (n.type == Doc::kNull && !isExplicitNull(doc_->text, pos)) {
    // Implicit nulls carry the mark of the next token; use the key or the dash.
    const Doc::Node& key = doc_->node(key_node);
    if (key_node != Doc::kNone && key.line >= 0) {
      mark_line = key.line;
      mark_column = key.column;
    } else {
      int newlines = 0;
      const int dash = dashBefore(doc_->text, pos, &newlines);
      if (dash >= 0 && mark_line >= 0) {
        const auto at = static_cast<std::size_t>(dash);
        const std::size_t nl = doc_->text.rfind('\n', at);
        const std::size_t line_begin = nl == std::string::npos ? 0 : nl + 1;
        line = mark_line + 1 - newlines;
        column = static_cast<int>(at - line_begin) + 1;
        placed = true;
      }
    }
  }
  if (!placed && mark_line >= 0) {
    line = mark_line + 1;
    column = mark_column + 1;
  }
  YamlNode out(doc_, index, line, column);
  out.parent_path_ = std::move(parent_path);
  out.step_ = step;
  out.step_value_ = step_value;
  return out;
}

void YamlNode::requireMap() const {
  if (!isMap()) fail("a map");
}

void YamlNode::requireSequence() const {
  if (!isSequence()) fail("a list");
}

double YamlNode::number() const {
  if (!isScalar()) fail("a number");
  const std::string s = doc_->scalar(index_);
  if (tag() != "!" && isNonFiniteSyntax(s)) fail("a finite number");
  if (tag() == "!" || !isNumberSyntax(s)) fail("a number");
  const double v = std::strtod(s.c_str(), nullptr);  // overflow gives inf
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

int YamlNode::integer() const {
  if (!isScalar() || tag() == "!" || !isIntegerSyntax(doc_->scalar(index_), true)) {
    fail("an integer");
  }
  errno = 0;
  const long long v = std::strtoll(doc_->scalar(index_).c_str(), nullptr, 10);
  if (errno == ERANGE || v < INT_MIN || v > INT_MAX) fail("an integer within int range");
  return static_cast<int>(v);
}

std::uint64_t YamlNode::unsignedInteger() const {
  if (!isScalar() || tag() == "!" || !isIntegerSyntax(doc_->scalar(index_), false)) {
    fail("a non-negative integer");
  }
  errno = 0;
  const unsigned long long v = std::strtoull(doc_->scalar(index_).c_str(), nullptr, 10);
  if (errno == ERANGE || v > UINT64_MAX) fail("a non-negative integer below 2^64");
  return static_cast<std::uint64_t>(v);
}

std::string YamlNode::string() const {
  if (!isScalar()) fail("a string");
  return doc_->scalar(index_);
}

bool YamlNode::boolean() const {
  if (isScalar() && tag() != "!") {
    const std::string s = doc_->scalar(index_);
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("true or false");
}

std::size_t YamlNode::size() const {
  requireSequence();
  return doc_->node(index_).count;
}

YamlNode YamlNode::at(std::size_t i) const {
  requireSequence();
  const std::uint32_t kid = i < doc_->node(index_).count ? doc_->kid(index_, i) : Doc::kNone;
  return child(kid, pathPointer(), Step::Index, static_cast<std::uint32_t>(i), Doc::kNone);
}

std::vector<YamlNode> YamlNode::items() const {
  requireSequence();
  const std::shared_ptr<const std::string> path = pathPointer();  // one for all items
  const std::size_t n = doc_->node(index_).count;
  std::vector<YamlNode> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(
        child(doc_->kid(index_, i), path, Step::Index, static_cast<std::uint32_t>(i), Doc::kNone));
  return out;
}

std::vector<double> YamlNode::numbers() const {
  if (!isSequence()) fail("a list of numbers");
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.number());
  return out;
}

std::vector<double> YamlNode::numbers(std::size_t n) const {
  const std::string what = "a list of " + std::to_string(n) + (n == 1 ? " number" : " numbers");
  if (!isSequence() || size() != n) fail(what);
  return numbers();
}

bool YamlNode::has(const std::string& key) const { return find(key).has_value(); }

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  requireMap();
  const Doc::Node& n = doc_->node(index_);
  for (std::size_t k = 0; k < n.count; ++k) {
    const std::uint32_t key_node = doc_->kid(index_, 2 * k);
    const Doc::Node& kn = doc_->node(key_node);
    if (kn.type == Doc::kScalar && kn.count == key.size() &&
        doc_->scalars.compare(kn.first, kn.count, key) == 0) {
      return child(doc_->kid(index_, 2 * k + 1), pathPointer(), Step::Key, key_node, key_node);
    }
  }
  return std::nullopt;
}

YamlNode YamlNode::get(const std::string& key, const std::string& what) const {
  if (auto v = find(key)) return *v;
  const std::string here = path();
  throw InputError(
      SourceLocation{doc_->file, line_, column_, here.empty() ? key : here + "." + key},
      "expected " + what + " (required key), got nothing");
}

void YamlNode::checkKeys(const std::vector<std::string>& allowed) const {
  requireMap();
  const std::shared_ptr<const std::string> here = pathPointer();
  std::set<std::string> seen;
  const Doc::Node& n = doc_->node(index_);
  for (std::size_t k = 0; k < n.count; ++k) {
    const std::uint32_t key_node = doc_->kid(index_, 2 * k);
    const YamlNode key = child(key_node, here, Step::Root, 0, Doc::kNone);
    if (!key.isScalar()) key.fail("a scalar key");
    const std::string name = doc_->scalar(key_node);
    const std::string path = here->empty() ? name : *here + "." + name;
    const SourceLocation at{doc_->file, key.line(), key.column(), path};
    bool known = false;
    for (const auto& a : allowed) known |= (a == name);
    if (!known) {
      throw InputError(at, "expected one of the keys {" + joinKeys(allowed) +
                               "}, got unknown key " + key.describe());
    }
    if (!seen.insert(name).second) throw InputError(at, "expected each key once, got it twice");
  }
}

std::vector<std::string> YamlNode::keys() const {
  requireMap();
  std::vector<std::string> out;
  const Doc::Node& n = doc_->node(index_);
  for (std::size_t k = 0; k < n.count; ++k) {
    const std::uint32_t key_node = doc_->kid(index_, 2 * k);
    if (doc_->node(key_node).type == Doc::kScalar) out.push_back(doc_->scalar(key_node));
  }
  return out;
}

double YamlNode::getNumber(const std::string& key) const { return get(key, "a number").number(); }

double YamlNode::getNumber(const std::string& key, double fallback) const {
  auto v = find(key);
  return v ? v->number() : fallback;
}

int YamlNode::getInt(const std::string& key) const { return get(key, "an integer").integer(); }

int YamlNode::getInt(const std::string& key, int fallback) const {
  auto v = find(key);
  return v ? v->integer() : fallback;
}

std::string YamlNode::getString(const std::string& key) const {
  return get(key, "a string").string();
}

std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
  auto v = find(key);
  return v ? v->string() : fallback;
}

bool YamlNode::getBool(const std::string& key) const { return get(key, "true or false").boolean(); }

bool YamlNode::getBool(const std::string& key, bool fallback) const {
  auto v = find(key);
  return v ? v->boolean() : fallback;
}

std::vector<double> YamlNode::getNumbers(const std::string& key) const {
  return get(key, "a list of numbers").numbers();
}

std::vector<double> YamlNode::getNumbers(const std::string& key, std::size_t n) const {
  return get(key, "a list of " + std::to_string(n) + (n == 1 ? " number" : " numbers")).numbers(n);
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v + 0.0);  // + 0.0 prints -0 as 0
  return buf;
}

std::string formatNumbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatNumber(v[i]);
  return s + "]";
}

}  // namespace pgb
