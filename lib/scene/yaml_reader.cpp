#include "scene/yaml_reader.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace pgb {

struct YamlNode::Doc {
  std::string file;
  std::string text;
};

namespace {

constexpr std::size_t kMaxDescribe = 60;

bool isExplicitNull(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size()) return false;
  const std::string rest = text.substr(static_cast<std::size_t>(pos), 4);
  return rest[0] == '~' || rest == "null" || rest == "Null" || rest == "NULL";
}

// yaml-cpp places an empty (implicit null) sequence entry at the token after it,
// often on a later line. Find the "-" that introduced it: the last character of the
// closest preceding line that is not blank or a comment. Returns -1 if none.
int dashBefore(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) > text.size()) return -1;
  std::size_t line_start = text.rfind('\n', pos == 0 ? 0 : static_cast<std::size_t>(pos - 1));
  while (line_start != std::string::npos && line_start > 0) {
    const std::size_t prev_start = text.rfind('\n', line_start - 1);
    const std::size_t begin = prev_start == std::string::npos ? 0 : prev_start + 1;
    std::string line = text.substr(begin, line_start - begin);
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        line.resize(i);
        break;
      }
    }
    std::size_t end = line.find_last_not_of(" \t\r");
    if (end != std::string::npos) {
      return line[end] == '-' ? static_cast<int>(begin + end) : -1;
    }
    if (prev_start == std::string::npos) break;
    line_start = prev_start;
  }
  return -1;
}

void positionOf(const std::string& text, int pos, int* line, int* column) {
  int l = 1;
  int c = 1;
  for (int i = 0; i < pos && static_cast<std::size_t>(i) < text.size(); ++i) {
    if (text[static_cast<std::size_t>(i)] == '\n') {
      ++l;
      c = 1;
    } else {
      ++c;
    }
  }
  *line = l;
  *column = c;
}

std::string render(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return n.Tag() == "!" ? "\"" + n.Scalar() + "\"" : n.Scalar();
    // Long collections are cut short with ", ..." (so a cut list never looks complete);
    // describe() then cuts the text itself.
    case YAML::NodeType::Sequence: {
      std::string s = "[";
      std::size_t i = 0;
      for (; i < n.size() && s.size() <= kMaxDescribe; ++i) s += (i ? ", " : "") + render(n[i]);
      return s + (i < n.size() ? ", ...]" : "]");
    }
    case YAML::NodeType::Map: {
      std::string s = "{";
      auto it = n.begin();
      for (bool first = true; it != n.end() && s.size() <= kMaxDescribe; ++it, first = false) {
        s += (first ? "" : ", ") + render(it->first) + ": " + render(it->second);
      }
      return s + (it != n.end() ? ", ...}" : "}");
    }
  }
  return "?";
}

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

const std::regex& numberSyntax() {
  // YAML 1.2 core schema int and float (decimal forms).
  static const std::regex re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  return re;
}

const std::regex& nonFiniteSyntax() {
  static const std::regex re(R"([-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  return re;
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string path, std::shared_ptr<const Doc> doc, int line,
                   int column)
    : node_(std::move(node)),
      path_(std::move(path)),
      doc_(std::move(doc)),
      line_(line),
      column_(column) {}

YamlNode YamlNode::parse(const std::string& text, const std::string& file) {
  auto doc = std::make_shared<Doc>();
  doc->file = file;
  doc->text = text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, e.mark.is_null() ? 0 : e.mark.line + 1,
                         e.mark.is_null() ? 0 : e.mark.column + 1, ""};
    throw InputError(where, "expected valid YAML, got a syntax error: " + e.msg);
  }
  int line = 1;
  int column = 1;
  if (root.IsDefined() && !root.IsNull() && !root.Mark().is_null()) {
    line = root.Mark().line + 1;
    column = root.Mark().column + 1;
  }
  return YamlNode(root, "", doc, line, column);
}

YamlNode YamlNode::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

const std::string& YamlNode::file() const { return doc_->file; }

SourceLocation YamlNode::where() const { return SourceLocation{doc_->file, line_, column_, path_}; }

void YamlNode::fail(const std::string& expected, const std::string& note) const {
  std::string msg = "expected " + expected + ", got " + describe();
  if (!note.empty()) msg += " (" + note + ")";
  throw InputError(where(), msg);
}

void YamlNode::error(const std::string& message) const { throw InputError(where(), message); }

std::string YamlNode::describe() const {
  std::string s = render(node_);
  if (s.size() > kMaxDescribe + 3) s = s.substr(0, kMaxDescribe) + "...";
  return s;
}

