// export-ompl: a synthetic run directory exported as an OMPL benchmark log, read back by
// a parser of the grammar in OMPL's doc/markdown/benchmark.md ("The benchmark logfile
// format") that follows ompl_benchmark_statistics.py where the grammar leaves room.
#include "analysis/ompl_export.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/outputs.h"
#include "core/error.h"
#include "core/version.h"
#include "fixtures.h"
#include "records/run_log.h"
#include "records/runner_options.h"

namespace pgb::bench {
namespace {

using nlohmann::json;
using testing::ScratchDir;

// ---- an independent reader of the log grammar -------------------------------------

struct ParsedPlanner {
  std::string name;
  std::map<std::string, std::string> common;
  std::vector<std::pair<std::string, std::string>> properties;  ///< name, type
  std::vector<std::vector<std::string>> runs;                   ///< one value per property
  /// The value of property `name` in run i.
  std::string at(std::size_t i, const std::string& property) const {
    for (std::size_t k = 0; k < properties.size(); ++k) {
      if (properties[k].first == property) return runs.at(i).at(k);
    }
    ADD_FAILURE() << "no property " << property;
    return "";
  }
};

struct ParsedLog {
  std::string library, version, experiment, host, date, setup, cpuinfo;
  std::map<std::string, std::pair<std::string, std::string>> exp_properties;  ///< type, value
  std::string seed;
  double time_limit = 0, memory_limit = 0, total_time = 0;
  int runs_per_planner = -1;
  std::map<std::string, std::vector<std::string>> enums;
  std::vector<ParsedPlanner> planners;
};

class LogReader {
 public:
  explicit LogReader(const std::string& text) {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines_.push_back(l);
    // Every line ends with EOL, the last one too.
    if (text.empty() || text.back() != '\n') throw std::runtime_error("no EOL at the end");
  }

  ParsedLog read() {
    ParsedLog log;
    std::smatch m;
    if (match(R"((\S+) version (\S+))", &m)) {
      log.library = m[1];
      log.version = m[2];
    }
    expect(R"(Experiment (\S+))", &m);
    log.experiment = m[1];
    if (match(R"((\d+) experiment properties)", &m)) {
      const int n = std::stoi(m[1]);
      for (int i = 0; i < n; ++i) {
        expect(R"((\S+) (BOOLEAN|INTEGER|REAL) = ()" + kNum + ")", &m);
        log.exp_properties[m[1]] = {m[2], m[3]};
      }
    }
    expect(R"(Running on (\S+))", &m);
    log.host = m[1];
    expect(R"(Starting at (.+))", &m);
    log.date = m[1];
    log.setup = multiLine(true);
    log.cpuinfo = multiLine(false);
    expect(R"((\d+) is the random seed)", &m);
    log.seed = m[1];
    expect("(" + kFloat + ") seconds per run", &m);
    log.time_limit = std::stod(m[1]);
    expect("(" + kFloat + ") MB per run", &m);
    log.memory_limit = std::stod(m[1]);
    if (match(R"((\d+) runs per planner)", &m)) log.runs_per_planner = std::stoi(m[1]);
    expect("(" + kFloat + ") seconds spent to collect the data", &m);
    log.total_time = std::stod(m[1]);
    if (match(R"((\d+) enum types?)", &m)) {
      const int n = std::stoi(m[1]);
      for (int i = 0; i < n; ++i) {
        expect(R"(([^|\s]+)((\|[^|]+)+))", &m);
        std::vector<std::string> values;
        std::string rest = m[2];
        std::stringstream vs(rest.substr(1));
        for (std::string v; std::getline(vs, v, '|');) values.push_back(v);
        log.enums[m[1]] = values;
      }
    }
    expect(R"((\d+) planners)", &m);
    const int planners = std::stoi(m[1]);
    for (int p = 0; p < planners; ++p) log.planners.push_back(planner(log));
    if (pos_ != lines_.size()) fail("text after the last planner");
    return log;
  }

