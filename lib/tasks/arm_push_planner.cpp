#include "tasks/arm_push_planner.h"

#include <chrono>
#include <limits>

namespace pgb {

namespace {

// The primitive's own samples along one action (both ends included), and which of them are
// kept as the action's samples: about every `spacing` metres of object travel, ends included.
std::vector<PathSample> actionSamples(const PushProblem& pb, const PathSegment& seg, double spacing,
                                      std::vector<std::uint8_t>& kept) {
  PushPath one;
  one.found = true;
  one.segments = {seg};
  one.length_m = seg.length_m;
  std::vector<PathSample> all = samplePath(pb, one);
  kept.assign(all.size(), 0);
  double last = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < all.size(); ++i)
    if (all[i].distance_m - last >= spacing || i + 1 == all.size()) {
      kept[i] = 1;
      last = all[i].distance_m;
    }
  return all;
}

std::string where(const PathSample& s) {
  return "(" + std::to_string(s.object.x) + ", " + std::to_string(s.object.y) + ", " +
         std::to_string(s.object.theta) + ") pushing " + toString(s.side);
}

}  // namespace

ArmPushPlanner::ArmPushPlanner(const TaskContext& ctx, const PushProblem& pb,
                               const CostToCome& unblocked, const PushArmOptions& options,
                               std::uint64_t seed)
    : ctx_(ctx), pb_(pb), unblocked_(unblocked), options_(options), seed_(seed) {
  options_.validate();
  tilts_.push_back(options_.tilt_rad);
  tilts_.insert(tilts_.end(), options_.tilt_alternatives_rad.begin(),
                options_.tilt_alternatives_rad.end());
  candidates_per_node_ =
      static_cast<int>(ctx_.pushArms().size() * tilts_.size()) * options_.ik_attempts;
  for (const auto& arm : ctx_.pushArms()) data_.emplace_back(arm.model);
  ik_ = ctx_.options().ik;
  ik_.restarts = 0;               // restarts are the candidates' own seeds
  ik_.free_axis = Vec3::UnitZ();  // the fingertips push; roll about the approach is free
}

Iso3 ArmPushPlanner::toolPose(const PathSample& s, int tilt) const {
  PushArmOptions at_tilt = options_;
  at_tilt.tilt_rad = tilts_[static_cast<size_t>(tilt)];
  return pushToolPose(pb_, s, at_tilt);
}

ArmPushPlanner::Candidate ArmPushPlanner::solveAt(StateId state, int side, int arm_index, int tilt,
                                                  const VecX& seed, Rng& rng) {
  Candidate c;
  c.arm = arm_index;
  c.tilt = tilt;
  const TaskContext::PushArm& arm = ctx_.pushArms()[static_cast<size_t>(arm_index)];
  KinematicsData& data = data_[static_cast<size_t>(arm_index)];
  PathSample s;
  s.object = pb_.pose(state);
  s.side = static_cast<PushSide>(side);
  const IkResult r = solveIk(arm.model, data, arm.model.tipLink(), Iso3::Identity(),
                             toolPose(s, tilt), seed, ik_, rng);
  if (r.success && !arm.checker->check(r.q, data).collision) {
    c.valid = true;
    c.q = r.q;
  }
  return c;
}

const ArmPushPlanner::Candidate& ArmPushPlanner::candidate(StateId state, int side, int n) {
  std::vector<Candidate>& list = nodes_[{state, side}];
  while (static_cast<int>(list.size()) <= n) {
    // Arm-major, then tilt, then attempt: the primary tilt of the first arm comes first.
    const int i = static_cast<int>(list.size());
    const int per_arm = static_cast<int>(tilts_.size()) * options_.ik_attempts;
    const int arm = i / per_arm, tilt = (i % per_arm) / options_.ik_attempts;
    const int attempt = i % options_.ik_attempts;
    Rng rng(deriveSeed(seed_, "push_ik/" + std::to_string(state) + "/" + std::to_string(side) +
                                  "/" + std::to_string(arm) + "/" + std::to_string(tilt) + "/" +
                                  std::to_string(attempt)));
    const VecX seed = attempt == 0 ? ctx_.pushArms()[static_cast<size_t>(arm)].home : VecX();
    list.push_back(solveAt(state, side, arm, tilt, seed, rng));
  }
  return list[static_cast<size_t>(n)];
}

