// The algorithms a batch can run, by name. Records, configs and the scripts speak the
// names (RunRecord::algorithm, `algorithms:` in a config, scripts/pgb/records.py's
// ALGORITHM_ORDER, which lists them in this order); the code compares the enum.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pgb::bench {

enum class Algorithm {
  ReconfigurationChomp,  ///< CHOMP with the start on the surface and the start cost u_R
  PregraspChomp,         ///< CHOMP from the fixed start at o*
  StartsetChomp,         ///< CHOMP with the start on the surface, no start cost
  BestOf,                ///< the cheaper successful of Pre-Grasp and Start-Set CHOMP
  PregraspRrtConnect,    ///< OMPL RRT-Connect from Pre-Grasp CHOMP's start
  StartsetRrtConnect,    ///< OMPL RRT-Connect from starts drawn on the surface
  PregraspRrtStar,       ///< OMPL RRT* from Pre-Grasp CHOMP's start
};

/// Every algorithm, in the enum's order.
const std::vector<Algorithm>& allAlgorithms();
/// Its name in records and configs, e.g. "reconfiguration_chomp".
const char* toString(Algorithm a);
/// The algorithm of a name; nullopt for an unknown one.
std::optional<Algorithm> algorithmFromName(std::string_view name);
/// One of the three CHOMP variants (not best-of, not a baseline).
bool isChompVariant(Algorithm a);
/// One of the OMPL baselines.
bool isOmplBaseline(Algorithm a);

}  // namespace pgb::bench
