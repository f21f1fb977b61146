// mergeRunDirs on hand-made shard directories: a key in two directories is a duplicate; it
// conflicts when the records differ beyond their timings; the first directory's record is
// kept either way, the report names each, and a merge with a conflict is not complete.
#include "batch/merge.h"

#include <gtest/gtest.h>

#include <sstream>

#include "fixtures.h"

namespace pgb::bench {
namespace {

using testing::sampleRecord;
using testing::ScratchDir;
using testing::writeFile;

void writeDir(const std::string& dir, const std::vector<RunRecord>& records) {
  std::filesystem::create_directories(dir);
  writeFile(dir + "/manifest.json", R"({"tool": "pregrasp-bench", "schema": 1})");
  std::string text;
  for (const RunRecord& r : records) text += toJson(r).dump() + "\n";
  writeFile(dir + "/runs.jsonl", text);
}

TEST(Merge, ConflictingDuplicatesAreCountedReportedAndKeepTheFirst) {
  ScratchDir d;
  const RunRecord a = sampleRecord("book_01", 0), b = sampleRecord("book_01", 1),
                  c = sampleRecord("book_01", 2);
  RunRecord b_slower = b;  // the same run, other timings: a duplicate, not a conflict
  b_slower.time_s += 1.0;
  b_slower.time.optimize_s += 1.0;
  RunRecord c_other = c;  // another result under the same key: a conflict
  c_other.cost.total += 1.0;
  writeDir(d.file("s0"), {a, b, c});
  writeDir(d.file("s1"), {b_slower, c_other});
  std::ostringstream report;
  const MergeResult m = mergeRunDirs({d.file("s0"), d.file("s1")}, {"merge"}, report);
  EXPECT_EQ(m.records.size(), 3u);
  EXPECT_EQ(m.duplicates, 2);
  EXPECT_EQ(m.conflicting, 1);
  EXPECT_FALSE(m.complete());
  for (const RunRecord& r : m.records) {
    if (r.key == c.key) {
      EXPECT_EQ(r.cost.total, c.cost.total) << "the first directory's record";
    }
    if (r.key == b.key) {
      EXPECT_EQ(r.time_s, b.time_s);
    }
  }
  const std::string text = report.str();
  EXPECT_NE(text.find("conflicting duplicate: " + c.key), std::string::npos) << text;
  EXPECT_NE(text.find("duplicate: " + b.key), std::string::npos) << text;
  EXPECT_NE(text.find("the same but for timings"), std::string::npos) << text;
}

TEST(Merge, DisjointShardsHaveNoDuplicates) {
  ScratchDir d;
  writeDir(d.file("s0"), {sampleRecord("book_01", 0)});
  writeDir(d.file("s1"), {sampleRecord("book_01", 1)});
  std::ostringstream report;
  const MergeResult m = mergeRunDirs({d.file("s0"), d.file("s1")}, {"merge"}, report);
  EXPECT_EQ(m.records.size(), 2u);
  EXPECT_EQ(m.duplicates, 0);
  EXPECT_EQ(m.conflicting, 0);
}

}  // namespace
}  // namespace pgb::bench
