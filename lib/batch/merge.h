// `pregrasp-bench merge`: combines run directories of one batch (its shards, or parts of it
// run on different machines) into one (lib/records/README.md "Merging shards").
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "records/record.h"

namespace pgb::bench {

struct MergeResult {
  std::vector<RunRecord> records;  ///< one per key, in the canonical order (sortRecords())
  nlohmann::json manifest;         ///< the merged manifest
  int duplicates = 0;              ///< keys found in more than one directory
  int conflicting = 0;             ///< ... of which the records differ beyond their timings
  int expected = -1;               ///< runs the manifests expect; -1 when not known
  int missing = 0;                 ///< expected runs found in no directory
  std::vector<std::string> missing_shards;  ///< "I/N" of shards not among the directories
  /// Nothing missing and no conflicting duplicates.
  bool complete() const { return missing == 0 && missing_shards.empty() && conflicting == 0; }
};

/// Reads DIR/manifest.json and DIR/runs.jsonl of every directory and merges them, writing a
/// report (per directory: shard, runs, expected; duplicates; missing runs and shards) to
/// `report`. Throws InputError when a directory lacks either file, when a file is malformed,
/// or when the manifests differ in tool, tool_version, git_sha, schema, config_hash or the
/// content hashes of their scene_files (runs of different configurations, builds or scenes
/// cannot be merged). `command_line` goes into the merged
/// manifest.
MergeResult mergeRunDirs(const std::vector<std::string>& dirs,
                         const std::vector<std::string>& command_line, std::ostream& report);

/// Writes DIR/runs.jsonl (atomically, records in the given order), runs.csv, summary.json
/// and manifest.json. DIR is created; one that already holds runs.jsonl is an InputError.
void writeMerged(const std::string& dir, const MergeResult& merged);

/// toJson(r) without time_s and time: what must agree between two runs of the same key.
nlohmann::json withoutTimings(const RunRecord& r);

}  // namespace pgb::bench
