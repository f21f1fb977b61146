// `pregrasp-bench check SUMMARY --baseline BASELINE [--tolerances FILE.yaml]`: compares a
// summary.json with a baseline summary.json (lib/analysis/check.h). Exit 0 when every statistic
// is within tolerance, 1 when one is not (each printed), 2 for a malformed file or an entry
// present on one side only.
#include <iostream>
#include <memory>

#include "analysis/check.h"
#include "app/command.h"

namespace pgb::app {
namespace {

struct CheckArgs {
  std::string summary;
  std::string baseline;
  std::string tolerances;
};

const CommandRegistrar kCheckRegistrar(
    "check",
    "Compare a summary.json with a baseline (exit 1: a statistic out of tolerance, 2: malformed "
    "or mismatched files)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<CheckArgs>();
      sub.add_option("summary", args->summary, "summary.json to check")->required();
      sub.add_option("--baseline", args->baseline, "baseline summary.json")->required();
      sub.add_option("--tolerances", args->tolerances,
                     "YAML of tolerances (default: success_rate 0.10 absolute, cost_mean and "
                     "cost_median 10 % relative, iterations_mean 15 % relative, "
                     "improvement_pct 10 points, cases exact)");
      return [args] {
        return bench::runCheck(args->summary, args->baseline, args->tolerances, std::cout,
                               std::cerr);
      };
    });

}  // namespace
}  // namespace pgb::app
