// Single-source search over the pushing lattice (paper §V): Dijkstra from o_s gives the
// cost-to-come u of every state (eq. 4 with U = distance travelled by the object), then
// paths to any state with the pushed side of every segment.
//
// Edges: from every state, each enabled side with each primitive (4 x 3). Switching
// sides is free and happens implicitly: an edge of side s needs the hand to fit behind
// face s at its start and along it. Edges can be forbidden (the arm cannot follow the
// push) and the search re-run.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "push/push_problem.h"

namespace pgb {

/// Key of the edge (state, side, primitive).
std::int64_t edgeKey(StateId s, int side, PrimitiveKind p);
using BlockedEdges = std::unordered_set<std::int64_t>;

struct CostToCome {
  enum class Status { Ok, StartOffSupport };
  Status status = Status::Ok;
  std::string message;
  std::vector<double> cost;               ///< m; +inf where unreachable
  std::vector<std::int32_t> parent;       ///< predecessor state, -1 at starts and unreachable
  std::vector<std::uint8_t> parent_edge;  ///< side * 3 + primitive of the edge from parent
  std::size_t reachable = 0;
  double max_cost = 0.0;  ///< largest finite cost, m
  double time_s = 0.0;
  bool reached(StateId s) const {
    return s >= 0 && parent.size() > std::size_t(s) && cost[s] < 1e300;
  }
  std::size_t bytes() const;
};
const char* toString(CostToCome::Status s);

/// Dijkstra from problem.startStates() (all symmetric headings of o_s at cost 0), never
/// using a blocked edge. Exact: buckets narrower than the shortest primitive (Dial),
/// so states of one bucket cannot improve one another.
CostToCome computeCostToCome(const PushProblem& problem, const BlockedEdges& blocked = {});

struct PathSegment {
  StateId from = -1, to = -1;
  PushSide side = PushSide::PosX;
  PrimitiveKind primitive = PrimitiveKind::Straight;
  double length_m = 0.0;
};

struct PushPath {
  bool found = false;
  std::vector<PathSegment> segments;  ///< from a start state to the goal
  double length_m = 0.0;              ///< sum of the segment lengths
};

/// The lattice path to `goal` (found = false when unreachable).
PushPath extractPath(const PushProblem& problem, const CostToCome& ctc, StateId goal);

/// A pose along a path: object, hand (push_model.h handPose) and pushed side.
struct PathSample {
  Pose2 object;
  Pose2 hand;
  PushSide side = PushSide::PosX;
  double distance_m = 0.0;  ///< object centre's distance travelled so far
  int segment = 0;
};

/// The primitives' own samples along every segment (end points included).
std::vector<PathSample> samplePath(const PushProblem& problem, const PushPath& path);

/// Forbids the edge of a segment (e.g. when the arm cannot follow it); re-run
/// computeCostToCome with the set to re-plan.
void blockSegment(BlockedEdges& blocked, const PathSegment& segment);

}  // namespace pgb
