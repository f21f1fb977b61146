// Files derived from runs.jsonl in a run directory: runs.csv, summary.json and manifest.json
// (lib/records/README.md "Run directory"). Each is written to FILE.tmp, synced and renamed
// over FILE, so a crash leaves either the old file or the new one, never half of one.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/summary.h"
#include "records/record.h"

namespace pgb::bench {

/// The current UTC time formatted with strftime's `format` (e.g. "%Y-%m-%dT%H:%M:%SZ").
std::string utcNow(const char* format);

/// Writes `contents` to path + ".tmp", fsyncs it and renames it to `path`. Throws
/// std::runtime_error naming the file on failure (the temporary is removed).
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Columns of runs.csv, in order (README "runs.csv").
const std::vector<std::string>& csvColumns();
/// One CSV line (RFC 4180 quoting, "\n" ended) of a record: numbers in shortest round-trip
/// form, non-finite numbers as empty cells, booleans as true / false.
std::string csvRow(const RunRecord& r);
/// Header line and one row per record, in the given order.
std::string runsCsv(const std::vector<RunRecord>& records);

/// A scene of the batch, for the manifest's `scene_files`.
struct ManifestScene {
  std::string name, path;
  std::uint64_t hash = 0;  ///< stableHash of the scene file's bytes (Scene::file_hash)
  std::string urdf;
  std::uint64_t urdf_hash = 0;  ///< of the URDF's bytes (Scene::urdf_hash)
  std::string content_hash;     ///< Scene::contentHash(), the run keys' scene hash
  std::string seeds;            ///< its seed file, hashed by content as seed_files
};

/// What the manifest records about the invocation besides the build and the machine.
struct ManifestInput {
  std::vector<std::string> command_line;             ///< argv
  nlohmann::json config = nlohmann::json::object();  ///< the configuration the runs used
  std::vector<std::string> seed_files;  ///< hashed by content (missing file: InputError)
  std::vector<ManifestScene> scenes;    ///< `scene_files`
  /// Extra top-level fields (e.g. "master_seed", "shard"); may not replace a standard one.
  nlohmann::json extra = nlohmann::json::object();
};

/// The manifest: tool, tool_version, git_sha (core/version.h), schema, date (UTC,
/// ISO 8601), host, command_line, config, config_hash (configHash()), seed_files
/// [{path, hash}] with hash = hex of stableHash of the file's bytes, scene_files [{name, path,
/// hash, urdf, urdf_hash, content_hash, seeds, seeds_hash}], and the extra fields. A file
/// that readInputFile() has read is hashed as it was read (inputFileHash()), not read again.
nlohmann::json makeManifest(const ManifestInput& in);

/// DIR/runs.csv, DIR/summary.json (toJson(summarize(records))) and DIR/manifest.json.
void writeRunsCsv(const std::string& dir, const std::vector<RunRecord>& records);
void writeSummary(const std::string& dir, const Summary& summary);
void writeManifest(const std::string& dir, const nlohmann::json& manifest);
/// DIR/drill.jsonl: the `drill` traces of the records that have one, one per line in the
/// records' order (experiment/drill.h); not written when none has.
void writeDrillTraces(const std::string& dir, const std::vector<RunRecord>& records);
/// All of them, from the records of runs.jsonl.
void writeOutputs(const std::string& dir, const std::vector<RunRecord>& records,
                  const ManifestInput& manifest);

}  // namespace pgb::bench
