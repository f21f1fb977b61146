// runs.jsonl: concurrent appends, torn last lines, malformed lines, repeated keys.
#include "records/run_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <thread>

#include "core/error.h"
#include "core/input_file.h"
#include "fixtures.h"

namespace pgb::bench {
namespace {

using testing::readFile;
using testing::sampleRecord;
using testing::ScratchDir;
using testing::writeFile;

std::string line(const RunRecord& r) { return toJson(r).dump() + "\n"; }

TEST(RunLog, AppendsFromSeveralThreadsGiveCompleteLines) {
  ScratchDir dir;
  constexpr int kThreads = 8, kPerThread = 40;
  {
    RunLog log(dir.str());
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&log, t] {
        for (int i = 0; i < kPerThread; ++i) {
          RunRecord r = sampleRecord("book_" + std::to_string(t), i);
          r.message = std::string(static_cast<std::size_t>(500 + 37 * i), 'x');  // long lines
          log.append(r);
        }
      });
    }
    for (auto& th : threads) th.join();
  }
  const std::string text = readFile(dir.file("runs.jsonl"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), kThreads * kPerThread);
  const RunLogContents c = readRunLog(dir.file("runs.jsonl"));
  EXPECT_TRUE(c.warnings.empty());
  ASSERT_EQ(c.records.size(), static_cast<std::size_t>(kThreads * kPerThread));
  std::set<std::string> keys;
  for (const RunRecord& r : c.records) keys.insert(r.key);
  EXPECT_EQ(keys.size(), c.records.size());
}

TEST(RunLog, ReopeningAppendsAfterExistingRecords) {
  ScratchDir dir;
  { RunLog(dir.str()).append(sampleRecord("a", 1)); }
  RunLog log(dir.str());
  ASSERT_EQ(log.existing().records.size(), 1u);
  EXPECT_EQ(log.existing().records[0].scene, "a");
  log.append(sampleRecord("b", 2));
  const RunLogContents c = readRunLog(log.path());
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[1].scene, "b");
  EXPECT_EQ(c.lines, (std::vector<int>{1, 2}));
}

TEST(RunLog, TornLastLineIsDroppedReportedAndTruncated) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  const std::string complete =
      line(sampleRecord("a", 1)) + line(sampleRecord("b", 2)) + "\n" + line(sampleRecord("c", 3));
  const std::string torn = line(sampleRecord("d", 4)).substr(0, 150);
  writeFile(path, complete + torn);

  const RunLogContents c = readRunLog(path);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_TRUE(c.torn_last_line);
  EXPECT_EQ(c.complete_bytes, complete.size());
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_EQ(c.warnings[0], path + ":5: dropping a torn last line (150 bytes of invalid JSON)");
  EXPECT_EQ(c.lines, (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(readFile(path), complete + torn);  // reading alone changes nothing

  {
    RunLog log(dir.str());
    EXPECT_TRUE(log.existing().torn_last_line);
    EXPECT_EQ(readFile(path), complete);
    log.append(sampleRecord("e", 5));
  }
  EXPECT_EQ(readFile(path), complete + line(sampleRecord("e", 5)));
  const RunLogContents after = readRunLog(path);
  EXPECT_TRUE(after.warnings.empty());
  ASSERT_EQ(after.records.size(), 4u);
  EXPECT_EQ(after.records[3].scene, "e");
}

TEST(RunLog, MissingFinalNewlineIsAddedBeforeAppending) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  std::string first = line(sampleRecord("a", 1));
  first.pop_back();
  writeFile(path, first);
  EXPECT_TRUE(readRunLog(path).missing_final_newline);
  RunLog(dir.str()).append(sampleRecord("b", 2));
  EXPECT_EQ(readFile(path), first + "\n" + line(sampleRecord("b", 2)));
  EXPECT_EQ(readRunLog(path).records.size(), 2u);
}

TEST(RunLog, MalformedMiddleLineNamesItsLine) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  writeFile(path, line(sampleRecord("a", 1)) + "\n{\"schema\": 1, \"key\"\n" +
                      line(sampleRecord("b", 2)));
  try {
    readRunLog(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3: invalid JSON:", 0), 0u) << e.what();
  }
  EXPECT_THROW(RunLog{dir.str()}, InputError);  // never truncates a damaged middle
  EXPECT_NE(readFile(path).find("\"key\"\n"), std::string::npos);
}

TEST(RunLog, InvalidRecordOnTheLastLineIsAnError) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  nlohmann::json bad = toJson(sampleRecord("b", 2));
  bad.erase("time_s");
  writeFile(path, line(sampleRecord("a", 1)) + bad.dump() + "\n");
  try {
    readRunLog(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: time_s: missing field");
  }
}

