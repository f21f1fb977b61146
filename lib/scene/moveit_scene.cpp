#include "scene/moveit_scene.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>

#include "core/error.h"
#include "core/mesh.h"
#include "scene/yaml_document.h"
#include "scene/yaml_geometry.h"
#include "scene/yaml_reader.h"

namespace pgb {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string shorten(const std::string& s) {
  return s.size() > kMaxDescribe + 3 ? s.substr(0, kMaxDescribe) + "..." : s;
}

// Whitespace-separated tokens, read the way std::istream's operator>> reads them, and
// whole lines, read the way std::getline does; positions for messages.
class Cursor {
 public:
  struct Token {
    std::string text;
    std::size_t pos = 0;
    bool eof = false;
    std::string describe() const { return eof ? "end of file" : shorten(text); }
  };

  Cursor(const std::string& text, const std::string& file) : text_(text), file_(file) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i) {
      if (text_[i] == '\n') line_starts_.push_back(i + 1);
    }
  }

  Token next() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
    Token t;
    t.pos = pos_;
    if (pos_ >= text_.size()) {
      t.eof = true;
      return t;
    }
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    t.text = text_.substr(begin, pos_ - begin);
    return t;
  }

  /// The next token, without moving past it.
  Token peek() {
    const std::size_t keep = pos_;
    Token t = next();
    pos_ = keep;
    return t;
  }

  /// The rest of the current line (without its '\n'); moves to the next line. `at` is set
  /// to where its first non-blank character is.
  std::string restOfLine(std::size_t* at) {
    const std::size_t begin = pos_;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) end = text_.size();
    pos_ = std::min(end + 1, text_.size());
    std::size_t first = begin;
    while (first < end && isSpace(text_[first])) ++first;
    *at = first;
    return text_.substr(begin, end - begin);
  }

  std::size_t pos() const { return pos_; }
  const std::string& text() const { return text_; }

  SourceLocation where(std::size_t pos, const std::string& key) const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), pos);
    const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
    const std::size_t column = pos - line_starts_[line - 1] + 1;
    return SourceLocation{file_, static_cast<int>(line), static_cast<int>(column), key};
  }

  [[noreturn]] void fail(std::size_t pos, const std::string& key, const std::string& expected,
                         const std::string& got, const std::string& note = "") const {
    std::string msg = "expected " + expected + ", got " + got;
    if (!note.empty()) msg += " (" + note + ")";
    throw InputError(where(pos, key), msg);
  }
  [[noreturn]] void fail(const Token& t, const std::string& key, const std::string& expected,
                         const std::string& note = "") const {
    fail(t.pos, key, expected, t.describe(), note);
  }

  double number(const std::string& key) {
    static const std::regex syntax(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
    static const std::regex non_finite(R"([-+]?(inf|Inf|INF|infinity|nan|NaN|NAN))");
    const Token t = next();
    if (!t.eof && std::regex_match(t.text, non_finite)) fail(t, key, "a finite number");
    if (t.eof || !std::regex_match(t.text, syntax)) fail(t, key, "a number");
    const double v = std::strtod(t.text.c_str(), nullptr);
    if (!std::isfinite(v)) fail(t, key, "a finite number");
    return v;
  }

  std::vector<double> numbers(std::size_t n, const std::string& key, std::size_t* first,
                              std::string* got) {
    std::vector<double> v;
    const std::size_t before = pos_;
    for (std::size_t i = 0; i < n; ++i) v.push_back(number(key));
    std::size_t at = before;
    while (at < text_.size() && isSpace(text_[at])) ++at;
    *first = at;
    std::vector<std::string> words;
    for (std::size_t i = at; i < pos_;) {
      std::size_t e = i;
      while (e < pos_ && !isSpace(text_[e])) ++e;
      if (e > i) words.push_back(text_.substr(i, e - i));
      i = e + 1;
    }
    got->clear();
    for (const auto& w : words) *got += (got->empty() ? "" : " ") + w;
    *got = shorten(*got);
    return v;
  }

  unsigned count(const std::string& key, const std::string& what, unsigned min) {
    static const std::regex syntax(R"([0-9]+)");
    const Token t = next();
    if (t.eof || !std::regex_match(t.text, syntax)) fail(t, key, what);
    errno = 0;
    const unsigned long long v = std::strtoull(t.text.c_str(), nullptr, 10);
    if (errno == ERANGE || v < min || v > 1000000) fail(t, key, what);
    return static_cast<unsigned>(v);
  }

  // MoveIt's pose text: "x y z" then "x y z w".
  Iso3 pose(const std::string& key) {
    std::size_t at = 0;
    std::string got;
    const std::vector<double> p = numbers(3, key + ".position", &at, &got);
    const std::vector<double> q = numbers(4, key + ".orientation", &at, &got);
    Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);  // Eigen's constructor takes w first
    const double norm = r.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      fail(at, key + ".orientation", "a unit quaternion x y z w (|norm - 1| <= 0.02)", got,
           "norm " + formatNumber(norm));
    }
    r.normalize();
    return makePose(Vec3(p[0], p[1], p[2]), r);
  }

 private:
  const std::string& text_;
  const std::string& file_;
  std::vector<std::size_t> line_starts_;
  std::size_t pos_ = 0;
};

