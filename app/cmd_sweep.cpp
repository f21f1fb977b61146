// `pregrasp-bench sweep SWEEP.yaml [--out DIR] [--jobs N] [--shard I/N] [--resume
//  [--allow-version-change]] [--quiet]`: every point of the sweep file's grid (lib/batch/sweep.h)
//  run as a batch of its
// own in DIR/<point>/ (runs.jsonl, runs.csv, summary.json, manifest.json with the point's
// overrides), and DIR/sweep.json, the index of the points. The whole file is read and checked
// before anything runs; a sweep that fails before a point wrote anything leaves no --out
// directory behind. Two sweeps never share a directory (it is locked). Exit 0 when every point
// completed, 2 on bad input, 130 when interrupted (the points so far are written; --resume
// continues).
#include <filesystem>
#include <iostream>
#include <optional>

#include "analysis/outputs.h"
#include "app/batch_request.h"
#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "batch/sweep.h"
#include "core/error.h"
#include "records/json_input.h"
#include "records/run_dir.h"

namespace pgb::app {
namespace {

struct SweepArgs {
  std::string file, out, shard;
  int jobs = 0;
  bool jobs_given = false;
  bool resume = false, quiet = false, allow_version_change = false;
};

int sweepPoints(const SweepArgs& a, const bench::SweepSpec& spec, int jobs,
                const bench::Shard& shard, const std::string& dir);

int runSweep(const SweepArgs& a) {
  using namespace bench;
  const SweepSpec spec = loadSweep(a.file);
  const int jobs = jobsFromFlag(a.jobs_given ? std::optional<int>(a.jobs) : std::nullopt);
  const Shard shard = shardFromFlag(a.shard);
  const std::string dir = a.out.empty() ? utcNow("out/sweep-%Y%m%dT%H%M%SZ") : a.out;
  // A sweep that fails before its first point wrote anything leaves no directory behind.
  const bool created = createOutputDir(dir, "--out");
  try {
    const DirLock lock(dir);
    return sweepPoints(a, spec, jobs, shard, dir);
  } catch (const InputError&) {
    std::error_code ec;
    if (created && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
    throw;
  }
}

// DIR is this sweep's: a run directory is refused, and a sweep directory is continued only
// with --resume and only when its index's points are this sweep's first points (names and
// overrides), so that sweep.json never drops or mixes points of another grid.
void requireSweepDir(const SweepArgs& a, const bench::SweepSpec& spec, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "runs.jsonl", ec))
    throw InputError(dir +
                     ": --out: expected a sweep directory, got a run directory (it holds "
                     "runs.jsonl): choose another --out");
  const std::string index_file = (fs::path(dir) / "sweep.json").string();
  if (!fs::exists(index_file, ec)) return;
  if (!a.resume)
    throw InputError(dir +
                     " already holds a sweep (sweep.json): pass --resume to continue it, "
                     "or choose another --out");
  const nlohmann::json old = bench::loadJsonFile(index_file);
  const nlohmann::json* points =
      old.contains("points") && old["points"].is_array() ? &old["points"] : nullptr;
  if (!points)
    throw InputError(SourceLocation{index_file, 0, 0, "points"}, "expected a list of points");
  for (std::size_t i = 0; i < points->size(); ++i) {
    const nlohmann::json& p = (*points)[i];
    nlohmann::json overrides = nlohmann::json::object();
    if (i < spec.points.size())
      for (const auto& [k, v] : spec.points[i].overrides) overrides[k] = v;
    if (i >= spec.points.size() || !p.is_object() || p.value("name", "") != spec.points[i].name ||
        p.value("overrides", nlohmann::json()) != overrides)
      throw InputError(SourceLocation{index_file, 0, 0, "points"},
                       "expected the points of " + spec.file + ", got another grid's (point " +
                           std::to_string(i + 1) + ": " +
                           (p.is_object() ? p.value("name", "?") : std::string("?")) +
                           (i < spec.points.size() ? " there, " + spec.points[i].name + " now"
                                                   : ", which this sweep does not have") +
                           "): choose another --out");
  }
}

int sweepPoints(const SweepArgs& a, const bench::SweepSpec& spec, int jobs,
                const bench::Shard& shard, const std::string& dir) {
  using namespace bench;
  requireSweepDir(a, spec, dir);
  nlohmann::json index = {{"sweep_file", spec.file},
                          {"scenes", spec.scenes},
                          {"config_file", spec.config},
                          {"protocol", toString(spec.protocol)},
                          {"points", nlohmann::json::array()}};
  int rc = kExitOk;
  for (std::size_t i = 0; i < spec.points.size(); ++i) {
    const SweepPoint& p = spec.points[i];
    std::cerr << "sweep point " << i + 1 << "/" << spec.points.size() << ": " << p.name << "\n";
    BatchRequest req;
    req.scenes = spec.scenes;
    req.options = p.options;
    req.protocol = spec.protocol;
    req.sweep_alphas = spec.protocol == Protocol::AlphaSweep;
    req.dir = (std::filesystem::path(dir) / p.dir).string();
    req.config_file = spec.config;
    req.jobs = jobs;
    req.shard = shard;
    req.resume = a.resume;
    req.allow_version_change = a.allow_version_change;
    req.quiet = a.quiet;
    req.argv = {"pregrasp-bench", "sweep", a.file, "--out", dir};
    nlohmann::json overrides = nlohmann::json::object();
    for (const auto& [k, v] : p.overrides) overrides[k] = v;
    req.manifest_extra["sweep"] = {
        {"file", spec.file}, {"point", p.name}, {"overrides", overrides}};
    rc = executeBatch(req);
    index["points"].push_back({{"name", p.name}, {"dir", p.dir}, {"overrides", overrides}});
    if (rc != kExitOk) break;
  }
  writeJson(index, (std::filesystem::path(dir) / "sweep.json").string());
  std::cerr << dir << ": " << index["points"].size() << " of " << spec.points.size()
            << " sweep points\n";
  return rc;
}

const CommandRegistrar kSweepRegistrar(
    "sweep", "Run every point of a parameter grid (SWEEP.yaml), one run directory per point",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<SweepArgs>();
      sub.add_option("sweep", a->file,
                     "sweep file (lib/batch/sweep.h; e.g. configs/sweep_example.yaml)")
          ->required();
      sub.add_option("--out", a->out, "sweep directory (default out/sweep-<UTC timestamp>)")
          ->check(nonEmptyPath());
      CLI::Option* jobs = sub.add_option("--jobs,-j", a->jobs,
                                         "cases run in parallel (default: the number of cores)");
      sub.add_option("--shard", a->shard, "run only shard I of N of every point (I from 0)");
      sub.add_flag("--resume", a->resume, "continue the sweep in --out DIR");
      sub.add_flag("--allow-version-change", a->allow_version_change,
                   "with --resume: continue points whose runs another build made");
      sub.add_flag("--quiet,-q", a->quiet, "no progress on stderr");
      return [a, jobs] {
        a->jobs_given = jobs->count() > 0;
        return runSweep(*a);
      };
    });

}  // namespace
}  // namespace pgb::app
