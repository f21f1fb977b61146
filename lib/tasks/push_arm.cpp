#include "tasks/push_arm.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "push/push_model.h"
#include "tasks/arm_push_planner.h"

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
      {"ik_attempts", &O::ik_attempts, "", 1, inf, false, false,
       "IK problems per state, side, arm and tilt an action may start from"},
      {"reach_map_resolution_m", &O::reach_map_resolution_m, "m", 0, inf, true, false,
       "cell of the arms' reach map over contact positions (arm_aware_push)"},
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

PushArmResult planPushArm(const TaskContext& ctx, const PushProblem& pb, const CostToCome& ctc,
                          StateId goal, const PushArmOptions& options, std::uint64_t seed) {
  ArmPushPlanner planner(ctx, pb, ctc, options, seed);
  return planner.plan(goal);
}

namespace {

// Tool reach over contact cells x push directions: bit k of cell c = reachable.
struct ReachMap {
  double x0 = 0, y0 = 0, res = 0.05;
  int nx = 0, ny = 0;
  std::vector<double> angles;       // push direction angles, rad
  std::vector<std::uint64_t> bits;  // per cell
};

// The map's grid: contact positions over the support, padded by half the object's diagonal,
// and the lattice's headings as push directions; nothing reached yet.
ReachMap reachGrid(const PushProblem& pb, double res) {
  ReachMap m;
  const SupportSpec& sup = pb.support();
  const double pad = 0.5 * pb.objectSize().head<2>().norm();
  m.res = res;
  m.x0 = sup.min.x() - pad;
  m.y0 = sup.min.y() - pad;
  m.nx = static_cast<int>(std::ceil((sup.max.x() - sup.min.x() + 2 * pad) / res)) + 1;
  m.ny = static_cast<int>(std::ceil((sup.max.y() - sup.min.y() + 2 * pad) / res)) + 1;
  for (int k = 0; k < pb.numHeadings(); ++k) m.angles.push_back(pb.lattice().angle(k));
  m.bits.assign(static_cast<size_t>(m.nx * m.ny), 0u);
  return m;
}

// Heading k's cells, reached by any arm at any tilt. Its own generator, seeded by what the map
// depends on (restrictToArmReach) and by k, not by the scene: the map is shared by every scene
// of the same key, whichever of them (in whatever order or shard, and wherever the files are)
// builds it, and does not depend on how the headings are spread over threads.
std::vector<std::uint8_t> reachOfHeading(const TaskContext& ctx, const PushProblem& pb,
                                         const PushArmOptions& o, const ReachMap& m, int k,
                                         const std::string& key) {
  IkOptions ik = ctx.options().ik;
  ik.free_axis = Vec3::UnitZ();
  ik.restarts = 4;
  const double z = pb.support().top_z + 0.5 * pb.objectSize().z();
  std::vector<double> tilts{o.tilt_rad};
  tilts.insert(tilts.end(), o.tilt_alternatives_rad.begin(), o.tilt_alternatives_rad.end());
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
          const Iso3 T = pushToolPoseAt(Vec3(m.x0 + ix * m.res, m.y0 + iy * m.res, z), d, at_tilt);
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
}

// fn(k) for k in [0, n) on up to `threads` threads (this one included); the first exception is
// rethrown after every thread is joined.
void forEachOnThreads(int n, int threads, const std::function<void(int)>& fn) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (int k = next++; k < n; k = next++) {
      try {
        fn(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < std::min(threads, n); ++t) helpers.emplace_back(worker);
  worker();
  for (std::thread& t : helpers) t.join();
  if (failure) std::rethrow_exception(failure);
}

ReachMap buildReachMap(const TaskContext& ctx, const PushProblem& pb, const PushArmOptions& o,
                       double res, const std::string& key) {
  ReachMap m = reachGrid(pb, res);
  const int K = pb.numHeadings();
  std::vector<std::vector<std::uint8_t>> per_heading(static_cast<size_t>(K));
  forEachOnThreads(K, o.threads, [&](int k) {
    per_heading[static_cast<size_t>(k)] = reachOfHeading(ctx, pb, o, m, k, key);
  });
  for (int k = 0; k < K; ++k)
    for (size_t c = 0; c < m.bits.size(); ++c)
      if (per_heading[static_cast<size_t>(k)][c]) m.bits[c] |= std::uint64_t{1} << k;
  // Not eroded: a lookup rounds the contact to the nearest cell, so the map may call a pose
  // near the reach's boundary reachable that is not; the arm's exact follow-up of every push
  // (ArmPushPlanner) removes such actions and re-plans, while an eroded map would remove
  // pushes the arm can follow, with no check to bring them back.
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
  // One entry per key, built once (std::call_once) by whichever thread asks first while the
  // others asking for it wait; the mutex guards only the table, so maps of other keys (other
  // robots or supports) are built at the same time. A build that throws leaves the entry
  // unbuilt, and the next caller tries again.
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const ReachMap> map;
  };
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<Entry>> cache;
  const std::string what = reachMapKey(ctx, pb, options, resolution_m);
  const std::string key = ctx.scene().robot.urdf + '|' + what;
  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<Entry> entry;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<Entry>& slot = cache[key];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  std::call_once(entry->once, [&] {
    entry->map =
        std::make_shared<const ReachMap>(buildReachMap(ctx, pb, options, resolution_m, what));
  });
  const std::shared_ptr<const ReachMap> map = entry->map;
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
          const int best = pb.lattice().motionHeading(k, side);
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
