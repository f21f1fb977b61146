#include "push/push_summary.h"

namespace pgb {

PushSummary summarize(const PushProblem& pb, const CostToCome& ctc, StateId goal) {
  PushSummary s;
  s.status = toString(ctc.status);
  s.message = ctc.message;
  s.states = static_cast<std::size_t>(pb.numStates());
  s.reachable = ctc.reachable;
  s.max_cost_m = ctc.max_cost;
  s.time_s = ctc.time_s;
  for (int i = 0; i < kNumPushSides; ++i) s.turning_radius_m[i] = pb.radius(i);
  if (goal < 0) return s;
  const PushPath path = extractPath(pb, ctc, goal);
  s.path_found = path.found;
  s.path_length_m = path.length_m;
  if (!path.found) return s;
  const StateId first = path.segments.empty() ? goal : path.segments.front().from;
  const Pose2 p0 = pb.pose(first);
  s.path.push_back({p0.x, p0.y, p0.theta, ""});
  for (const auto& seg : path.segments) {
    const Pose2 p = pb.pose(seg.to);
    s.path.push_back({p.x, p.y, p.theta, toString(seg.side)});
  }
  return s;
}

}  // namespace pgb