const std::vector<ArmPushPlanner::Candidate>& ArmPushPlanner::neighbourCandidates(StateId state,
                                                                                  int side) {
  const auto key = std::make_pair(state, side);
  auto it = neighbours_.find(key);
  if (it != neighbours_.end()) return it->second;
  std::vector<Candidate> out;
  int ix, iy, k;
  pb_.coords(state, ix, iy, k);
  Rng unused(0);  // seeded IK without restarts draws nothing
  constexpr int kOffsets[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const auto& d : kOffsets) {
    const int jx = ix + d[0], jy = iy + d[1];
    if (jx < 0 || jy < 0 || jx >= pb_.states().nx || jy >= pb_.states().ny) continue;
    const StateId near = pb_.state(jx, jy, k);
    for (int n = 0; n < candidates_per_node_; ++n) {
      const Candidate nc = candidate(near, side, n);  // a copy: the map may grow
      if (nc.valid) out.push_back(solveAt(state, side, nc.arm, nc.tilt, nc.q, unused));
    }
  }
  return neighbours_.emplace(key, std::move(out)).first->second;
}

bool ArmPushPlanner::track(int a, int tilt, const VecX& q0, const std::vector<PathSample>& samples,
                           const std::vector<std::uint8_t>& kept, std::vector<VecX>& out,
                           std::string* why) {
  const TaskContext::PushArm& arm = ctx_.pushArms()[static_cast<size_t>(a)];
  KinematicsData& data = data_[static_cast<size_t>(a)];
  Rng unused(0);  // no restarts: nothing is drawn
  out.clear();
  VecX q = q0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const PathSample& s = samples[i];
    const IkResult r = solveIk(arm.model, data, arm.model.tipLink(), Iso3::Identity(),
                               toolPose(s, tilt), q, ik_, unused);
    const char* failure = nullptr;
    if (!r.success)
      failure = "IK failed";
    else if ((r.q - q).cwiseAbs().maxCoeff() > options_.max_joint_step_rad)
      failure = "joint jump";
    else if (arm.checker->check(r.q, data).collision)
      failure = "collision";
    if (failure) {
      if (why) *why = std::string(failure) + " at " + where(s);
      return false;
    }
    q = r.q;
    if (kept[i]) out.push_back(q);
  }
  return true;
}

const ActionVerdict& ArmPushPlanner::action(const PathSegment& seg) {
  const int side = static_cast<int>(seg.side);
  const std::int64_t key = edgeKey(seg.from, side, seg.primitive);
  auto it = actions_.find(key);
  if (it != actions_.end()) return it->second;
  ActionVerdict v;
  v.segment = seg;
  v.dense = actionSamples(pb_, seg, options_.sample_spacing_m, v.kept);
  const std::vector<PathSample>& dense = v.dense;
  const std::vector<std::uint8_t>& kept = v.kept;
  for (size_t i = 0; i < dense.size(); ++i)
    if (kept[i]) v.samples.push_back(dense[i]);
  int valid = 0;
  std::string last;
  const auto attempt = [&](const Candidate& c) {
    if (!c.valid) return;
    ++valid;
    std::vector<VecX> q;
    if (track(c.arm, c.tilt, c.q, dense, kept, q, &last)) {
      v.ok = true;
      v.arm = c.arm;
      v.tilt = c.tilt;
      v.q = std::move(q);
    }
  };
  for (int n = 0; n < candidates_per_node_ && !v.ok; ++n) attempt(candidate(seg.from, side, n));
  // Then from the neighbouring states' solutions, continued to this one.
  if (!v.ok)
    for (const Candidate& c : neighbourCandidates(seg.from, side))
      if (!v.ok) attempt(c);
  // Then backwards, from the solutions at the action's end (where the forward tracks may have
  // run into a joint limit or a collision that the way back avoids).
  if (!v.ok && valid > 0) {
    const std::vector<PathSample> back(dense.rbegin(), dense.rend());
    const std::vector<std::uint8_t> back_kept(kept.rbegin(), kept.rend());
    for (int n = 0; n < candidates_per_node_ && !v.ok; ++n) {
      const Candidate c = candidate(seg.to, side, n);
      std::vector<VecX> q;
      if (c.valid && track(c.arm, c.tilt, c.q, back, back_kept, q, nullptr)) {
        v.ok = true;
        v.arm = c.arm;
        v.tilt = c.tilt;
        v.q.assign(q.rbegin(), q.rend());
      }
    }
  }
  if (!v.ok) {
    v.start_unreachable = valid == 0;
    v.why = "no arm can follow the push from " + where(v.samples.front()) +
            (valid == 0 ? ": no collision-free IK solution at its start"
                        : ": " + std::to_string(valid) + " start configurations, last: " + last);
  }
  return actions_.emplace(key, std::move(v)).first->second;
}

