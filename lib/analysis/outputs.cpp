#include "analysis/outputs.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "core/error.h"
#include "core/input_file.h"
#include "core/rng.h"
#include "core/version.h"

namespace pgb::bench {

using nlohmann::json;

namespace {

std::string csvNumber(double v) { return std::isfinite(v) ? json(v).dump() : ""; }

std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// "<model name> (<n> logical CPUs)" from /proc/cpuinfo; "unknown" where there is none.
std::string cpuDescription() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.rfind("processor", 0) == 0) ++count;
    if (model.empty() && line.rfind("model name", 0) == 0) {
      const auto start = line.find_first_not_of(" \t", line.find(':') + 1);
      if (line.find(':') != std::string::npos && start != std::string::npos) {
        model = line.substr(start);
      }
    }
  }
  if (model.empty()) model = "unknown";
  return count > 0 ? model + " (" + std::to_string(count) + " logical CPUs)" : model;
}

std::string hostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string dumpFile(const json& j) {
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace

std::string utcNow(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string message = "cannot write " + tmp + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(message);
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string message =
        "cannot write " + path + ": " + std::strerror(synced ? errno : sync_errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(message);
  }
  // Make the rename itself durable; failure here leaves a complete file either way.
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> columns = {
      "key",        "scene",      "task",           "seed",
      "algorithm",  "protocol",   "alpha",          "success",
      "status",     "cost_total", "cost_transport", "cost_reconfiguration",
      "grasp_x",    "grasp_y",    "grasp_theta",    "iterations",
      "time_s",     "restarts",   "optimize_s",     "cost_map_s",
      "validate_s", "message"};
  return columns;
}

std::string csvRow(const RunRecord& r) {
  const std::vector<std::string> cells = {csvText(r.key),
                                          csvText(r.scene),
                                          pgb::toString(r.task),
                                          std::to_string(r.seed),
                                          csvText(r.algorithm),
                                          toString(r.protocol),
                                          csvNumber(r.alpha),
                                          r.success ? "true" : "false",
                                          toString(r.status),
                                          csvNumber(r.cost.total),
                                          csvNumber(r.cost.transport),
                                          csvNumber(r.cost.reconfiguration),
                                          csvNumber(r.grasp_pose.x),
                                          csvNumber(r.grasp_pose.y),
                                          csvNumber(r.grasp_pose.theta),
                                          std::to_string(r.iterations),
                                          csvNumber(r.time_s),
                                          std::to_string(r.restarts),
                                          csvNumber(r.time.optimize_s),
                                          csvNumber(r.time.cost_map_s),
                                          csvNumber(r.time.validate_s),
                                          csvText(r.message)};
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line + "\n";
}

std::string runsCsv(const std::vector<RunRecord>& records) {
  std::string out;
  for (std::size_t i = 0; i < csvColumns().size(); ++i) out += (i ? "," : "") + csvColumns()[i];
  out += "\n";
  for (const RunRecord& r : records) out += csvRow(r);
  return out;
}

json makeManifest(const ManifestInput& in) {
  // The content as it was read, if it was: the hash of what the runs used.
  const auto fileHash = [](const std::string& path) {
    const std::optional<std::uint64_t> h = inputFileHash(path);
    return hex64(h ? *h : stableHash(readInputFile(path)));
  };
  json seeds = json::array();
  for (const std::string& path : in.seed_files)
    seeds.push_back({{"path", path}, {"hash", fileHash(path)}});
  json scenes = json::array();
  for (const ManifestScene& sc : in.scenes) {
    scenes.push_back({{"name", sc.name},
                      {"path", sc.path},
                      {"hash", hex64(sc.hash)},
                      {"urdf", sc.urdf},
                      {"urdf_hash", hex64(sc.urdf_hash)},
                      {"content_hash", sc.content_hash},
                      {"seeds", sc.seeds},
                      {"seeds_hash", sc.seeds.empty() ? "" : fileHash(sc.seeds)}});
  }
  std::string joined;
  for (const std::string& a : in.command_line) joined += (joined.empty() ? "" : " ") + a;
  json m = {
      {"tool", "pregrasp-bench"},
      {"tool_version", toolVersion()},
      {"git_sha", gitSha()},
      {"schema", kSchemaVersion},
      {"date", utcNow("%Y-%m-%dT%H:%M:%SZ")},
      {"host", hostName()},
      {"cpu", cpuDescription()},
      {"command_line", joined},
      {"argv", in.command_line},
      {"config", in.config},
      {"config_hash", configHash(in.config)},
      {"seed_files", std::move(seeds)},
      {"scene_files", std::move(scenes)},
  };
  if (!in.extra.is_object()) throw std::invalid_argument("makeManifest: extra must be an object");
  for (const auto& item : in.extra.items()) {
    if (m.contains(item.key())) {
      throw std::invalid_argument("makeManifest: extra field '" + item.key() +
                                  "' would replace a standard field");
    }
    m[item.key()] = item.value();
  }
  return m;
}

void writeRunsCsv(const std::string& dir, const std::vector<RunRecord>& records) {
  writeFileAtomic((std::filesystem::path(dir) / "runs.csv").string(), runsCsv(records));
}

void writeSummary(const std::string& dir, const Summary& summary) {
  writeFileAtomic((std::filesystem::path(dir) / "summary.json").string(),
                  dumpFile(toJson(summary)));
}

void writeManifest(const std::string& dir, const json& manifest) {
  writeFileAtomic((std::filesystem::path(dir) / "manifest.json").string(), dumpFile(manifest));
}

void writeOutputs(const std::string& dir, const std::vector<RunRecord>& records,
                  const ManifestInput& manifest) {
  writeManifest(dir, makeManifest(manifest));
  writeRunsCsv(dir, records);
  writeSummary(dir, summarize(records));
  writeDrillTraces(dir, records);
}

void writeDrillTraces(const std::string& dir, const std::vector<RunRecord>& records) {
  std::string text;
  for (const RunRecord& r : records)
    if (!r.drill.is_null()) text += r.drill.dump() + "\n";
  if (!text.empty()) writeFileAtomic((std::filesystem::path(dir) / "drill.jsonl").string(), text);
}

}  // namespace pgb::bench
