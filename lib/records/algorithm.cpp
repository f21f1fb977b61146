#include "records/algorithm.h"

namespace pgb::bench {

const std::vector<Algorithm>& allAlgorithms() {
  static const std::vector<Algorithm> all = {
      Algorithm::ReconfigurationChomp, Algorithm::PregraspChomp,
      Algorithm::StartsetChomp,        Algorithm::BestOf,
      Algorithm::PregraspRrtConnect,   Algorithm::StartsetRrtConnect,
      Algorithm::PregraspRrtStar};
  return all;
}

const char* toString(Algorithm a) {
  switch (a) {
    case Algorithm::ReconfigurationChomp:
      return "reconfiguration_chomp";
    case Algorithm::PregraspChomp:
      return "pregrasp_chomp";
    case Algorithm::StartsetChomp:
      return "startset_chomp";
    case Algorithm::BestOf:
      return "best_of";
    case Algorithm::PregraspRrtConnect:
      return "pregrasp_rrtconnect";
    case Algorithm::StartsetRrtConnect:
      return "startset_rrtconnect";
    case Algorithm::PregraspRrtStar:
      return "pregrasp_rrtstar";
  }
  return "?";
}

std::optional<Algorithm> algorithmFromName(std::string_view name) {
  for (Algorithm a : allAlgorithms())
    if (name == toString(a)) return a;
  return std::nullopt;
}

bool isChompVariant(Algorithm a) {
  return a == Algorithm::ReconfigurationChomp || a == Algorithm::PregraspChomp ||
         a == Algorithm::StartsetChomp;
}

bool isOmplBaseline(Algorithm a) {
  return a == Algorithm::PregraspRrtConnect || a == Algorithm::StartsetRrtConnect ||
         a == Algorithm::PregraspRrtStar;
}

}  // namespace pgb::bench