PushArmResult ArmPushPlanner::follow(const PushPath& path) {
  PushArmResult res;
  res.path = path;
  double dist = 0.0;
  int arm = -1, tilt = -1;
  VecX q;
  for (size_t i = 0; i < path.segments.size(); ++i) {
    const ActionVerdict& v = action(path.segments[i]);
    // Continue from where the hand is when the same arm pushes on at the same tilt and can;
    // otherwise the hand is placed afresh on the action's own arm path.
    std::vector<VecX> chain;
    int use_arm = v.arm, use_tilt = v.tilt;
    if (arm >= 0 && !track(arm, tilt, q, v.dense, v.kept, chain, nullptr)) chain.clear();
    if (!chain.empty()) {
      use_arm = arm, use_tilt = tilt;
    } else {
      chain = v.q;
      ++res.placements;
      if (i > 0 && path.segments[i].side == path.segments[i - 1].side) ++res.same_side_placements;
    }
    for (size_t j = 0; j < v.samples.size(); ++j) {
      PathSample s = v.samples[j];
      s.segment = static_cast<int>(i);
      s.distance_m += dist;
      res.samples.push_back(s);
      res.arm.push_back(chain[j]);
      res.arm_index.push_back(use_arm);
    }
    dist += path.segments[i].length_m;
    arm = use_arm, tilt = use_tilt;
    q = chain.back();
  }
  res.feasible = true;
  return res;
}

std::vector<PushArmResult> ArmPushPlanner::plan(const std::vector<StateId>& goals, bool keep) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<PushArmResult> out(goals.size());
  std::vector<std::string> last(goals.size());
  std::vector<int> replans(goals.size(), 0);
  // Removals kept by earlier calls are the base; this call's own are added to a copy unless
  // kept. Every round asks for every goal's path in the same search, so that the paths
  // returned depend only on the base and the goals.
  BlockedEdges removed = removed_;
  CostToCome local;
  const CostToCome* ctc = &costToCome();
  for (;;) {
    bool failed = false;
    for (size_t i = 0; i < goals.size(); ++i) {
      PushArmResult& r = out[i];
      const PushPath path = extractPath(pb_, *ctc, goals[i]);
      if (!path.found) {
        r = PushArmResult();
        r.message = !unblocked_.reached(goals[i])
                        ? "the grasp pose is not reachable by pushing"
                        : "no push path left that the arm can follow; last: " + last[i];
        continue;
      }
      bool followed = true;
      for (const PathSegment& seg : path.segments) {
        const ActionVerdict& v = action(seg);
        if (v.ok) continue;
        followed = false;
        last[i] = v.why;
        // An action whose start the arm cannot reach takes the side's other primitives
        // from that state with it: they start at the same hand pose.
        if (v.start_unreachable)
          for (int p = 0; p < kNumPrimitives; ++p)
            removed.insert(
                edgeKey(seg.from, static_cast<int>(seg.side), static_cast<PrimitiveKind>(p)));
        else
          blockSegment(removed, seg);
        break;
      }
      if (!followed) {
        failed = true;
        ++replans[i];
        continue;
      }
      r = follow(path);
    }
    if (!failed) break;
    local = computeCostToCome(pb_, removed);
    ctc = &local;
    ++searches_;
  }
  if (keep && ctc == &local) {
    removed_ = std::move(removed);
    blocked_ctc_ = std::move(local);
    searched_ = true;
  }
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].replans = replans[i];
    out[i].time_s = t / static_cast<double>(out.size());
  }
  return out;
}

PushArmResult ArmPushPlanner::plan(StateId goal, bool keep) {
  return plan(std::vector<StateId>{goal}, keep).front();
}

}  // namespace pgb