TEST(RunLog, RepeatedKeyKeepsTheLastRecord) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  RunRecord second = sampleRecord("a", 1);
  second.iterations = 999;
  writeFile(path, line(sampleRecord("a", 1)) + line(sampleRecord("b", 2)) + line(second));
  const RunLogContents c = readRunLog(path);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[0].scene, "b");
  EXPECT_EQ(c.records[1].iterations, 999);
  EXPECT_EQ(c.lines, (std::vector<int>{2, 3}));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_EQ(c.warnings[0], path + ":3: key " + second.key + " repeats line 1; keeping this one");
}

// '[' * 10^6 + ']' * 10^6 as a line once overflowed the stack (merge, run --resume); deep
// nesting is an error on any line, the last one too (it is no torn write).
TEST(RunLog, DeeplyNestedLineIsAnErrorNamingLineAndColumn) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  for (const bool last : {false, true}) {
    writeFile(path, line(sampleRecord("a", 1)) + deep + "\n" +
                        (last ? std::string() : line(sampleRecord("b", 2))));
    try {
      readRunLog(path);
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                path + ":2:65: expected JSON nested at most 64 levels deep, got deeper nesting");
    }
    EXPECT_THROW(RunLog{dir.str()}, InputError);
    EXPECT_NE(readFile(path).find(deep), std::string::npos);  // nothing truncated
  }
  // Strings do not nest; 64 levels do.
  const std::string brackets = "[\"" + std::string(100, '[') + "\"]";
  nlohmann::json options = nlohmann::json::array();
  for (int i = 0; i < 61; ++i) options = nlohmann::json::array({options});  // 64 levels in all
  RunRecord r = sampleRecord("c", 3);
  r.message = brackets;
  r.options = {{"deep", options}};
  writeFile(path, line(r));
  EXPECT_EQ(readRunLog(path).records.at(0).message, brackets);
}

// A number beyond double's range is no torn write (nlohmann reports it as out_of_range, not
// as a parse error; the JSON readers' fuzz target found it): an error on any line.
TEST(RunLog, NumberOverflowIsAnErrorNamingTheLine) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  std::string big = line(sampleRecord("b", 2));
  big.replace(big.find("\"time_s\":3.75"), 13, "\"time_s\":1e999");
  writeFile(path, line(sampleRecord("a", 1)) + big);
  try {
    readRunLog(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  path + ":2: invalid JSON: [json.exception.out_of_range.406]", 0),
              0u)
        << e.what();
  }
}

// The log is read line by line: its size is not bounded, each line's is; a directory named
// runs.jsonl is an error, not an empty log.
TEST(RunLog, SizeBoundIsPerLineAndTheLogMustBeAFile) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  std::string text;
  for (int i = 0; i < 20; ++i) text += line(sampleRecord("a", i));
  writeFile(path, text);
  const std::size_t before = maxInputBytes();
  setMaxInputBytes(line(sampleRecord("a", 10)).size() + 10);
  const RunLogContents c = readRunLog(path);
  writeFile(path, text + std::string(2 * maxInputBytes(), ' ') + "x\n");
  std::string error;
  try {
    readRunLog(path);
  } catch (const InputError& e) {
    error = e.what();
  }
  const std::size_t bound = maxInputBytes();
  setMaxInputBytes(before);
  EXPECT_EQ(c.records.size(), 20u);
  EXPECT_GT(text.size(), bound);
  EXPECT_EQ(error, path + ":21: expected a line of at most " + std::to_string(bound) +
                       " bytes, got a longer one (--max-input-mb raises the bound)");
  std::filesystem::remove(path);
  std::filesystem::create_directories(path);
  try {
    readRunLog(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": expected a regular file, got a directory");
  }
}

// parseRunLog (the fuzz target's entry) reads text as readRunLog reads the file.
TEST(RunLog, ParseRunLogOfTextAsOfTheFile) {
  ScratchDir dir;
  const std::string path = dir.file("runs.jsonl");
  const std::string text = line(sampleRecord("a", 1)) + "\n" + line(sampleRecord("b", 2)) +
                           line(sampleRecord("c", 3)).substr(0, 40);
  writeFile(path, text);
  const RunLogContents a = readRunLog(path), b = parseRunLog(text, path);
  ASSERT_EQ(a.records.size(), 2u);
  ASSERT_EQ(b.records.size(), 2u);
  EXPECT_EQ(toJson(a.records[1]), toJson(b.records[1]));
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.complete_bytes, b.complete_bytes);
  EXPECT_TRUE(b.torn_last_line);
}

TEST(RunLog, MissingFileIsAnInputErrorButOpeningCreatesIt) {
  ScratchDir dir;
  EXPECT_THROW(readRunLog(dir.file("runs.jsonl")), InputError);
  RunLog log(dir.file("sub"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("sub/runs.jsonl")));
  EXPECT_TRUE(readRunLog(log.path()).records.empty());
}

}  // namespace
}  // namespace pgb::bench
