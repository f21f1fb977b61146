// The analysis scripts (scripts/pgb/, scipy) read a run directory written here and
// agree with the summary's statistics: an independent check of the t distribution too.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "analysis/outputs.h"
#include "fixtures.h"
#include "records/run_log.h"

namespace pgb::bench {
namespace {

using testing::failedRecord;
using testing::readFile;
using testing::sampleRecord;
using testing::ScratchDir;

const char* kPython = "/usr/bin/python3";

bool haveScipy() {
  return std::system(
             (std::string(kPython) + " -c 'import numpy, scipy' > /dev/null 2>&1").c_str()) == 0;
}

/// Splits a CSV line that has no quoted cells.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) out.push_back(c);
  return out;
}

TEST(ScriptsCompat, AnalyzeReadsTheRunDirectoryAndAgrees) {
  if (!haveScipy()) GTEST_SKIP() << kPython << " with numpy and scipy is not available";
  ScratchDir dir;
  std::vector<RunRecord> records;
  for (int seed = 0; seed < 12; ++seed) {
    RunRecord r = sampleRecord("book_02", seed, "reconfiguration_chomp");
    r.cost.total = 10.0 + std::sin(seed);
    records.push_back(r);
    RunRecord o = seed % 4 == 3 ? failedRecord("book_02", seed, "startset_chomp")
                                : sampleRecord("book_02", seed, "startset_chomp");
    if (o.success) o.cost.total = 11.0 + std::cos(3.0 * seed);
    records.push_back(o);
  }
  {
    RunLog log(dir.str());
    for (const RunRecord& r : records) log.append(r);
  }
  ManifestInput in;
  in.command_line = {"pregrasp-bench", "run"};
  writeOutputs(dir.str(), readRunLog(dir.file("runs.jsonl")).records, in);

  const std::string cmd = std::string(kPython) + " " PGB_SOURCE_DIR "/scripts/analyze.py " +
                          dir.str() + " --out " + dir.file("tables") + " > " + dir.file("log.txt") +
                          " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir.file("log.txt"));

  std::stringstream csv(readFile(dir.file("tables/book_time_matched_cost.csv")));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  // The last column, "report", is quoted text with a comma: left out.
  auto names = cells(header);
  names.pop_back();
  const auto values = cells(row.substr(0, row.find(",\"")));
  ASSERT_EQ(names.size(), values.size()) << row;
  std::map<std::string, std::string> py;
  for (std::size_t i = 0; i < names.size(); ++i) py[names[i]] = values[i];
  ASSERT_EQ(py["other"], "startset_chomp");

  const Summary s = summarize(records);
  ASSERT_EQ(s.comparisons.size(), 1u);
  const Comparison& c = s.comparisons[0];
  EXPECT_EQ(std::stoi(py["n_pairs"]), c.n_common);
  EXPECT_EQ(std::stoi(py["df"]), c.t.df);
  EXPECT_NEAR(std::stod(py["t"]), c.t.t, 1e-9);
  EXPECT_NEAR(std::stod(py["p"]), c.t.p, 1e-9);
  EXPECT_NEAR(std::stod(py["improvement_pct"]), c.improvement_pct, 1e-9);
}

}  // namespace
}  // namespace pgb::bench
