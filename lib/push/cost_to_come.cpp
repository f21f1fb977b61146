#include "push/cost_to_come.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace pgb {

std::int64_t edgeKey(StateId s, int side, PrimitiveKind p) {
  return static_cast<std::int64_t>(s) * (kNumPushSides * kNumPrimitives) + side * kNumPrimitives +
         static_cast<int>(p);
}

const char* toString(CostToCome::Status s) {
  return s == CostToCome::Status::Ok ? "ok" : "start_off_support";
}

std::size_t CostToCome::bytes() const {
  return sizeof(*this) + cost.capacity() * sizeof(double) + parent.capacity() * 4 +
         parent_edge.capacity();
}

CostToCome computeCostToCome(const PushProblem& pb, const BlockedEdges& blocked) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = pb.numStates();
  CostToCome r;
  r.cost.assign(n, std::numeric_limits<double>::infinity());
  r.parent.assign(n, -1);
  r.parent_edge.assign(n, 0);
  const std::vector<StateId> starts = pb.startStates();
  if (starts.empty()) {
    r.status = CostToCome::Status::StartOffSupport;
    r.message = "the start pose is not over the support's top face (minus support_margin_m)";
    return r;
  }
  // Bucket width below the shortest edge: a state popped from bucket b has its final cost.
  const double w = pb.lattice().minLength() * (1.0 - 1e-9);
  std::vector<std::vector<StateId>> buckets(1);
  // During the search a closed state holds its cost negated (exact, and never above any
  // path cost, which is > 0), so one comparison rejects both closed and non-improving
  // ends; signs are restored at the end.
  double* cost = r.cost.data();
  // Closed states also as bits (n / 8 bytes, cache-resident): most edges lead to closed
  // states, and this skips them without touching the cost array.
  std::vector<std::uint64_t> closed_bits((static_cast<std::size_t>(n) + 63) / 64, 0);
  std::uint64_t* closed = closed_bits.data();
  for (StateId s : starts) cost[s] = 0.0, buckets[0].push_back(s);
  const int K = pb.numHeadings(), nx = pb.states().nx;
  const bool masked = !pb.sideMaskEmpty();
  std::vector<StateId> cur;
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    cur.clear();
    cur.swap(buckets[b]);
    for (StateId u : cur) {
      const double cu = cost[u];
      if (std::signbit(cu)) continue;  // closed
      cost[u] = -cu;
      closed[u >> 6] |= std::uint64_t{1} << (u & 63);
      ++r.reachable;
      r.max_cost = std::max(r.max_cost, cu);
      const int k = u % K, c = u / K;
      const int ix = c % nx, iy = c / nx;
      const int oc = pb.obstacleIndex(ix, iy);
      const PushProblem::SearchEdge* edges = pb.searchEdges(k);
      // Same edge order as edgeKey: side-major, then primitive.
      for (int i = 0; i < kNumPushSides * kNumPrimitives; ++i) {
        const PushProblem::SearchEdge& e = edges[i];
        if (ix < e.ix_lo || ix > e.ix_hi || iy < e.iy_lo || iy > e.iy_hi) continue;
        const StateId v = u + e.dstate;
        if ((closed[v >> 6] >> (v & 63)) & 1) continue;
        const double cv = cu + e.length_m;
        if (cv >= cost[v]) continue;  // closed, or no improvement
        const int side = i / kNumPrimitives, p = i % kNumPrimitives;
        if (!blocked.empty() && blocked.count(edgeKey(u, side, static_cast<PrimitiveKind>(p))))
          continue;
        if (masked && !pb.sideAllowed(u, side)) continue;
        if (!pb.obstacleFree(oc, e)) continue;
        cost[v] = cv;
        r.parent[v] = u;
        r.parent_edge[v] = static_cast<std::uint8_t>(i);
        const std::size_t nb = std::max(b + 1, static_cast<std::size_t>(cv / w));
        if (nb >= buckets.size()) buckets.resize(nb + 1);
        buckets[nb].push_back(v);
      }
    }
  }
  for (int v = 0; v < n; ++v) cost[v] = std::abs(cost[v]);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

PushPath extractPath(const PushProblem& pb, const CostToCome& ctc, StateId goal) {
  PushPath path;
  if (!ctc.reached(goal)) return path;
  for (StateId v = goal; ctc.parent[v] >= 0; v = ctc.parent[v]) {
    PathSegment seg;
    seg.from = ctc.parent[v], seg.to = v;
    seg.side = static_cast<PushSide>(ctc.parent_edge[v] / kNumPrimitives);
    seg.primitive = static_cast<PrimitiveKind>(ctc.parent_edge[v] % kNumPrimitives);
    int ix, iy, k;
    pb.coords(seg.from, ix, iy, k);
    seg.length_m = pb.lattice().primitive(k, static_cast<int>(seg.side), seg.primitive).length_m;
    path.segments.insert(path.segments.begin(), seg);
  }
  // Summed in path order, the same order the search accumulated u.
  for (const auto& s : path.segments) path.length_m += s.length_m;
  path.found = true;
  return path;
}

std::vector<PathSample> samplePath(const PushProblem& pb, const PushPath& path) {
  std::vector<PathSample> out;
  double dist = 0.0;
  for (std::size_t i = 0; i < path.segments.size(); ++i) {
    const PathSegment& seg = path.segments[i];
    int ix, iy, k;
    pb.coords(seg.from, ix, iy, k);
    const int side = static_cast<int>(seg.side);
    const Primitive& prim = pb.lattice().primitive(k, side, seg.primitive);
    const Pose2 p0 = pb.pose(seg.from);
    const int n = static_cast<int>(prim.samples.size());
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d& q = prim.samples[j];
      PathSample s;
      s.object = {p0.x + q.x(), p0.y + q.y(), wrapAngle(q.z() - 0.5 * M_PI * side)};
      s.hand = handPose(s.object, pb.objectSize(), seg.side, pb.options().hand_depth_m);
      s.side = seg.side;
      s.distance_m = dist + seg.length_m * j / (n - 1);
      s.segment = static_cast<int>(i);
      out.push_back(s);
    }
    dist += seg.length_m;
  }
  return out;
}

void blockSegment(BlockedEdges& blocked, const PathSegment& seg) {
  blocked.insert(edgeKey(seg.from, static_cast<int>(seg.side), seg.primitive));
}

}  // namespace pgb