 private:
  ParsedPlanner planner(const ParsedLog& log) {
    ParsedPlanner p;
    std::smatch m;
    expect(R"((\S.*))", &m);
    p.name = m[1];
    expect(R"((\d+) common properties)", &m);
    const int common = std::stoi(m[1]);
    for (int i = 0; i < common; ++i) {
      expect(R"((.+?) = (.*))", &m);
      p.common[m[1]] = m[2];
    }
    expect(R"((\d+) properties for each run)", &m);
    const int props = std::stoi(m[1]);
    for (int i = 0; i < props; ++i) {
      // OMPL's own logs declare its status as ENUM; the grammar lists the other three.
      expect(R"((.+) (BOOLEAN|INTEGER|REAL|ENUM))", &m);
      p.properties.emplace_back(m[1], m[2]);
    }
    expect(R"((\d+) runs)", &m);
    const int runs = std::stoi(m[1]);
    for (int r = 0; r < runs; ++r) {
      const std::string& line = next();
      std::vector<std::string> values;
      std::size_t at = 0;
      while (at < line.size()) {
        const std::size_t end = line.find("; ", at);
        if (end == std::string::npos) fail("a value not ended by \"; \"");
        values.push_back(line.substr(at, end - at));
        at = end + 2;
      }
      if (values.size() != p.properties.size()) fail("wrong number of values");
      for (std::size_t k = 0; k < values.size(); ++k) check(p.properties[k].second, values[k], log);
      p.runs.push_back(values);
    }
    if (match(R"((\d+) progress properties for each run)", &m)) fail("unexpected progress data");
    expect(R"(\.)", &m);
    return p;
  }

  void check(const std::string& type, const std::string& v, const ParsedLog& log) {
    if (v.empty() || v == "nan" || v == "inf") return;  // data ::= num | "inf" | "nan" | ""
    const bool ok = type == "BOOLEAN"   ? (v == "0" || v == "1")
                    : type == "INTEGER" ? std::regex_match(v, std::regex(kInt))
                    : type == "ENUM"    ? std::regex_match(v, std::regex(kInt))
                                        : std::regex_match(v, std::regex(kNum));
    if (!ok) fail("value " + v + " is not of type " + type);
    if (type == "ENUM" && std::stoul(v) >= log.enums.at("status").size()) fail("enum out of range");
  }

  std::string multiLine(bool required) {
    if (pos_ < lines_.size() && lines_[pos_] == "<<<|") {
      ++pos_;
      std::string value;
      while (next() != "|>>>") value += lines_[pos_ - 1] + "\n";
      return value;
    }
    if (required) fail("expected <<<|");
    return "";
  }

