// The algorithm names: every enum value round-trips through its name, the config's lists
// are made of them, and the scripts list the same names in the same order
// (scripts/pgb/records.py's ALGORITHM_ORDER, which orders tables and figures).
#include "records/algorithm.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/summary.h"
#include "records/runner_options.h"

namespace pgb::bench {
namespace {

TEST(Algorithm, EveryNameRoundTripsAndUnknownNamesAreRefused) {
  for (Algorithm a : allAlgorithms()) EXPECT_EQ(algorithmFromName(toString(a)), a) << toString(a);
  EXPECT_FALSE(algorithmFromName("chomp").has_value());
  EXPECT_FALSE(algorithmFromName("").has_value());
  EXPECT_EQ(std::string(kReferenceAlgorithm), toString(Algorithm::ReconfigurationChomp));
  std::vector<std::string> names;
  for (Algorithm a : allAlgorithms()) names.push_back(toString(a));
  EXPECT_EQ(knownAlgorithms(), names);
  for (const std::string& n : omplBaselines()) EXPECT_TRUE(isOmplBaseline(*algorithmFromName(n)));
}

TEST(Algorithm, TheScriptsListTheSameNamesInTheSameOrder) {
  std::ifstream in(std::string(PGB_SOURCE_DIR) + "/scripts/pgb/records.py");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string src = text.str();
  ASSERT_TRUE(std::regex_search(src, m, std::regex(R"(ALGORITHM_ORDER = \(([^)]*)\))")));
  std::vector<std::string> python;
  const std::string list = m[1].str();
  const std::regex item(R"py("([a-z_]+)")py");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), item); it != std::sregex_iterator();
       ++it)
    python.push_back((*it)[1].str());
  std::vector<std::string> cpp;
  for (Algorithm a : allAlgorithms()) cpp.push_back(toString(a));
  EXPECT_EQ(python, cpp);
}

}  // namespace
}  // namespace pgb::bench