// MoveIt's test for the newer format: the line after the first line starting with "*"
// (an object's pose "x y z") holds a space; in the older one it is the shape count.
bool hasPoseLines(const std::string& text, std::size_t from) {
  std::size_t at = from;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const bool marker = end > at && text[at] == '*';
    at = end + 1;
    if (marker) {
      if (at >= text.size()) return false;
      std::size_t next_end = text.find('\n', at);
      if (next_end == std::string::npos) next_end = text.size();
      return trim(text.substr(at, next_end - at)).find(' ') != std::string::npos;
    }
  }
  return false;
}

// A mesh after its "mesh" line: "V T", V vertex lines "x y z", T triangle lines "i j k"
// (geometric_shapes' saveAsText).
Shape readMesh(Cursor& in, const std::string& key) {
  const unsigned nv =
      in.count(key + ".vertices", "the number of the mesh's vertices (3 or more)", 3);
  const unsigned nt =
      in.count(key + ".triangles", "the number of the mesh's triangles (1 or more)", 1);
  std::vector<Vec3> vertices;
  vertices.reserve(nv);
  for (unsigned v = 0; v < nv; ++v) {
    std::size_t at = 0;
    std::string got;
    const std::vector<double> x =
        in.numbers(3, key + ".vertices[" + std::to_string(v) + "]", &at, &got);
    vertices.emplace_back(x[0], x[1], x[2]);
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(nt);
  std::vector<std::size_t> where;
  for (unsigned f = 0; f < nt; ++f) {
    const std::string fkey = key + ".triangles[" + std::to_string(f) + "]";
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const Cursor::Token peek = in.peek();
      if (c == 0) where.push_back(peek.pos);
      tri[static_cast<std::size_t>(c)] =
          static_cast<int>(in.count(fkey, "a vertex index in [0, " + std::to_string(nv) + ")", 0));
    }
    triangles.push_back(tri);
  }
  try {
    return Shape::fromMesh(TriangleMesh::make(std::move(vertices), std::move(triangles)));
  } catch (const InvalidMesh& e) {
    // The triangle named, if the message names one.
    const std::string msg = e.what();
    std::size_t pos = where.empty() ? in.pos() : where.front();
    const std::string tag = "triangle ";
    if (msg.rfind(tag, 0) == 0) {
      const std::size_t f = std::strtoul(msg.c_str() + tag.size(), nullptr, 10);
      if (f < where.size()) pos = where[f];
    }
    in.fail(pos, key, "a valid mesh", "an invalid one", msg);
  }
}

