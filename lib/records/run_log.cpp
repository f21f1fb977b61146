#include "records/run_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/error.h"
#include "core/input_file.h"
#include "records/json_input.h"

namespace pgb::bench {

namespace {

bool isBlank(std::string_view line) {
  for (const char c : line) {
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

std::string systemError(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

/// Writes all of `data`, retrying after partial writes and signals.
void writeAll(int fd, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(systemError("cannot write", path));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) throw std::runtime_error(systemError("cannot sync", path));
}

}  // namespace

namespace {

// The lines of a run log, one at a time, in order.
class LogReader {
 public:
  explicit LogReader(const std::string& path) : path_(path) {}

  void line(int number, std::size_t offset, std::string_view line, bool has_newline) {
    if (isBlank(line)) return;
    if (invalid_)
      throw InputError(SourceLocation{path_, invalid_->number, 0, ""},
                       "invalid JSON: " + invalid_->message);
    // Deep nesting is no torn write (a record nests 4 deep): an error on any line.
    requireJsonDepth(line, path_, number);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line.begin(), line.end());
    } catch (const nlohmann::json::parse_error& e) {
      invalid_ = Invalid{number, offset, line.size(), e.what()};
      return;
    } catch (const nlohmann::json::exception& e) {
      // A number beyond double's range (1e999): no write cut short gives one.
      throw InputError(SourceLocation{path_, number, 0, ""},
                       std::string("invalid JSON: ") + e.what());
    }
    RunRecord r = recordFromJson(j, path_, number);
    const auto found = index_of_key_.find(r.key);
    if (found != index_of_key_.end()) {
      out_.warnings.push_back(path_ + ":" + std::to_string(number) + ": key " + r.key +
                              " repeats line " + std::to_string(out_.lines[found->second]) +
                              "; keeping this one");
      keep_[found->second] = false;
    }
    index_of_key_[r.key] = out_.records.size();
    out_.records.push_back(std::move(r));
    out_.lines.push_back(number);
    keep_.push_back(true);
    // Only the file's last line lacks a newline.
    out_.missing_final_newline = !has_newline;
  }

  RunLogContents finish(std::size_t bytes) {
    out_.complete_bytes = bytes;
    if (invalid_) {
      out_.torn_last_line = true;
      out_.complete_bytes = invalid_->offset;
      out_.warnings.push_back(path_ + ":" + std::to_string(invalid_->number) +
                              ": dropping a torn last line (" + std::to_string(invalid_->bytes) +
                              " bytes of invalid JSON)");
    }
    if (std::find(keep_.begin(), keep_.end(), false) == keep_.end()) return std::move(out_);
    RunLogContents kept = out_;
    kept.records.clear();
    kept.lines.clear();
    for (std::size_t i = 0; i < keep_.size(); ++i) {
      if (!keep_[i]) continue;
      kept.records.push_back(std::move(out_.records[i]));
      kept.lines.push_back(out_.lines[i]);
    }
    return kept;
  }

 private:
  // Invalid JSON on the last non-blank line seen so far: a torn write if no line follows.
  struct Invalid {
    int number = 0;
    std::size_t offset = 0, bytes = 0;
    std::string message;
  };
  std::string path_;
  RunLogContents out_;
  std::map<std::string, std::size_t> index_of_key_;
  std::vector<bool> keep_;
  std::optional<Invalid> invalid_;
};

}  // namespace

RunLogContents readRunLog(const std::string& path) {
  LogReader reader(path);
  // Line by line: the log's size is not bounded, only each line's.
  const std::size_t bytes = readInputLines(
      path, [&](int number, std::size_t offset, std::string_view line, bool has_newline) {
        reader.line(number, offset, line, has_newline);
      });
  return reader.finish(bytes);
}

RunLogContents parseRunLog(std::string_view text, const std::string& path) {
  LogReader reader(path);
  int number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    reader.line(++number, pos, text.substr(pos, end - pos), nl != std::string_view::npos);
    pos = end + 1;
  }
  return reader.finish(text.size());
}

RunLog::RunLog(const std::string& dir)
    : path_((std::filesystem::path(dir) / "runs.jsonl").string()) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  const bool exists = std::filesystem::exists(path_);
  if (exists) existing_ = readRunLog(path_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(systemError("cannot open", path_));
  if (existing_.torn_last_line) {
    if (::ftruncate(fd_, static_cast<off_t>(existing_.complete_bytes)) != 0) {
      const std::string message = systemError("cannot truncate", path_);
      ::close(fd_);
      throw std::runtime_error(message);
    }
  }
  if (existing_.missing_final_newline && !existing_.torn_last_line) writeAll(fd_, "\n", path_);
}

RunLog::~RunLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RunLog::append(const RunRecord& record) {
  const std::string line =
      toJson(record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  // A write that fails part-way (a full disk) is cut back to the last complete line, so the
  // log holds whole records only and --resume continues it.
  struct stat before {};
  const bool sized = ::fstat(fd_, &before) == 0;
  try {
    writeAll(fd_, line, path_);
  } catch (...) {
    if (sized && ::ftruncate(fd_, before.st_size) != 0) {
      // The torn line stays; RunLog's reader drops it on --resume.
    }
    throw;
  }
}

}  // namespace pgb::bench
