#include "bench/run_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace pgb::bench {

namespace {

struct Line {
  int number = 0;         // 1-based
  std::size_t begin = 0;  // byte offset of the first character
  std::size_t end = 0;    // offset one past the last character (before any newline)
  bool has_newline = false;
};

bool isBlank(const std::string& text, const Line& l) {
  for (std::size_t i = l.begin; i < l.end; ++i) {
    if (!std::isspace(static_cast<unsigned char>(text[i]))) return false;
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

RunLogContents readRunLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot read the run log");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::vector<Line> lines;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t nl = text.find('\n', pos);
    Line l;
    l.number = static_cast<int>(lines.size()) + 1;
    l.begin = pos;
    l.end = nl == std::string::npos ? text.size() : nl;
    l.has_newline = nl != std::string::npos;
    lines.push_back(l);
    pos = l.end + 1;
  }
  std::size_t last = lines.size();  // index of the last non-blank line
  for (std::size_t i = lines.size(); i-- > 0;) {
    if (!isBlank(text, lines[i])) {
      last = i;
      break;
    }
  }

  RunLogContents out;
  out.complete_bytes = text.size();
  std::map<std::string, std::size_t> index_of_key;
  std::vector<bool> keep;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (isBlank(text, l)) continue;
    const std::string where = path + ":" + std::to_string(l.number);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(l.begin),
                                text.begin() + static_cast<std::ptrdiff_t>(l.end));
    } catch (const nlohmann::json::parse_error& e) {
      if (i == last) {
        out.torn_last_line = true;
        out.complete_bytes = l.begin;
        out.warnings.push_back(where + ": dropping a torn last line (" +
                               std::to_string(l.end - l.begin) + " bytes of invalid JSON)");
        continue;
      }
      throw InputError(SourceLocation{path, l.number, 0, ""},
                       std::string("invalid JSON: ") + e.what());
    }
    RunRecord r = recordFromJson(j, path, l.number);
    const auto found = index_of_key.find(r.key);
    if (found != index_of_key.end()) {
      out.warnings.push_back(where + ": key " + r.key + " repeats line " +
                             std::to_string(out.lines[found->second]) + "; keeping this one");
      keep[found->second] = false;
    }
    index_of_key[r.key] = out.records.size();
    out.records.push_back(std::move(r));
    out.lines.push_back(l.number);
    keep.push_back(true);
    if (i == last && !l.has_newline) out.missing_final_newline = true;
  }
  if (std::find(keep.begin(), keep.end(), false) != keep.end()) {
    RunLogContents kept = out;
    kept.records.clear();
    kept.lines.clear();
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (!keep[i]) continue;
      kept.records.push_back(std::move(out.records[i]));
      kept.lines.push_back(out.lines[i]);
    }
    return kept;
  }
  return out;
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
  writeAll(fd_, line, path_);
}

}  // namespace pgb::bench
