#include "records/run_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include "core/error.h"

namespace pgb::bench {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string hostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The holder's "pid P on HOST", as it wrote it; empty when unreadable.
std::string holderOf(int fd) {
  char buf[300] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string text(const json& m, const char* field) {
  if (!m.is_object() || !m.contains(field)) return "(none)";
  return m[field].is_string() ? m[field].get<std::string>() : m[field].dump();
}

std::string shortDump(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// The fields of two configurations that differ, as dotted paths (objects compared key by key).
void configDifferences(const json& a, const json& b, const std::string& path,
                       std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    std::map<std::string, std::pair<const json*, const json*>> keys;
    for (const auto& item : a.items()) keys[item.key()].first = &item.value();
    for (const auto& item : b.items()) keys[item.key()].second = &item.value();
    for (const auto& [key, values] : keys) {
      const std::string p = path.empty() ? key : path + "." + key;
      if (values.first == nullptr)
        out.push_back(p + ": not set there, " + shortDump(*values.second) + " now");
      else if (values.second == nullptr)
        out.push_back(p + ": " + shortDump(*values.first) + " there, not set now");
      else
        configDifferences(*values.first, *values.second, p, out);
    }
    return;
  }
  if (a != b) out.push_back(path + ": " + shortDump(a) + " there, " + shortDump(b) + " now");
}

// scene_files by scene name.
std::map<std::string, json> scenesByName(const json& m) {
  std::map<std::string, json> out;
  if (!m.contains("scene_files") || !m["scene_files"].is_array()) return out;
  for (const json& s : m["scene_files"])
    if (s.is_object() && s.contains("name") && s["name"].is_string())
      out[s["name"].get<std::string>()] = s;
  return out;
}

}  // namespace

std::string DirLock::lockFile(const std::string& dir) { return (fs::path(dir) / ".lock").string(); }

DirLock::DirLock(const std::string& dir) : path_(lockFile(dir)) {
  // Lock, then make sure the file locked is still the one at the path (a holder that was
  // releasing may have removed it in between); else try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(SourceLocation{dir, 0, 0, ""},
                       std::string("cannot create the lock file .lock: ") + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = err == EWOULDBLOCK ? holderOf(fd) : "";
      ::close(fd);
      if (err != EWOULDBLOCK)
        throw InputError(SourceLocation{dir, 0, 0, ""},
                         std::string("cannot lock the directory: ") + std::strerror(err));
      throw InputError(SourceLocation{dir, 0, 0, ""},
                       "in use by another pregrasp-bench process" +
                           (holder.empty() ? std::string() : " (" + holder + ")") +
                           ": wait for it to end, or choose another directory");
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino) {
      fd_ = fd;
      const std::string who = "pid " + std::to_string(::getpid()) + " on " + hostName() + "\n";
      if (::ftruncate(fd_, 0) == 0) {
        const ssize_t n = ::pwrite(fd_, who.data(), who.size(), 0);
        (void)n;
      }
      return;
    }
    ::close(fd);
  }
  throw InputError(SourceLocation{dir, 0, 0, ""}, "cannot lock the directory");
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  // Removed while still held: a process waiting to lock it sees it gone and tries again.
  ::unlink(path_.c_str());
  ::close(fd_);
}

void requireOutputDir(const std::string& dir, const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(SourceLocation{dir, 0, 0, ""},
                     option + ": expected a directory, got " +
                         (fs::is_regular_file(st) ? "a regular file" : "another kind of file"));
}

bool createOutputDir(const std::string& dir, const std::string& option) {
  requireOutputDir(dir, option);
  std::error_code ec;
  const bool created = fs::create_directories(dir, ec);
  if (ec)
    throw InputError(SourceLocation{dir, 0, 0, ""},
                     option + ": cannot create the directory: " + ec.message());
  return created;
}

bool buildDiffers(const json& old, const json& now) {
  return text(old, "tool_version") != text(now, "tool_version") ||
         text(old, "git_sha") != text(now, "git_sha");
}

std::vector<std::string> resumeDifferences(const json& old, const json& now,
                                           bool allow_version_change) {
  std::vector<std::string> out;
  for (const char* field : {"tool", "schema"})
    if (text(old, field) != text(now, field))
      out.push_back(std::string(field) + ": " + text(old, field) + " there, " + text(now, field) +
                    " now");
  if (!allow_version_change) {
    for (const char* field : {"tool_version", "git_sha"})
      if (text(old, field) != text(now, field))
        out.push_back(std::string(field) + ": " + text(old, field) + " there, " + text(now, field) +
                      " now (another build; --allow-version-change continues)");
  }
  if (text(old, "config_hash") != text(now, "config_hash")) {
    std::vector<std::string> fields;
    configDifferences(old.value("config", json::object()), now.value("config", json::object()),
                      "config", fields);
    std::string line =
        "config_hash: " + text(old, "config_hash") + " there, " + text(now, "config_hash") + " now";
    for (std::size_t i = 0; i < fields.size() && i < 8; ++i) line += "\n    " + fields[i];
    if (fields.size() > 8) line += "\n    ... " + std::to_string(fields.size() - 8) + " more";
    out.push_back(line);
  }
  if (!old.contains("scene_files")) {
    out.push_back(
        "scene_files: not in the manifest (made by an older version): the scenes' "
        "content cannot be compared");
    return out;
  }
  for (const std::string& d : sceneDifferences(old, now)) out.push_back(d);
  return out;
}

std::vector<std::string> sceneDifferences(const json& old, const json& now) {
  std::vector<std::string> out;
  const auto before = scenesByName(old), after = scenesByName(now);
  for (const auto& [name, s] : after) {
    const auto it = before.find(name);
    if (it == before.end()) {
      out.push_back("scene " + name + " (" + text(s, "path") + "): not in the batch there");
      continue;
    }
    for (const auto& [field, what] : {std::pair<const char*, const char*>{"hash", "scene file"},
                                      {"urdf_hash", "URDF"},
                                      {"seeds_hash", "seed file"}}) {
      if (text(it->second, field) == text(s, field)) continue;
      const char* path_field = std::string(field) == "hash"        ? "path"
                               : std::string(field) == "urdf_hash" ? "urdf"
                                                                   : "seeds";
      out.push_back("scene " + name + ": " + what + " " + text(s, path_field) + ": content hash " +
                    text(it->second, field) + " there, " + text(s, field) + " now");
    }
  }
  for (const auto& [name, s] : before)
    if (!after.count(name))
      out.push_back("scene " + name + " (" + text(s, "path") + "): in the batch there, not now");
  return out;
}

}  // namespace pgb::bench
