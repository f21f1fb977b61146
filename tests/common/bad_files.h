// Tables of bad input files: every file in a directory of bad inputs (tests/scene/bad/,
// tests/tasks/bad_seeds/, tests/bench/bad_configs/) has exactly one defect, and its entry
// names the exact message loading it must fail with (file:line:column: key path: expected
// ..., got ...). The table must cover the directory, so that no file goes untested.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>

namespace pgb::test {

struct BadFile {
  const char* file;
  const char* message;  ///< what(), with the directory left out
};

/// gtest prints a case by its file name.
inline void PrintTo(const BadFile& c, std::ostream* os) { *os << c.file; }

/// Parameterised test names: the file's stem with non-alphanumerics as '_'.
inline std::string badFileTestName(const ::testing::TestParamInfo<BadFile>& info) {
  std::string n = std::filesystem::path(info.param.file).stem().string();
  std::replace_if(
      n.begin(), n.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); },
      '_');
  return n;
}

/// Every .yaml file of `dir` has an entry in `cases` and the table names no other file; the
/// directory holds at least `min_files` of them.
template <std::size_t N>
void expectTableCoversDirectory(const BadFile (&cases)[N], const std::string& dir,
                                std::size_t min_files) {
  std::set<std::string> listed;
  for (const BadFile& c : cases) listed.insert(c.file);
  EXPECT_EQ(listed.size(), N) << "a file is listed twice";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path() << " has no entry";
  }
  EXPECT_EQ(files, listed.size()) << "the table lists files that " << dir << " does not hold";
  EXPECT_GE(files, min_files);
}

}  // namespace pgb::test