  const std::string& next() {
    if (pos_ >= lines_.size()) fail("unexpected end of the log");
    return lines_[pos_++];
  }
  bool match(const std::string& re, std::smatch* m) {
    if (pos_ < lines_.size() && std::regex_match(lines_[pos_], *m, std::regex(re))) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(const std::string& re, std::smatch* m) {
    if (!match(re, m)) fail("expected a line matching " + re);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("line " + std::to_string(pos_ + 1) + ": " + what + " (line: \"" +
                             (pos_ < lines_.size() ? lines_[pos_] : std::string("EOF")) + "\")");
  }

  const std::string kInt = R"([-+]?[0-9]+)";
  const std::string kFloat = R"([-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?)";
  const std::string kNum = kFloat;
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
};

// ---- the synthetic run directory --------------------------------------------------

// Two seeds of one scene, the four algorithms, one failure (costs undefined).
std::vector<RunRecord> bookRecords(const std::string& scene = "book_03", double alpha = 0.5) {
  std::vector<RunRecord> out;
  for (int seed = 0; seed < 2; ++seed) {
    for (const std::string& a : defaultAlgorithms()) {
      RunRecord r = (a == "pregrasp_chomp" && seed == 1) ? testing::failedRecord(scene, seed, a)
                                                         : testing::sampleRecord(scene, seed, a);
      r.protocol = Protocol::Single;
      r.alpha = alpha;
      r.key = runKey(r.scene, r.seed, r.algorithm, r.protocol, r.alpha, "cfg0123456789abc");
      r.time_s = 1.5 + seed + 0.25 * static_cast<double>(out.size());
      r.iterations = 100 + static_cast<int>(out.size());
      r.options = {{"chomp", {{"lambda", 100.0}, {"time_limit_s", 60.0}}},
                   {"run", {{"key", r.key}}}};
      out.push_back(r);
    }
  }
  return out;
}

std::string writeRunDir(const ScratchDir& dir, const std::vector<RunRecord>& records) {
  {
    RunLog log(dir.str());
    for (const RunRecord& r : records) log.append(r);
  }
  ManifestInput in;
  in.command_line = {"pregrasp-bench", "run", "scenes/book_03.yaml"};
  in.config = {{"chomp", {{"lambda", 100.0}, {"time_limit_s", 60.0}}}, {"cost_scale_per_m", 100.0}};
  in.extra = {{"master_seed", 42}};
  writeOutputs(dir.str(), records, in);
  return dir.str();
}

ParsedLog parse(const std::string& text) {
  try {
    return LogReader(text).read();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << text;
    return {};
  }
}

TEST(OmplExport, WritesTheDocumentedGrammar) {
  ScratchDir dir;
  const std::vector<RunRecord> records = bookRecords();
  writeRunDir(dir, records);
  const std::string out = dir.file("bench.log");
  const std::vector<std::string> files = exportOmpl(dir.str(), out);
  ASSERT_EQ(files, std::vector<std::string>{out});
  const std::string text = testing::readFile(out);
  const ParsedLog log = parse(text);

  EXPECT_EQ(log.library, "pregrasp-bench");
  EXPECT_EQ(log.version, toolVersion());
  EXPECT_EQ(log.experiment, "book_03/single/alpha=0.5");
  EXPECT_EQ(log.exp_properties.at("alpha"), (std::pair<std::string, std::string>{"REAL", "0.5"}));
  EXPECT_EQ(log.exp_properties.at("cases").second, "2");
  EXPECT_EQ(log.exp_properties.at("cost_scale_per_m").second, "100.0");
  const json manifest = json::parse(testing::readFile(dir.file("manifest.json")));
  EXPECT_EQ(log.host, manifest["host"].get<std::string>());
  EXPECT_EQ(log.date, manifest["date"].get<std::string>());
  EXPECT_EQ(log.cpuinfo, manifest["cpu"].get<std::string>() + "\n");
  EXPECT_NE(log.setup.find("command line: pregrasp-bench run scenes/book_03.yaml"),
            std::string::npos)
      << log.setup;
  EXPECT_EQ(log.seed, "42");
  EXPECT_DOUBLE_EQ(log.time_limit, 60.0);
  EXPECT_EQ(log.runs_per_planner, 2);
  double total = 0;
  for (const RunRecord& r : records) total += r.time_s;
  EXPECT_DOUBLE_EQ(log.total_time, total);
  ASSERT_EQ(log.enums.count("status"), 1u);
  EXPECT_EQ(log.enums.at("status").front(), "ok");
  EXPECT_EQ(log.enums.at("status").at(static_cast<int>(RunStatus::Collision)), "collision");

  ASSERT_EQ(log.planners.size(), 4u);
  for (std::size_t p = 0; p < 4; ++p) {
    const ParsedPlanner& planner = log.planners[p];
    EXPECT_EQ(planner.name, defaultAlgorithms()[p]);
    ASSERT_EQ(planner.runs.size(), 2u);
    // Options that differ between runs (the run key here) are not common properties.
    EXPECT_EQ(planner.common.at("chomp.lambda"), "100.0");
    EXPECT_EQ(planner.common.count("run.key"), 0u);
    for (int seed = 0; seed < 2; ++seed) {
      const RunRecord& r = records[static_cast<std::size_t>(seed) * 4 + p];
      EXPECT_EQ(planner.at(seed, "seed"), std::to_string(seed));
      EXPECT_DOUBLE_EQ(std::stod(planner.at(seed, "time")), r.time_s);
      EXPECT_EQ(planner.at(seed, "solved"), r.success ? "1" : "0");
      EXPECT_EQ(planner.at(seed, "status"), std::to_string(static_cast<int>(r.status)));
      EXPECT_EQ(planner.at(seed, "iterations"), std::to_string(r.iterations));
      EXPECT_EQ(planner.at(seed, "waypoints"), "3");
      EXPECT_EQ(planner.at(seed, "push poses"), "3");
      if (r.success) {
        EXPECT_DOUBLE_EQ(std::stod(planner.at(seed, "cost")), r.cost.total);
        EXPECT_DOUBLE_EQ(std::stod(planner.at(seed, "reconfiguration cost")),
                         r.cost.reconfiguration);
      } else {
        EXPECT_EQ(planner.at(seed, "cost"), "");  // undefined: NULL in the database
      }
    }
  }
}

TEST(OmplExport, OneLogPerSceneAndAlpha) {
  ScratchDir dir;
  std::vector<RunRecord> records = bookRecords("book_01", 0.25);
  for (const RunRecord& r : bookRecords("book_02", 0.25)) records.push_back(r);
  for (const RunRecord& r : bookRecords("book_01", 1.0)) records.push_back(r);
  writeRunDir(dir, records);
  const std::vector<std::string> files = exportOmpl(dir.str(), dir.file("sweep.log"));
  ASSERT_EQ(files, (std::vector<std::string>{dir.file("sweep_book_01_single_alpha0.25.log"),
                                             dir.file("sweep_book_02_single_alpha0.25.log"),
                                             dir.file("sweep_book_01_single_alpha1.0.log")}));
  const ParsedLog last = parse(testing::readFile(files[2]));
  EXPECT_EQ(last.experiment, "book_01/single/alpha=1.0");
  ASSERT_EQ(last.planners.size(), 4u);
  EXPECT_EQ(last.planners[0].runs.size(), 2u);
}

TEST(OmplExport, MissingInputsAreInputErrors) {
  ScratchDir dir;
  EXPECT_THROW(exportOmpl(dir.str(), dir.file("x.log")), InputError);  // no runs.jsonl
  {
    RunLog log(dir.str());
    for (const RunRecord& r : bookRecords()) log.append(r);
  }
  try {
    exportOmpl(dir.str(), dir.file("x.log"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("manifest.json") + ": expected a regular file, got nothing (no such file)");
  }
  testing::writeFile(dir.file("manifest.json"), R"({"tool_version": "0.1.0"})");
  try {
    exportOmpl(dir.str(), dir.file("x.log"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("manifest.json") + ": host: expected a string, got nothing");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.log")));
}

// OMPL's own reader builds its database from the log (Debian's ompl-demos ships it).
TEST(OmplExport, OmplBenchmarkStatisticsReadsTheLog) {
  const std::string script = "/usr/bin/ompl_benchmark_statistics";
  if (!std::filesystem::exists(script)) GTEST_SKIP() << script << " not installed (ompl-demos)";
  ScratchDir dir;
  writeRunDir(dir, bookRecords());
  const std::string log = dir.file("bench.log");
  exportOmpl(dir.str(), log);
  const std::string db = dir.file("bench.db");
  const std::string cmd = "/usr/bin/python3 " + script + " '" + log + "' -d '" + db + "' > '" +
                          dir.file("stats.out") + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << testing::readFile(dir.file("stats.out"));
  const std::string query =
      "/usr/bin/python3 -c \"import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); "
      "print(c.execute('SELECT count(*) FROM experiments').fetchone()[0], "
      "c.execute('SELECT count(*) FROM plannerConfigs').fetchone()[0], "
      "c.execute('SELECT count(*) FROM runs').fetchone()[0], "
      "c.execute('SELECT count(*) FROM runs WHERE solved = 1').fetchone()[0], "
      "c.execute('SELECT count(*) FROM runs WHERE cost IS NULL').fetchone()[0], "
      "c.execute('SELECT name, seed, alpha FROM experiments').fetchone())\" '" +
      db + "' > '" + dir.file("query.out") + "' 2>&1";
  ASSERT_EQ(std::system(query.c_str()), 0) << testing::readFile(dir.file("query.out"));
  EXPECT_EQ(testing::readFile(dir.file("query.out")),
            "1 4 8 7 1 ('book_03/single/alpha=0.5', '42', 0.5)\n");
}

}  // namespace
}  // namespace pgb::bench
