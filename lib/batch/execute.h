// One batch from scene files to a finished run directory: what `run` (and `sweep`, once per
// grid point) does after parsing its flags. executeBatch() takes the run directory's lock
// first (a second process exits 2 at once), reads every scene before writing anything (a
// directory made only for the lock is removed again when the input is refused), refuses to
// resume a directory made by other inputs, writes manifest.json, runs the batch with SIGINT /
// SIGTERM stopping it (the first stops new cases, a second ends the process), writes
// runs.csv, summary.json and manifest.json again and returns the exit code (0 done, 130
// interrupted).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "records/runner_options.h"

namespace pgb::bench {

struct BatchRequest {
  std::vector<std::string> scenes;
  RunnerOptions options;  ///< validated by executeBatch()
  Protocol protocol = Protocol::Single;
  /// alpha_sweep: run every alpha of options.alphas (false: options.alpha only, as --alpha).
  bool sweep_alphas = false;
  std::string dir;          ///< run directory
  std::string config_file;  ///< empty: built-in defaults
  int jobs = 1;
  Shard shard;
  bool resume = false, quiet = false;
  /// --resume into a directory made by another build (tool_version, git_sha): allowed, and
  /// the earlier builds listed in the manifest (`earlier_builds`).
  bool allow_version_change = false;
  std::vector<std::string> argv;  ///< the command line, for the manifest
  nlohmann::json manifest_extra;  ///< more manifest fields (e.g. the sweep point)
};

/// The batch of `request`; InputError for bad input (nothing written but the lock's
/// directory, removed again when it was made for the lock).
int executeBatch(const BatchRequest& request);

/// Whether DIR/runs.jsonl exists and is not empty.
bool hasRuns(const std::string& dir);

}  // namespace pgb::bench
