#include "scene/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <unordered_map>

#include "core/input_file.h"
#include "scene/yaml_document.h"

namespace pgb {
namespace {

using Doc = YamlNode::Doc;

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
    parseDocument(*doc);
  } catch (const ExtraDocument& e) {
    SourceLocation where{file, e.mark.line + 1, e.mark.column + 1, ""};
    throw InputError(where,
                     "expected one YAML document, got a second (after a \"---\" line): every "
                     "setting must be in the first");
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
  std::string s = renderFlow(*doc_, index_, kMaxDescribe + 4);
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
