// Run directories between invocations: an exclusive lock, so that two processes never write
// one directory, and the check that `--resume` continues the batch a directory holds and not
// another (lib/records/README.md "Resume").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pgb::bench {

/// An exclusive lock on a directory, held for the object's lifetime: flock(2) of DIR/.lock
/// (which names the holder's pid and host), removed again on release. A process that ends in
/// any way releases it. InputError at once when another process holds it.
class DirLock {
 public:
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  /// The lock file of `dir`.
  static std::string lockFile(const std::string& dir);

 private:
  std::string path_;
  int fd_ = -1;
};

/// InputError unless `dir` (the value of `option`, e.g. "--out") is a directory or does not
/// exist yet.
void requireOutputDir(const std::string& dir, const std::string& option);

/// Creates `dir` and its parents (requireOutputDir first); true when it did not exist.
/// InputError when it cannot be created.
bool createOutputDir(const std::string& dir, const std::string& option);

/// What differs between the manifest a run directory holds (`old`) and the manifest of an
/// invocation that would continue it (`now`), one line per difference, each naming what
/// differs and both values: the tool and schema; the configuration (config_hash, with the
/// configuration's fields that differ); the scenes (by name, scene_files: scenes added or
/// left out, and the content hashes of the scene file, its URDF and its seed file); and,
/// unless allow_version_change, the build (tool_version, git_sha). Empty when the batch may
/// continue.
std::vector<std::string> resumeDifferences(const nlohmann::json& old, const nlohmann::json& now,
                                           bool allow_version_change);

/// The scene part of resumeDifferences(): scenes (by name) in one manifest's scene_files and
/// not in the other's, and the content hashes of scene file, URDF and seed file that differ.
std::vector<std::string> sceneDifferences(const nlohmann::json& old, const nlohmann::json& now);

/// The build of a manifest differs from the other's (tool_version or git_sha).
bool buildDiffers(const nlohmann::json& old, const nlohmann::json& now);

}  // namespace pgb::bench
