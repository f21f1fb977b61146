#include "tasks/push_arm.h"

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "push/push_model.h"

namespace pgb {

void PushArmOptions::validate() const {
  const auto fail = [](const std::string& f, const std::string& rule, double v) {
    throw InputError("push_arm." + f + ": expected " + rule + ", got " + std::to_string(v));
  };
  if (!(tool_offset_m >= 0)) fail("tool_offset_m", "a number >= 0", tool_offset_m);
  if (!(tilt_rad >= 0 && tilt_rad < M_PI / 2)) fail("tilt_rad", "a number in [0, pi/2)", tilt_rad);
  if (!(sample_spacing_m > 0)) fail("sample_spacing_m", "a number > 0", sample_spacing_m);
  if (!(max_joint_step_rad > 0)) fail("max_joint_step_rad", "a number > 0", max_joint_step_rad);
  if (max_replans < 0) fail("max_replans", "an integer >= 0", max_replans);
  if (first_attempts < 1) fail("first_attempts", "an integer >= 1", first_attempts);
}

Iso3 pushToolPose(const PushProblem& pb, const PathSample& s, const PushArmOptions& o) {
  const Vec3& size = pb.objectSize();
  const Eigen::Vector2d local = pushDirection(s.side);
  const double c = std::cos(s.object.theta), sn = std::sin(s.object.theta);
  const Vec3 d(c * local.x() - sn * local.y(), sn * local.x() + c * local.y(), 0.0);
  // The pushed face is the one opposite to the motion; its centre at mid height.
  const double depth = 0.5 * std::abs(local.x() * size.x() + local.y() * size.y());
  const Vec3 up = Vec3::UnitZ();
  const Vec3 contact = Vec3(s.object.x, s.object.y, pb.support().top_z + 0.5 * size.z()) - depth * d;
  const Vec3 approach = std::cos(o.tilt_rad) * d - std::sin(o.tilt_rad) * up;
  const Vec3 across = up.cross(d).normalized();
  Iso3 T = Iso3::Identity();
  T.linear().col(0) = across;
  T.linear().col(1) = approach.cross(across);
  T.linear().col(2) = approach;
  T.translation() = contact - o.tool_offset_m * approach;
  return T;
}

namespace {

// Samples of the path about every `spacing` metres of object travel, ends included.
std::vector<PathSample> thin(const std::vector<PathSample>& all, double spacing) {
  std::vector<PathSample> out;
  for (const PathSample& s : all)
    if (out.empty() || s.distance_m - out.back().distance_m >= spacing || s.segment != out.back().segment)
      out.push_back(s);
  if (!all.empty() && out.back().distance_m != all.back().distance_m) out.push_back(all.back());
  return out;
}

}  // namespace

PushArmResult planPushArm(const TaskContext& ctx, const PushProblem& pb, const CostToCome& ctc,
                          StateId goal, const PushArmOptions& options, Rng& rng) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PushArmResult res;
  res.cost_to_come = ctc;
  BlockedEdges blocked;
  KinematicsData data(ctx.model());
  const VecX home = ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(ctx.model().dof());
  IkOptions step_ik = ctx.options().ik;
  step_ik.restarts = 0;
  step_ik.free_axis = Vec3::UnitZ();  // the fingertips push; roll about the approach is free
  for (;;) {
    res.path = extractPath(pb, res.cost_to_come, goal);
    if (!res.path.found) {
      res.message = res.replans == 0 ? "the grasp pose is not reachable by pushing"
                                     : "no push path left that the arm can follow";
      break;
    }
    res.samples = thin(samplePath(pb, res.path), options.sample_spacing_m);
    res.arm.clear();
    int failed_segment = -1;
    bool failed_at_start = false;
    std::string why;
    VecX q = home;
    for (size_t i = 0; i < res.samples.size(); ++i) {
      const Iso3 target = pushToolPose(pb, res.samples[i], options);
      bool ok = false;
      int n_ik = 0, n_jump = 0, n_coll = 0;
      const int attempts = i == 0 ? options.first_attempts : 2;
      for (int a = 0; a < attempts && !ok; ++a) {
        const IkResult r = solveIk(ctx.model(), data, ctx.tipLink(), Iso3::Identity(), target,
                                   a == 0 ? q : VecX(), step_ik, rng);
        if (!r.success) {
          ++n_ik;
          continue;
        }
        if (i > 0 && (r.q - q).cwiseAbs().maxCoeff() > options.max_joint_step_rad) {
          ++n_jump;
          continue;
        }
        if (ctx.pushChecker().check(r.q, data).collision) {
          ++n_coll;
          continue;
        }
        q = r.q;
        ok = true;
      }
      if (!ok) {
        failed_segment = res.samples[i].segment;
        failed_at_start = i == 0 || res.samples[i - 1].segment != failed_segment;
        why = "the arm cannot follow the push at (" + std::to_string(res.samples[i].object.x) + ", " +
              std::to_string(res.samples[i].object.y) + ", " + std::to_string(res.samples[i].object.theta) +
              ") pushing " + toString(res.samples[i].side) + " (IK failed " + std::to_string(n_ik) +
              ", joint jump " + std::to_string(n_jump) + ", collision " + std::to_string(n_coll) + ")";
        break;
      }
      res.arm.push_back(q);
    }
    if (failed_segment < 0) {
      res.feasible = true;
      break;
    }
    if (res.replans >= options.max_replans || res.path.segments.empty()) {
      res.message = why + "; gave up after " + std::to_string(res.replans) + " re-plans";
      break;
    }
    // The hand pose at the start of an edge depends only on the state and the side: when
    // the arm fails there, every primitive of that side from that state goes; a failure
    // further along removes just the edge being followed.
    const PathSegment& seg = res.path.segments[static_cast<size_t>(
        std::min<int>(failed_segment, static_cast<int>(res.path.segments.size()) - 1))];
    if (failed_at_start) {
      for (int p = 0; p < kNumPrimitives; ++p)
        blocked.insert(edgeKey(seg.from, static_cast<int>(seg.side), static_cast<PrimitiveKind>(p)));
    } else {
      blockSegment(blocked, seg);
    }
    res.cost_to_come = computeCostToCome(pb, blocked);
    ++res.replans;
  }
  res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace pgb
