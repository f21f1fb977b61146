#include "tasks/push_arm.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "push/push_model.h"

namespace pgb {

const OptionTable<PushArmOptions>& PushArmOptions::fields() {
  using O = PushArmOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"tool_offset_m", &O::tool_offset_m, "m", 0, inf, false, false,
       "tool frame (between the finger pads) behind the fingertips along the approach"},
      {"tilt_rad", &O::tilt_rad, "rad", 0, M_PI / 2, false, true,
       "approach pitched down from the horizontal push direction (0 = level)"},
      {"tilt_alternatives_rad", &O::tilt_alternatives_rad, "rad", 0, M_PI / 2, false, true,
       "further tilts tried, in order, where the arm cannot reach the hand pose at tilt_rad"},
      {"sample_spacing_m", &O::sample_spacing_m, "m", 0, inf, true, false,
       "arc length between IK samples along the object's path"},
      {"max_joint_step_rad", &O::max_joint_step_rad, "rad", 0, inf, true, false,
       "largest joint change between consecutive arm configurations"},
      {"max_replans", &O::max_replans, "", 0, inf, false, false,
       "re-plans after removing an edge before giving up"},
      {"block_radius_cells", &O::block_radius_cells, "cells", 0, inf, false, false,
       "an unreachable edge start also removes that side within this many cells"},
      {"first_attempts", &O::first_attempts, "", 1, inf, false, false,
       "IK restarts for the first sample of a path"},
  };
  return table;
}

void PushArmOptions::validate() const {
  validateFields(*this, fields(), "push_arm");
  if (threads < 1)
    throw InputError("push_arm.threads: expected an integer >= 1, got " + std::to_string(threads));
}

Iso3 pushToolPoseAt(const Vec3& contact, const Vec3& d, const PushArmOptions& o) {
  const Vec3 up = Vec3::UnitZ();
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
// World push direction and fingertip contact point for an object pose and side.
void pushGeometry(const PushProblem& pb, const Pose2& object, PushSide side, Vec3& d,
                  Vec3& contact) {
  const Vec3& size = pb.objectSize();
  const Eigen::Vector2d local = pushDirection(side);
  const double c = std::cos(object.theta), sn = std::sin(object.theta);
  d = Vec3(c * local.x() - sn * local.y(), sn * local.x() + c * local.y(), 0.0);
  const double depth = 0.5 * std::abs(local.x() * size.x() + local.y() * size.y());
  contact = Vec3(object.x, object.y, pb.support().top_z + 0.5 * size.z()) - depth * d;
}
}  // namespace

Iso3 pushToolPose(const PushProblem& pb, const PathSample& s, const PushArmOptions& o) {
  Vec3 d, contact;
  pushGeometry(pb, s.object, s.side, d, contact);
  return pushToolPoseAt(contact, d, o);
}

namespace {

// Samples of the path about every `spacing` metres of object travel, ends included.
std::vector<PathSample> thin(const std::vector<PathSample>& all, double spacing) {
  std::vector<PathSample> out;
  for (const PathSample& s : all)
    if (out.empty() || s.distance_m - out.back().distance_m >= spacing ||
        s.segment != out.back().segment)
      out.push_back(s);
  if (!all.empty() && out.back().distance_m != all.back().distance_m) out.push_back(all.back());
  return out;
}

}  // namespace

