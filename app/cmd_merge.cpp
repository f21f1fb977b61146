// `pregrasp-bench merge DIR... --out DIR`: combines run directories of one batch (the shards
// of `run --shard I/N`, or parts run elsewhere) into a new one: runs.jsonl (one record per
// key, canonical order), runs.csv, summary.json, manifest.json. Exit 0 when every expected
// run is there, 1 when runs or shards are missing or duplicates disagree (the directory is
// written all the same), 2 on bad input: a missing or malformed file, or manifests of
// different configurations or builds (nothing is written then).
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "batch/merge.h"
#include "core/error.h"
#include "records/run_dir.h"

namespace pgb::app {
namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int runMerge(const MergeArgs& a) {
  std::vector<std::string> argv = {"pregrasp-bench", "merge"};
  argv.insert(argv.end(), a.dirs.begin(), a.dirs.end());
  argv.insert(argv.end(), {"--out", a.out});
  for (const std::string& d : a.dirs) {
    if (d == a.out) throw InputError("merge: --out " + a.out + " is one of the inputs");
  }
  bench::requireOutputDir(a.out, "--out");
  if (std::filesystem::exists(std::filesystem::path(a.out) / "runs.jsonl"))
    throw InputError(a.out + " already holds runs.jsonl: merge writes a new run directory");
  const bench::MergeResult merged = bench::mergeRunDirs(a.dirs, argv, std::cerr);
  bench::writeMerged(a.out, merged);
  int ok = 0;
  for (const bench::RunRecord& r : merged.records) ok += r.success ? 1 : 0;
  std::cerr << a.out << ": " << merged.records.size() << " runs, " << ok << " successful\n";
  if (!merged.complete()) {
    std::cerr << "merge: incomplete (missing runs or shards, or conflicting duplicates)\n";
    return kExitCheckFailed;
  }
  return kExitOk;
}

const CommandRegistrar kMergeRegistrar(
    "merge", "Combine the run directories of a batch's shards into one",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<MergeArgs>();
      sub.add_option("dirs", a->dirs, "run directories (each with runs.jsonl and manifest.json)")
          ->required();
      sub.add_option("--out", a->out, "new run directory to write")->required();
      return [a] { return runMerge(*a); };
    });

}  // namespace
}  // namespace pgb::app
