// runs.jsonl, the record of truth of a run directory: one RunRecord per line, appended and
// flushed to disk one at a time, so that a killed process loses at most the runs in flight
// (lib/records/README.md "Crash safety").
#pragma once

#include <cstddef>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "records/record.h"

namespace pgb::bench {

/// What readRunLog() found in a file.
struct RunLogContents {
  /// Records in file order; of records with a repeated key only the last is kept (warning).
  std::vector<RunRecord> records;
  std::vector<int> lines;             ///< 1-based line of each record
  std::vector<std::string> warnings;  ///< "<file>:<line>: ..." (torn last line, repeated keys)
  /// Length of the file up to and including the newline of the last complete line; shorter
  /// than the file when a torn last line was dropped.
  std::size_t complete_bytes = 0;
  bool torn_last_line = false;
  /// The last record is complete but has no newline after it.
  bool missing_final_newline = false;
};

/// Reads and checks runs.jsonl. Blank lines are skipped. A last line that is not valid JSON
/// (a write cut short) is dropped with a warning; invalid JSON on any other line, or a record
/// that fails recordFromJson(), is an InputError naming "<path>:<line>"; so is a line nested
/// deeper than kMaxJsonDepth (records/json_input.h) or longer than maxInputBytes()
/// (core/input_file.h). The file is read line by line (its size is not bounded). A missing,
/// unreadable or non-regular file (a directory) is an InputError.
RunLogContents readRunLog(const std::string& path);

/// As readRunLog, of the text of a log; `path` goes into messages only.
RunLogContents parseRunLog(std::string_view text, const std::string& path);

/// Appends records to DIR/runs.jsonl. Thread-safe: each append() writes one whole line with a
/// single write(2) under a mutex and then fsync(2)s, so lines never interleave.
class RunLog {
 public:
  /// Creates DIR (one level) and DIR/runs.jsonl if needed. An existing file is read first with
  /// readRunLog(); a torn last line is cut off (the file is truncated to complete_bytes) and a
  /// missing final newline is added, so the next line starts cleanly.
  explicit RunLog(const std::string& dir);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  /// Writes toJson(record) as one line and flushes it to disk. Throws std::runtime_error when
  /// the write fails (disk full, ...).
  void append(const RunRecord& record);

  const std::string& path() const { return path_; }
  /// The file's contents when it was opened (for resuming: skip keys already present).
  const RunLogContents& existing() const { return existing_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
  RunLogContents existing_;
};

}  // namespace pgb::bench