Shape readShape(Cursor& in, const std::string& key) {
  const Cursor::Token type = in.next();
  const std::string what = "one of box, sphere, cylinder, mesh";
  std::size_t count = 0;
  std::string dims_what;
  if (type.text == "box") {
    count = 3;
    dims_what = "3 positive numbers (x y z) for a box";
  } else if (type.text == "sphere") {
    count = 1;
    dims_what = "1 positive number (radius) for a sphere";
  } else if (type.text == "cylinder") {
    count = 2;
    dims_what = "2 positive numbers (radius length) for a cylinder";
  } else if (type.text == "mesh") {
    return readMesh(in, key);
  } else if (type.text == "plane" || type.text == "cone") {
    in.fail(type, key + ".type", what,
            type.text + "s are not supported: obstacles are boxes, spheres, cylinders and meshes");
  } else {
    in.fail(type, key + ".type", what);
  }
  std::size_t at = 0;
  std::string got;
  const std::vector<double> d = in.numbers(count, key + ".dimensions", &at, &got);
  for (double x : d) {
    if (!(x > 0.0)) in.fail(at, key + ".dimensions", dims_what, got);
  }
  if (count == 3) return Shape::box(Vec3(d[0], d[1], d[2]));
  if (count == 1) return Shape::sphere(d[0]);
  return Shape::cylinder(d[0], d[1]);  // MoveIt's text: radius, then length
}

}  // namespace

MoveItScene parseMoveItScene(const std::string& text, const std::string& file_for_messages) {
  Cursor in(text, file_for_messages);
  MoveItScene scene;
  std::size_t at = 0;
  scene.name = trim(in.restOfLine(&at));
  scene.pose_lines = hasPoseLines(text, in.pos());
  std::map<std::string, std::string> first_use;  // id -> key of its object
  for (;;) {
    const std::string key = "collision_objects[" + std::to_string(scene.objects.size()) + "]";
    const Cursor::Token marker = in.next();
    if (marker.eof || (marker.text != "*" && marker.text != ".")) {
      in.fail(marker, key,
              "an object marker \"*\" (followed by the object's id) or the end marker \".\"");
    }
    if (marker.text == ".") {
      const Cursor::Token rest = in.next();
      if (!rest.eof) in.fail(rest, "", "nothing after the end marker \".\"");
      return scene;
    }
    MoveItSceneObject obj;
    obj.line = in.where(marker.pos, "").line;
    std::size_t id_at = 0;
    obj.id = trim(in.restOfLine(&id_at));
    if (obj.id.empty()) {
      in.fail(marker.pos + 1, key + ".id", "an object id after \"*\" on its line", "nothing");
    }
    auto [it, inserted] = first_use.emplace(obj.id, key);
    if (!inserted) {
      in.fail(id_at, key + ".id", "a unique id", shorten(obj.id),
              "already the id of " + it->second);
    }
    if (scene.pose_lines) obj.pose = in.pose(key + ".pose");
    const unsigned shapes =
        in.count(key + ".primitives", "the number of the object's shapes (1 or more)", 1);
    for (unsigned j = 0; j < shapes; ++j) {
      const std::string jkey = "[" + std::to_string(j) + "]";
      Shape s = readShape(in, key + ".primitives" + jkey);
      s.pose = obj.pose * in.pose(key + ".primitive_poses" + jkey);
      std::size_t color_at = 0;
      std::string got;
      in.numbers(4, key + ".primitives" + jkey + ".color", &color_at, &got);
      obj.shapes.push_back(s);
    }
    if (scene.pose_lines) {
      const unsigned subframes =
          in.count(key + ".subframe_names", "the number of the object's subframes", 0);
      for (unsigned k = 0; k < subframes; ++k) {
        const std::string kkey = "[" + std::to_string(k) + "]";
        const Cursor::Token name = in.next();
        if (name.eof) in.fail(name, key + ".subframe_names" + kkey, "a subframe name");
        in.pose(key + ".subframe_poses" + kkey);
      }
    }
    scene.objects.push_back(std::move(obj));
  }
}

}  // namespace pgb
