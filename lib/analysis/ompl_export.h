// Export of a run directory in OMPL's benchmark log format (OMPL doc/markdown/benchmark.md,
// "The benchmark logfile format"), so that ompl_benchmark_statistics.py can build its SQLite
// database and Planner Arena can show the results. One experiment per (scene, protocol,
// alpha), the algorithms as its planners, one run per seed (lib/records/README.md "OMPL export").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "records/record.h"

namespace pgb::bench {

/// One experiment's log: its name ("<scene>/<protocol>/alpha=<alpha>", no white space) and
/// the text of the log file.
struct OmplLog {
  std::string scene;
  Protocol protocol = Protocol::Single;
  double alpha = 0.0;
  std::string experiment;
  std::string text;
};

/// The logs of a run directory's records (in the order scene, protocol, alpha, each as it
/// first appears), described by its manifest (tool_version, git_sha, date, host, cpu,
/// config, seed_files, master_seed). Throws InputError when there are no records or the
/// manifest lacks a field the log needs; `manifest_file` only goes into messages.
std::vector<OmplLog> omplLogs(const std::vector<RunRecord>& records, const nlohmann::json& manifest,
                              const std::string& manifest_file = "manifest.json");

/// The file each log goes to: `out` itself when there is one experiment, else
/// "<out without .log>_<scene>_<protocol>_alpha<alpha>.log" per experiment.
std::vector<std::string> omplLogFiles(const std::vector<OmplLog>& logs, const std::string& out);

/// Reads DIR/runs.jsonl and DIR/manifest.json and writes the logs (atomically) to the
/// files omplLogFiles() names. Returns those files.
std::vector<std::string> exportOmpl(const std::string& dir, const std::string& out);

}  // namespace pgb::bench
