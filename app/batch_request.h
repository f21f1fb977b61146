// What `run` (and `sweep`, once per grid point) hands to the batch runner: the scenes, the
// options, the protocol and the run directory, with the batch flags. executeBatch() reads
// every scene before writing anything, locks the run directory (a second process exits 2),
// refuses to resume a directory made by other inputs, writes manifest.json, runs the batch,
// writes runs.csv, summary.json and manifest.json again, and returns the exit code (0 done,
// 130 interrupted by SIGINT/SIGTERM).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/batch.h"
#include "bench/runner_options.h"

namespace pgb::app {

struct BatchRequest {
  std::vector<std::string> scenes;
  bench::RunnerOptions options;  ///< validated by executeBatch()
  bench::Protocol protocol = bench::Protocol::Single;
  /// alpha_sweep: run every alpha of options.alphas (false: options.alpha only, as --alpha).
  bool sweep_alphas = false;
  std::string dir;          ///< run directory
  std::string config_file;  ///< empty: built-in defaults
  int jobs = 1;
  bench::Shard shard;
  bool resume = false, quiet = false;
  /// --resume into a directory made by another build (tool_version, git_sha): allowed, and
  /// the earlier builds listed in the manifest (`earlier_builds`).
  bool allow_version_change = false;
  std::vector<std::string> argv;  ///< the command line, for the manifest
  nlohmann::json manifest_extra;  ///< more manifest fields (e.g. the sweep point)
};

int executeBatch(const BatchRequest& request);

/// The worker threads of a --jobs value: N >= 1 itself, not given the number of cores;
/// InputError for N < 1.
int jobsFromFlag(std::optional<int> jobs);
/// The shard of a --shard value ("I/N", I from 0); an empty value is the whole batch.
/// InputError when malformed.
bench::Shard shardFromFlag(const std::string& text);

}  // namespace pgb::app
