// `pregrasp-bench export-ompl DIR --out FILE.log`: a run directory (runs.jsonl and
// manifest.json) as OMPL benchmark logs, for ompl_benchmark_statistics.py and Planner
// Arena (lib/records/README.md "OMPL export"). One log per (scene, protocol, alpha): FILE
// itself when there is one, else FILE's stem with the experiment appended.
#include <iostream>

#include "analysis/ompl_export.h"
#include "app/command.h"
#include "core/error.h"

namespace pgb::app {
namespace {

struct ExportArgs {
  std::string dir, out;
};

const CommandRegistrar kExportOmplRegistrar(
    "export-ompl", "Write a run directory as OMPL benchmark logs (Planner Arena)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<ExportArgs>();
      sub.add_option("dir", a->dir, "run directory (runs.jsonl, manifest.json)")->required();
      sub.add_option("--out", a->out, "log file to write (FILE.log)")->required();
      return [a] {
        for (const std::string& f : bench::exportOmpl(a->dir, a->out)) {
          std::cout << f << "\n";
        }
        return kExitOk;
      };
    });

}  // namespace
}  // namespace pgb::app
