// PushSummary: a JSON-friendly record of one reconfiguration planning run (plain fields
// only, for the run records; the CLI and writers live elsewhere).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "push/cost_to_come.h"

namespace pgb {

struct PushWaypoint {
  double x = 0.0, y = 0.0, theta = 0.0;  ///< object pose, m and rad
  std::string side;                      ///< pushed side ("+x", ...) of the segment ending here
};

struct PushSummary {
  std::string status;  ///< CostToCome::Status as a string
  std::string message;
  std::size_t states = 0;     ///< lattice size
  std::size_t reachable = 0;  ///< states reached from o_s
  double max_cost_m = 0.0;
  double time_s = 0.0;                       ///< search time
  std::array<double, 4> turning_radius_m{};  ///< per PushSide
  bool path_found = false;
  double path_length_m = 0.0;
  std::vector<PushWaypoint> path;  ///< start, then the end of every segment
};

/// Summary of a search, with the path to `goal` (-1: no path).
PushSummary summarize(const PushProblem& problem, const CostToCome& ctc, StateId goal = -1);

}  // namespace pgb