PushFollow followPushPath(const TaskContext& ctx, const PushProblem& pb, const PushPath& path,
                          const PushArmOptions& options, Rng& rng) {
  PushFollow f;
  std::vector<KinematicsData> data;
  for (const auto& arm : ctx.pushArms()) data.emplace_back(arm.model);
  IkOptions step_ik = ctx.options().ik;
  step_ik.restarts = 0;
  step_ik.free_axis = Vec3::UnitZ();  // the fingertips push; roll about the approach is free
  std::vector<double> tilts{options.tilt_rad};
  tilts.insert(tilts.end(), options.tilt_alternatives_rad.begin(),
               options.tilt_alternatives_rad.end());
  f.samples = thin(samplePath(pb, path), options.sample_spacing_m);
  int current = -1;  // the arm pushing now
  VecX q;
  for (size_t i = 0; i < f.samples.size(); ++i) {
    // Within a segment the same arm follows continuously; where a segment starts (where
    // the pushed side may change) any arm may take over.
    const bool new_segment = i == 0 || f.samples[i - 1].segment != f.samples[i].segment;
    std::vector<int> arms;
    if (current >= 0) arms.push_back(current);
    if (new_segment)
      for (int a = 0; a < static_cast<int>(ctx.pushArms().size()); ++a)
        if (a != current) arms.push_back(a);
    bool ok = false;
    int n_ik = 0, n_jump = 0, n_coll = 0;
    for (size_t ai = 0; ai < arms.size() && !ok; ++ai) {
      const int a = arms[ai];
      const TaskContext::PushArm& arm = ctx.pushArms()[static_cast<size_t>(a)];
      const bool continuing = a == current;
      const VecX seed = continuing ? q : arm.home;
      for (size_t ti = 0; ti < tilts.size() && !ok; ++ti) {
        PushArmOptions at_tilt = options;
        at_tilt.tilt_rad = tilts[ti];
        const Iso3 target = pushToolPose(pb, f.samples[i], at_tilt);
        const int attempts = continuing ? 3 : options.first_attempts;
        for (int k = 0; k < attempts && !ok; ++k) {
          const IkResult r =
              solveIk(arm.model, data[static_cast<size_t>(a)], arm.model.tipLink(),
                      Iso3::Identity(), target, k == 0 ? seed : VecX(), step_ik, rng);
          if (!r.success) {
            ++n_ik;
            continue;
          }
          if (continuing && (r.q - q).cwiseAbs().maxCoeff() > options.max_joint_step_rad) {
            ++n_jump;
            continue;
          }
          if (arm.checker->check(r.q, data[static_cast<size_t>(a)]).collision) {
            ++n_coll;
            continue;
          }
          q = r.q;
          current = a;
          ok = true;
        }
      }
    }
    if (!ok) {
      const PathSample& s = f.samples[i];
      f.failed_segment = s.segment;
      f.failed_at_start = new_segment;
      f.why = "no arm can follow the push at (" + std::to_string(s.object.x) + ", " +
              std::to_string(s.object.y) + ", " + std::to_string(s.object.theta) + ") pushing " +
              toString(s.side) + " (IK failed " + std::to_string(n_ik) + ", joint jump " +
              std::to_string(n_jump) + ", collision " + std::to_string(n_coll) + ")";
      return f;
    }
    f.arm.push_back(q);
    f.arm_index.push_back(current);
  }
  f.ok = true;
  return f;
}

void blockFailedPush(const PushProblem& pb, const PushPath& path, const PushFollow& follow,
                     const PushArmOptions& options, BlockedEdges& blocked) {
  if (follow.ok || path.segments.empty()) return;
  // The hand pose at the start of an edge depends only on the state and the side: when
  // the arm fails there, every primitive of that side from that state goes; a failure
  // further along removes just the edge being followed.
  const PathSegment& seg = path.segments[static_cast<size_t>(
      std::min<int>(follow.failed_segment, static_cast<int>(path.segments.size()) - 1))];
  if (!follow.failed_at_start) {
    blockSegment(blocked, seg);
    return;
  }
  int ix, iy, k;
  pb.coords(seg.from, ix, iy, k);
  const int r = options.block_radius_cells;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      if (ix + dx < 0 || iy + dy < 0 || ix + dx >= pb.states().nx || iy + dy >= pb.states().ny)
        continue;
      const StateId near = pb.state(ix + dx, iy + dy, k);
      for (int p = 0; p < kNumPrimitives; ++p)
        blocked.insert(edgeKey(near, static_cast<int>(seg.side), static_cast<PrimitiveKind>(p)));
    }
}

PushArmResult planPushArm(const TaskContext& ctx, const PushProblem& pb, const CostToCome& ctc,
                          StateId goal, const PushArmOptions& options, Rng& rng) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PushArmResult res;
  res.cost_to_come = ctc;
  BlockedEdges blocked;
  std::string last_failure;
  for (;;) {
    res.path = extractPath(pb, res.cost_to_come, goal);
    if (!res.path.found) {
      res.message = res.replans == 0
                        ? "the grasp pose is not reachable by pushing"
                        : "no push path left that the arm can follow; last: " + last_failure;
      break;
    }
    PushFollow follow = followPushPath(ctx, pb, res.path, options, rng);
    res.samples = std::move(follow.samples);
    res.arm = std::move(follow.arm);
    res.arm_index = std::move(follow.arm_index);
    if (follow.ok) {
      res.feasible = true;
      break;
    }
    last_failure = follow.why;
    if (res.replans >= options.max_replans || res.path.segments.empty()) {
      res.message = follow.why + "; gave up after " + std::to_string(res.replans) + " re-plans";
      break;
    }
    blockFailedPush(pb, res.path, follow, options, blocked);
    res.cost_to_come = computeCostToCome(pb, blocked);
    ++res.replans;
  }
  res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

