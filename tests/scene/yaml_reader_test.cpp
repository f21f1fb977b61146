#include "scene/yaml_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_file.h"
#include "core/rng.h"
#include "scene/yaml_geometry.h"

namespace pgb {
namespace {

// The message of the InputError thrown by f, or "" if none.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, TypedGettersAndDefaults) {
  const YamlNode n = YamlNode::parse(
      "a: 1.5\nb: -3\nc: hello\nd: true\ne: [1, 2e-3, -.5]\nf: {g: [4, 5]}\nh: False\n", "t.yaml");
  n.checkKeys({"a", "b", "c", "d", "e", "f", "h"});
  EXPECT_DOUBLE_EQ(n.getNumber("a"), 1.5);
  EXPECT_DOUBLE_EQ(n.getNumber("b"), -3.0);
  EXPECT_EQ(n.getInt("b"), -3);
  EXPECT_EQ(n.getString("c"), "hello");
  EXPECT_TRUE(n.getBool("d"));
  EXPECT_FALSE(n.getBool("h"));
  EXPECT_EQ(n.getNumbers("e"), (std::vector<double>{1.0, 0.002, -0.5}));
  EXPECT_EQ(n.get("f").getNumbers("g", 2), (std::vector<double>{4.0, 5.0}));
  EXPECT_DOUBLE_EQ(n.getNumber("zz", 7.0), 7.0);
  EXPECT_EQ(n.getInt("zz", 3), 3);
  EXPECT_EQ(n.getString("zz", "x"), "x");
  EXPECT_TRUE(n.getBool("zz", true));
  EXPECT_EQ(n.keys(), (std::vector<std::string>{"a", "b", "c", "d", "e", "f", "h"}));
  EXPECT_EQ(n.get("e").at(2).path(), "e[2]");
  EXPECT_EQ(n.get("f").get("g").path(), "f.g");
  EXPECT_EQ(n.get("f").get("g").line(), 6);
  EXPECT_EQ(n.get("f").get("g").column(), 8);
}

TEST(YamlReader, StrictScalars) {
  const YamlNode n = YamlNode::parse(
      "q: \"1.0\"\nnan: .NaN\ninf: -.inf\nbig: 1e999\nword: nan\nfrac: 2.5\nyes: yes\n"
      "huge: 99999999999\n",
      "t.yaml");
  EXPECT_EQ(errorOf([&] { n.getNumber("q"); }), "t.yaml:1:4: q: expected a number, got \"1.0\"");
  EXPECT_EQ(errorOf([&] { n.getNumber("nan"); }),
            "t.yaml:2:6: nan: expected a finite number, got .NaN");
  EXPECT_EQ(errorOf([&] { n.getNumber("inf"); }),
            "t.yaml:3:6: inf: expected a finite number, got -.inf");
  EXPECT_EQ(errorOf([&] { n.getNumber("big"); }),
            "t.yaml:4:6: big: expected a finite number, got 1e999");
  EXPECT_EQ(errorOf([&] { n.getNumber("word"); }), "t.yaml:5:7: word: expected a number, got nan");
  EXPECT_EQ(errorOf([&] { n.getInt("frac"); }), "t.yaml:6:7: frac: expected an integer, got 2.5");
  EXPECT_EQ(errorOf([&] { n.getBool("yes"); }), "t.yaml:7:6: yes: expected true or false, got yes");
  EXPECT_EQ(errorOf([&] { n.getInt("huge"); }),
            "t.yaml:8:7: huge: expected an integer within int range, got 99999999999");
}

TEST(YamlReader, StructureErrors) {
  const YamlNode n = YamlNode::parse(
      "top:\n  list:\n    - 1\n    -   # empty\n    - [3, x]\n  empty:\n  map: {a: 1, a: 2}\n",
      "s.yaml");
  const YamlNode top = n.get("top");
  EXPECT_EQ(errorOf([&] {
              top.checkKeys({"list", "map"});
            }),
            "s.yaml:6:3: top.empty: expected one of the keys {list, map}, got unknown key empty");
  EXPECT_EQ(errorOf([&] { top.get("map").checkKeys({"a"}); }),
            "s.yaml:7:15: top.map.a: expected each key once, got it twice");
  EXPECT_EQ(errorOf([&] { top.get("missing", "a list"); }),
            "s.yaml:2:3: top.missing: expected a list (required key), got nothing");
  // An empty entry is reported at its dash, an empty value at its key.
  EXPECT_EQ(errorOf([&] { top.get("list").at(1).number(); }),
            "s.yaml:4:5: top.list[1]: expected a number, got null");
  EXPECT_EQ(errorOf([&] { top.getNumber("empty"); }),
            "s.yaml:6:3: top.empty: expected a number, got null");
  EXPECT_EQ(errorOf([&] { top.get("list").numbers(); }),
            "s.yaml:4:5: top.list[1]: expected a number, got null");
  EXPECT_EQ(errorOf([&] { top.get("list").at(2).numbers(2); }),
            "s.yaml:5:11: top.list[2][1]: expected a number, got x");
  EXPECT_EQ(errorOf([&] { top.get("list").numbers(2); }),
            "s.yaml:3:5: top.list: expected a list of 2 numbers, got [1, null, [3, x]]");
  EXPECT_EQ(errorOf([&] { top.get("list").get("a"); }),
            "s.yaml:3:5: top.list: expected a map, got [1, null, [3, x]]");
  EXPECT_EQ(errorOf([&] { top.get("map").at(0); }),
            "s.yaml:7:8: top.map: expected a list, got {a: 1, a: 2}");
}

TEST(YamlReader, ParseErrorsAndFiles) {
  EXPECT_EQ(errorOf([] { YamlNode::parse("a: [1, 2\nb: 3\n", "p.yaml"); }),
            "p.yaml:2:2: expected valid YAML, got a syntax error: end of sequence flow not found");
  EXPECT_EQ(errorOf([] { YamlNode::load("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: expected a regular file, got nothing (no such file)");
}

// Input files are regular files within the size bound, read once: a directory, a device
// (/dev/zero once grew the process to 4 GB) and a file over the bound are refused by name.
TEST(YamlReader, InputFilesMustBeRegularAndWithinTheBound) {
  const std::string dir = ::testing::TempDir() + "pgb_yaml_reader_input_files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_EQ(errorOf([&] { YamlNode::load(dir); }),
            dir + ": expected a regular file, got a directory");
  EXPECT_EQ(errorOf([] { YamlNode::load("/dev/zero"); }),
            "/dev/zero: expected a regular file, got a character device");
  const std::string big = dir + "/big.yaml";
  std::ofstream(big) << "a: [" << std::string(3000, '1') << "]\n";
  const std::size_t before = maxInputBytes();
  setMaxInputBytes(2000);
  const std::string error = errorOf([&] { YamlNode::load(big); });
  setMaxInputBytes(before);
  EXPECT_EQ(error, big +
                       ": expected an input file of at most 2000 bytes, got 3006 bytes "
                       "(--max-input-mb raises the bound)");
  EXPECT_EQ(YamlNode::load(big).get("a").size(), 1u);
  EXPECT_EQ(inputFileHash(big), stableHash("a: [" + std::string(3000, '1') + "]\n"));
  std::filesystem::remove_all(dir);
}

// The number syntax is scanned by hand: std::regex recursed once per character and overflowed
// the stack at about 35 000 digits.
TEST(YamlReader, NumberSyntaxWithoutRecursion) {
  for (const char* ok :
       {"1", "-1", "+1", "1.", "1.5", ".5", "-.5", "1e5", "1E-5", "1.5e+3", "007", "0.0"}) {
    const YamlNode n = YamlNode::parse(std::string("v: ") + ok + "\n", "n.yaml");
    EXPECT_EQ(errorOf([&] { n.getNumber("v"); }), "") << ok;
  }
  for (const char* bad : {"1e", "e5", ".", "+", "1.2.3", "--1", "0x10", "1_000", "1e5.0", "+-1",
                          ".e5", "1 e5", "inf", "nan"}) {
    const YamlNode n = YamlNode::parse(std::string("v: '") + bad + "'\n", "n.yaml");
    // Quoted scalars are never numbers; the plain form must be refused as well.
    const YamlNode plain = YamlNode::parse(std::string("v: ") + bad + "\n", "n.yaml");
    EXPECT_NE(errorOf([&] { plain.getNumber("v"); }), "") << bad;
    EXPECT_NE(errorOf([&] { n.getNumber("v"); }), "") << bad;
  }
  for (const char* non_finite : {".inf", "-.Inf", "+.INF", ".nan", ".NaN", ".NAN"}) {
    const YamlNode n = YamlNode::parse(std::string("v: ") + non_finite + "\n", "n.yaml");
    EXPECT_EQ(errorOf([&] { n.getNumber("v"); }),
              std::string("n.yaml:1:4: v: expected a finite number, got ") + non_finite);
  }
  const std::string digits(2000000, '7');
  const YamlNode n = YamlNode::parse(
      "a: 0." + digits + "\nb: " + digits + "\nc: -" + digits + "\nd: +" + digits + "\n",
      "long.yaml");
  EXPECT_NEAR(n.getNumber("a"), 0.7777777777777778, 1e-15);
  EXPECT_EQ(errorOf([&] { n.getNumber("b"); }),
            "long.yaml:2:4: b: expected a finite number, got " + std::string(60, '7') + "...");
  EXPECT_EQ(errorOf([&] { n.getInt("c"); }),
            "long.yaml:3:4: c: expected an integer within int range, got -" + std::string(59, '7') +
                "...");
  EXPECT_EQ(errorOf([&] { n.get("d").unsignedInteger(); }),
            "long.yaml:4:4: d: expected a non-negative integer below 2^64, got +" +
                std::string(59, '7') + "...");
}

// Placing the entries of a long list is linear in the file's length: 100 000 empty entries
// (each placed at its dash) once took 29 s.
// Long lists of empty entries parse with every entry and its position, at two sizes; the
// time per entry is measured by BM_YamlEmptyEntries (pregrasp-microbench), not here.
TEST(YamlReader, LongListsOfEmptyEntriesKeepEveryEntryAndItsPosition) {
  for (const int n : {1000, 100000}) {
    std::string text = "list:\n";
    for (int i = 0; i < n; ++i) text += "  -\n";
    text += "end: 1\n";
    const YamlNode node = YamlNode::parse(text, "l.yaml");
    const std::vector<YamlNode> items = node.get("list").items();
    ASSERT_EQ(items.size(), static_cast<size_t>(n));
    EXPECT_EQ(items[0].line(), 2);
    EXPECT_EQ(items[static_cast<size_t>(n - 1)].line(), n + 1);
    EXPECT_EQ(items[static_cast<size_t>(n - 1)].column(), 3);
    EXPECT_EQ(node.get("end").line(), n + 2);
  }
}

TEST(YamlReader, DescribeTruncatesLongValues) {
  const YamlNode n = YamlNode::parse("v: [" + std::string(100, '1') + "]\n", "d.yaml");
  const std::string d = n.get("v").describe();
  EXPECT_EQ(d, "[" + std::string(59, '1') + "...");
}

TEST(YamlGeometry, VectorsQuaternionsPoses) {
  const YamlNode n = YamlNode::parse(
      "p: {x: 1, y: 2, z: 3}\nq: [0, 0, 0.6, 0.8004]\nbad: [0, 0, 0, 1.1]\n"
      "pose: {orientation: {x: 0, y: 0, z: 0.7071068, w: 0.7071068}}\nxtra: {x: 1, y: 2, z: 3, "
      "w: 4}\n",
      "g.yaml");
  EXPECT_EQ(readVec3(n.get("p")), Vec3(1, 2, 3));
  const Eigen::Quaterniond q = readQuaternion(n.get("q"));
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_EQ(errorOf([&] { readQuaternion(n.get("bad")); }),
            "g.yaml:3:6: bad: expected a unit quaternion [x, y, z, w] (|norm - 1| <= 0.02), got "
            "[0, 0, 0, 1.1] (norm 1.1)");
  const Iso3 T = readPose(n.get("pose"));
  EXPECT_EQ(T.translation(), Vec3::Zero());
  EXPECT_NEAR((T.linear() * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-7);
  EXPECT_EQ(errorOf([&] { readVec3(n.get("xtra")); }),
            "g.yaml:5:26: xtra.w: expected one of the keys {x, y, z}, got unknown key w");
  EXPECT_EQ(errorOf([&] { readVec2(n.get("p").get("x")); }),
            "g.yaml:1:8: p.x: expected a 2-vector [x, y], got 1");
}

}  // namespace
}  // namespace pgb
