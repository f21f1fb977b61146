#include "bench/batch.h"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

namespace pgb::bench {

std::string progressLine(const RunRecord& r) {
  std::ostringstream s;
  s << r.scene << " seed " << r.seed << " " << r.algorithm << ": " << toString(r.status)
    << ", cost " << r.cost.total << ", " << r.time_s << " s";
  if (!r.success && !r.message.empty()) s << " (" << r.message << ")";
  return s.str();
}

std::vector<RunRecord> runBatch(std::vector<SceneSetup*> scenes, const RunnerOptions& options,
                                Protocol protocol, RunLog& log, std::ostream* progress) {
  std::map<std::string, RunRecord> done;
  for (const RunRecord& r : log.existing().records) done.emplace(r.key, r);
  const auto has = [&](const std::string& a) {
    return std::find(options.algorithms.begin(), options.algorithms.end(), a) !=
           options.algorithms.end();
  };
  std::vector<RunRecord> out;
  for (SceneSetup* setup : scenes) {
    for (int seed = 0; seed < static_cast<int>(setup->seeds().seeds.size()); ++seed) {
      std::map<std::string, RunRecord> of_case;
      std::function<const RunRecord&(const std::string&)> get =
          [&](const std::string& algorithm) -> const RunRecord& {
        auto it = of_case.find(algorithm);
        if (it != of_case.end()) return it->second;
        const RunRecord base = newRecord(*setup, seed, algorithm, protocol, options);
        const auto found = done.find(base.key);
        const bool fresh = found == done.end();
        RunRecord r;
        if (!fresh) {
          r = found->second;
        } else if (algorithm == "best_of") {
          r = bestOf(*setup, seed, protocol, options, get("pregrasp_chomp"), get("startset_chomp"));
        } else {
          r = runAlgorithm(*setup, seed, algorithm, protocol, options);
        }
        // best_of's parts are written only when they were asked for.
        if (has(algorithm)) {
          if (fresh) log.append(r);
          if (progress) *progress << progressLine(r) << (fresh ? "" : " [in the log]") << "\n";
          out.push_back(r);
        }
        return of_case.emplace(algorithm, std::move(r)).first->second;
      };
      for (const std::string& a : options.algorithms) get(a);
    }
  }
  return out;
}

}  // namespace pgb::bench