namespace {

// Tool reach over contact cells x push directions: bit k of cell c = reachable.
struct ReachMap {
  double x0 = 0, y0 = 0, res = 0.05;
  int nx = 0, ny = 0;
  std::vector<double> angles;       // push direction angles, rad
  std::vector<std::uint64_t> bits;  // per cell
};

ReachMap buildReachMap(const TaskContext& ctx, const PushProblem& pb, const PushArmOptions& o,
                       double res, const std::string& key) {
  ReachMap m;
  const SupportSpec& sup = pb.support();
  const double pad = 0.5 * pb.objectSize().head<2>().norm();
  m.res = res;
  m.x0 = sup.min.x() - pad;
  m.y0 = sup.min.y() - pad;
  m.nx = static_cast<int>(std::ceil((sup.max.x() - sup.min.x() + 2 * pad) / res)) + 1;
  m.ny = static_cast<int>(std::ceil((sup.max.y() - sup.min.y() + 2 * pad) / res)) + 1;
  const int K = pb.numHeadings();
  for (int k = 0; k < K; ++k) m.angles.push_back(pb.lattice().angle(k));
  m.bits.assign(static_cast<size_t>(m.nx * m.ny), 0u);
  IkOptions ik = ctx.options().ik;
  ik.free_axis = Vec3::UnitZ();
  ik.restarts = 4;
  const double z = sup.top_z + 0.5 * pb.objectSize().z();
  std::vector<double> tilts{o.tilt_rad};
  tilts.insert(tilts.end(), o.tilt_alternatives_rad.begin(), o.tilt_alternatives_rad.end());
  // Heading k's cells, reached by any arm at any tilt. Its own generator, seeded by what the
  // map depends on (restrictToArmReach) and by k, not by the scene: the map is shared by
  // every scene of the same key, whichever of them (in whatever order or shard, and wherever
  // the files are) builds it, and does not depend on how the headings are spread over threads.
  const auto build_heading = [&](int k) {
    std::vector<std::uint8_t> reached(m.bits.size(), 0);
    Rng rng(deriveSeed(1, "reach/" + key + "/" + std::to_string(k)));
    const double ang = m.angles[static_cast<size_t>(k)];
    const Vec3 d(std::cos(ang), std::sin(ang), 0.0);
    for (const TaskContext::PushArm& arm : ctx.pushArms()) {
      KinematicsData data(arm.model);
      // IK's restarts are not spent on targets beyond the arm's reach (armReachBound).
      forwardKinematics(arm.model, data, arm.home);
      const Vec3 base = data.origins_world[0];
      const double reach = armReachBound(arm.model, arm.home);
      for (double tilt : tilts) {
        PushArmOptions at_tilt = o;
        at_tilt.tilt_rad = tilt;
        VecX q = arm.home;
        for (int iy = 0; iy < m.ny; ++iy)
          for (int j = 0; j < m.nx; ++j) {
            const int ix = iy % 2 ? m.nx - 1 - j : j;  // serpentine: each seed is a neighbour
            std::uint8_t& cell = reached[static_cast<size_t>(iy * m.nx + ix)];
            if (cell) continue;
            const Iso3 T = pushToolPoseAt(Vec3(m.x0 + ix * res, m.y0 + iy * res, z), d, at_tilt);
            if ((T.translation() - base).norm() > reach + 1e-6) continue;
            const IkResult r =
                solveIk(arm.model, data, arm.model.tipLink(), Iso3::Identity(), T, q, ik, rng);
            if (!r.success) continue;
            q = r.q;
            cell = 1;
          }
      }
    }
    return reached;
  };
  std::vector<std::vector<std::uint8_t>> per_heading(static_cast<size_t>(K));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (int k = next++; k < K; k = next++) {
      try {
        per_heading[static_cast<size_t>(k)] = build_heading(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < std::min(o.threads, K); ++t) helpers.emplace_back(worker);
  worker();
  for (std::thread& t : helpers) t.join();
  if (failure) std::rethrow_exception(failure);
  for (int k = 0; k < K; ++k)
    for (size_t c = 0; c < m.bits.size(); ++c)
      if (per_heading[static_cast<size_t>(k)][c]) m.bits[c] |= std::uint64_t{1} << k;
  // Erode by one cell: a contact position is trusted only when its four neighbours are
  // reachable too, since lookups round to the nearest cell and reach changes sharply at
  // the workspace boundary.
  std::vector<std::uint64_t> eroded(m.bits.size(), 0);
  for (int iy = 1; iy + 1 < m.ny; ++iy)
    for (int ix = 1; ix + 1 < m.nx; ++ix) {
      const auto at = [&](int x, int y) { return m.bits[static_cast<size_t>(y * m.nx + x)]; };
      eroded[static_cast<size_t>(iy * m.nx + ix)] =
          at(ix, iy) & at(ix - 1, iy) & at(ix + 1, iy) & at(ix, iy - 1) & at(ix, iy + 1);
    }
  m.bits = std::move(eroded);
  return m;
}

}  // namespace

namespace {

// Everything the reach map depends on but the URDF's location, which seeds the IK restarts,
// so that the map does not depend on where the files are (the cache key adds the path).
std::string reachMapKey(const TaskContext& ctx, const PushProblem& pb,
                        const PushArmOptions& options, double resolution_m) {
  std::ostringstream what;
  what.precision(17);
  what << std::filesystem::path(ctx.scene().robot.urdf).filename().string() << '|';
  for (const auto& arm : ctx.pushArms()) what << arm.tip_link << '|';
  what << ctx.model().basePose().matrix() << '|' << pb.support().top_z << '|'
       << pb.support().min.transpose() << pb.support().max.transpose() << '|'
       << pb.objectSize().transpose() << '|' << pb.numHeadings() << '|' << options.tilt_rad << '|';
  for (double t : options.tilt_alternatives_rad) what << t << ',';
  what << '|' << options.tool_offset_m << '|' << resolution_m;
  return what.str();
}

}  // namespace

std::vector<std::uint64_t> buildReachMapBits(const TaskContext& ctx, const PushProblem& pb,
                                             const PushArmOptions& options, double resolution_m) {
  options.validate();
  return buildReachMap(ctx, pb, options, resolution_m, reachMapKey(ctx, pb, options, resolution_m))
      .bits;
}

double armReachBound(const RobotModel& model, const VecX& q) {
  for (const auto& j : model.joints())
    if (j.type != JointInfo::Type::Revolute) return std::numeric_limits<double>::infinity();
  KinematicsData data(model);
  forwardKinematics(model, data, q);
  const auto& o = data.origins_world;
  double reach = 0.0;
  for (std::size_t i = 0; i + 1 < o.size(); ++i) reach += (o[i + 1] - o[i]).norm();
  return reach + (linkPose(model, data, model.tipLink()).translation() - o.back()).norm();
}

double restrictToArmReach(const TaskContext& ctx, PushProblem& pb, const PushArmOptions& options,
                          double resolution_m) {
  // The map depends on the robot, its base, the support height, the object and the
  // options, not on the obstacles: cache it for every scene that shares them.
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const ReachMap>> cache;
  const std::string what = reachMapKey(ctx, pb, options, resolution_m);
  const std::string key = ctx.scene().robot.urdf + '|' + what;
  std::shared_ptr<const ReachMap> map;
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it == cache.end())
      it = cache
               .emplace(key, std::make_shared<const ReachMap>(
                                 buildReachMap(ctx, pb, options, resolution_m, what)))
               .first;
    map = it->second;
  }
  const double obtain_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int K = pb.numHeadings();
  std::vector<std::uint8_t> mask(static_cast<size_t>(pb.numStates()), 0);
  for (int iy = 0; iy < pb.states().ny; ++iy)
    for (int ix = 0; ix < pb.states().nx; ++ix)
      for (int k = 0; k < K; ++k) {
        const StateId s = pb.state(ix, iy, k);
        const Pose2 o = pb.pose(s);
        std::uint8_t bits = 0;
        for (int side = 0; side < kNumPushSides; ++side) {
          Vec3 d, c;
          pushGeometry(pb, o, static_cast<PushSide>(side), d, c);
          // The lattice headings are symmetric under quarter turns (lattice.h), so side s
          // at heading k pushes along heading k + s K/4.
          const int best = (k + side * K / 4) % K;
          const int cx = static_cast<int>(std::lround((c.x() - map->x0) / map->res));
          const int cy = static_cast<int>(std::lround((c.y() - map->y0) / map->res));
          if (cx < 0 || cy < 0 || cx >= map->nx || cy >= map->ny) continue;
          if ((map->bits[static_cast<size_t>(cy * map->nx + cx)] >> best) & 1)
            bits |= std::uint8_t(1u << side);
        }
        mask[static_cast<size_t>(s)] = bits;
      }
  pb.setSideMask(std::move(mask));
  return obtain_s;
}

}  // namespace pgb