YamlNode YamlNode::child(const YAML::Node& node, std::string path,
                         const YAML::Mark* fallback) const {
  YAML::Mark m = node.Mark();
  int line = line_;
  int column = column_;
  if (node.IsNull() && !isExplicitNull(doc_->text, m.pos)) {
    // Implicit nulls carry the mark of the next token; use the key or the dash.
    if (fallback != nullptr && !fallback->is_null()) {
      m = *fallback;
    } else {
      const int dash = dashBefore(doc_->text, m.pos);
      if (dash >= 0) {
        positionOf(doc_->text, dash, &line, &column);
        return YamlNode(node, std::move(path), doc_, line, column);
      }
    }
  }
  if (!m.is_null()) {
    line = m.line + 1;
    column = m.column + 1;
  }
  return YamlNode(node, std::move(path), doc_, line, column);
}

void YamlNode::requireMap() const {
  if (!node_.IsMap()) fail("a map");
}

void YamlNode::requireSequence() const {
  if (!node_.IsSequence()) fail("a list");
}

double YamlNode::number() const {
  if (!node_.IsScalar()) fail("a number");
  const std::string& s = node_.Scalar();
  if (node_.Tag() != "!" && std::regex_match(s, nonFiniteSyntax())) fail("a finite number");
  if (node_.Tag() == "!" || !std::regex_match(s, numberSyntax())) fail("a number");
  const double v = std::strtod(s.c_str(), nullptr);  // overflow gives inf
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

int YamlNode::integer() const {
  static const std::regex re(R"([-+]?[0-9]+)");
  if (!node_.IsScalar() || node_.Tag() == "!" || !std::regex_match(node_.Scalar(), re)) {
    fail("an integer");
  }
  errno = 0;
  const long long v = std::strtoll(node_.Scalar().c_str(), nullptr, 10);
  if (errno == ERANGE || v < INT_MIN || v > INT_MAX) fail("an integer within int range");
  return static_cast<int>(v);
}

std::uint64_t YamlNode::unsignedInteger() const {
  static const std::regex re(R"(\+?[0-9]+)");
  if (!node_.IsScalar() || node_.Tag() == "!" || !std::regex_match(node_.Scalar(), re)) {
    fail("a non-negative integer");
  }
  errno = 0;
  const unsigned long long v = std::strtoull(node_.Scalar().c_str(), nullptr, 10);
  if (errno == ERANGE || v > UINT64_MAX) fail("a non-negative integer below 2^64");
  return static_cast<std::uint64_t>(v);
}

std::string YamlNode::string() const {
  if (!node_.IsScalar()) fail("a string");
  return node_.Scalar();
}

bool YamlNode::boolean() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("true or false");
}

std::size_t YamlNode::size() const {
  requireSequence();
  return node_.size();
}

YamlNode YamlNode::at(std::size_t i) const {
  requireSequence();
  return child(node_[i], path_ + "[" + std::to_string(i) + "]", nullptr);
}

std::vector<YamlNode> YamlNode::items() const {
  requireSequence();
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<double> YamlNode::numbers() const {
  if (!node_.IsSequence()) fail("a list of numbers");
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.number());
  return out;
}

std::vector<double> YamlNode::numbers(std::size_t n) const {
  const std::string what = "a list of " + std::to_string(n) + (n == 1 ? " number" : " numbers");
  if (!node_.IsSequence() || node_.size() != n) fail(what);
  return numbers();
}

bool YamlNode::has(const std::string& key) const {
  requireMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  requireMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      const YAML::Mark key_mark = it->first.Mark();
      return child(it->second, path_.empty() ? key : path_ + "." + key, &key_mark);
    }
  }
  return std::nullopt;
}

YamlNode YamlNode::get(const std::string& key, const std::string& what) const {
  if (auto v = find(key)) return *v;
  const std::string path = path_.empty() ? key : path_ + "." + key;
  throw InputError(SourceLocation{doc_->file, line_, column_, path},
                   "expected " + what + " (required key), got nothing");
}

void YamlNode::checkKeys(const std::vector<std::string>& allowed) const {
  requireMap();
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YamlNode key = child(it->first, path_, nullptr);
    if (!it->first.IsScalar()) key.fail("a scalar key");
    const std::string& k = it->first.Scalar();
    const std::string path = path_.empty() ? k : path_ + "." + k;
    const SourceLocation at{doc_->file, key.line(), key.column(), path};
    bool known = false;
    for (const auto& a : allowed) known |= (a == k);
    if (!known) {
      throw InputError(at, "expected one of the keys {" + joinKeys(allowed) +
                               "}, got unknown key " + key.describe());
    }
    if (!seen.insert(k).second) throw InputError(at, "expected each key once, got it twice");
  }
}

std::vector<std::string> YamlNode::keys() const {
  requireMap();
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar()) out.push_back(it->first.Scalar());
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
