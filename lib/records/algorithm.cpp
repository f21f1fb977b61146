#include "records/algorithm.h"

#include "core/enum_names.h"

namespace pgb::bench {

const std::vector<Algorithm>& allAlgorithms() {
  static const std::vector<Algorithm> all = {
      Algorithm::ReconfigurationChomp, Algorithm::PregraspChomp,
      Algorithm::StartsetChomp,        Algorithm::BestOf,
      Algorithm::PregraspRrtConnect,   Algorithm::StartsetRrtConnect,
      Algorithm::PregraspRrtStar};
  return all;
}

namespace {
constexpr EnumName<Algorithm> kNames[] = {
    {Algorithm::ReconfigurationChomp, "reconfiguration_chomp"},
    {Algorithm::PregraspChomp, "pregrasp_chomp"},
    {Algorithm::StartsetChomp, "startset_chomp"},
    {Algorithm::BestOf, "best_of"},
    {Algorithm::PregraspRrtConnect, "pregrasp_rrtconnect"},
    {Algorithm::StartsetRrtConnect, "startset_rrtconnect"},
    {Algorithm::PregraspRrtStar, "pregrasp_rrtstar"}};
}  // namespace

const char* toString(Algorithm a) { return nameIn(kNames, a); }

std::optional<Algorithm> algorithmFromName(std::string_view name) { return valueIn(kNames, name); }

bool isChompVariant(Algorithm a) {
  return a == Algorithm::ReconfigurationChomp || a == Algorithm::PregraspChomp ||
         a == Algorithm::StartsetChomp;
}

bool isOmplBaseline(Algorithm a) {
  return a == Algorithm::PregraspRrtConnect || a == Algorithm::StartsetRrtConnect ||
         a == Algorithm::PregraspRrtStar;
}

}  // namespace pgb::bench
