#include "tasks/seeds.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "scene/yaml_reader.h"

namespace pgb {

namespace {
constexpr double kSeedPoseToleranceM = 1e-3;
constexpr double kSeedPoseToleranceRad = 1e-2;
}  // namespace

std::optional<Seed> sampleSeed(const TaskContext& ctx, Rng& rng, const VecX& ik_seed,
                               KinematicsData& data, int draws) {
  for (int draw = 0; draw < draws; ++draw) {
    const SurfacePoint p = sampleSurface(ctx.scene(), rng);
    const Iso3 pose = surfacePose(ctx.scene(), p);
    const GoalSolution g = ctx.solveGrasp(pose, ik_seed, rng, data, 4);
    if (!g.collision_free) continue;
    Seed s;
    s.point = p;
    s.object = planarOf(pose);
    s.start = g.q;
    return s;
  }
  return std::nullopt;
}

SeedSet sampleSeeds(const TaskContext& ctx, int count, std::uint64_t rng_seed) {
  if (!ctx.goal().collision_free)
    throw std::runtime_error("scene " + ctx.scene().name +
                             ": goal unreachable: " + ctx.goal().message);
  SeedSet set;
  set.scene = ctx.scene().name;
  set.rng_seed = rng_seed;
  set.goal = ctx.goal().q;
  Rng rng(deriveSeed(rng_seed, "seeds/" + ctx.scene().name));
  KinematicsData data(ctx.model());
  const VecX home =
      ctx.scene().robot.home ? *ctx.scene().robot.home : VecX::Zero(ctx.model().dof());
  for (int draw = 0; draw < 100 * count && static_cast<int>(set.seeds.size()) < count; ++draw) {
    const SurfacePoint p = sampleSurface(ctx.scene(), rng);
    const Iso3 pose = surfacePose(ctx.scene(), p);
    const GoalSolution g = ctx.solveGrasp(pose, home, rng, data, 4);
    if (!g.collision_free) {
      ++set.rejected;
      continue;
    }
    Seed s;
    s.id = static_cast<int>(set.seeds.size());
    s.point = p;
    s.object = planarOf(pose);
    s.start = g.q;
    set.seeds.push_back(s);
  }
  if (static_cast<int>(set.seeds.size()) < count)
    throw std::runtime_error("scene " + ctx.scene().name + ": only " +
                             std::to_string(set.seeds.size()) + " of " + std::to_string(count) +
                             " collision-free starts found on the constraint surface");
  return set;
}

MatX straightLine(const VecX& a, const VecX& b, int n) {
  MatX xi(n, a.size());
  for (int t = 0; t < n; ++t) {
    const double s = static_cast<double>(t) / (n - 1);
    xi.row(t) = ((1 - s) * a + s * b).transpose();
  }
  return xi;
}

namespace {
YAML::Node vec(const VecX& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < v.size(); ++i) n.push_back(v[i]);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}
}  // namespace

void writeSeeds(const SeedSet& set, const std::string& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  YAML::Node root;
  root["scene"] = set.scene;
  root["rng_seed"] = set.rng_seed;
  root["rejected"] = set.rejected;
  root["goal"] = vec(set.goal);
  for (const Seed& s : set.seeds) {
    YAML::Node n;
    n["id"] = s.id;
    n["surface"] = s.point.surface;
    n["free"] = vec(s.point.free);
    YAML::Node o(YAML::NodeType::Map);
    o["x"] = s.object.x;
    o["y"] = s.object.y;
    o["theta"] = s.object.theta;
    o.SetStyle(YAML::EmitterStyle::Flow);
    n["object"] = o;
    n["start"] = vec(s.start);
    root["seeds"].push_back(n);
  }
  out << YAML::Comment("Seed trajectories of scene " + set.scene +
                       ": straight lines from `start` to `goal` (rad). Written by "
                       "`pregrasp-bench seeds`.")
      << YAML::Newline << root;
  std::ofstream f(path);
  if (!f) throw InputError(SourceLocation{path, 0, 0, ""}, "cannot write the seed file");
  f << out.c_str() << "\n";
}

namespace {

constexpr double kBoundTolerance = 1e-9;  // of a free coordinate, m or rad
constexpr double kPoseTolerance = 1e-6;   // of the object's pose at a seed's point

// Whether `point` is within its piece's bounds and puts the object at `object`.
bool onPiece(const Scene& scene, const SurfacePoint& point, const Pose2& object) {
  if (point.surface < 0 || point.surface >= static_cast<int>(scene.constraint.size())) return false;
  const ConstraintSurface& c = scene.constraint[static_cast<size_t>(point.surface)];
  for (int k = 0; k < 3; ++k)
    if (!(point.free[k] >= c.free_min[k] - kBoundTolerance &&
          point.free[k] <= c.free_max[k] + kBoundTolerance))
      return false;
  const Pose2 at = planarOf(surfacePose(scene, point));
  const double dtheta = std::remainder(object.theta - at.theta, 2 * M_PI);
  return std::abs(object.x - at.x) <= kPoseTolerance &&
         std::abs(object.y - at.y) <= kPoseTolerance && std::abs(dtheta) <= kPoseTolerance;
}

}  // namespace

SeedSet loadSeeds(const std::string& path, const TaskContext& ctx) {
  const YamlNode root = YamlNode::load(path);
  if (!root.isMap()) root.fail("a seed file (a map of scene, goal, seeds, ...)");
  root.checkKeys({"scene", "rng_seed", "rejected", "goal", "seeds"});
  SeedSet set;
  const YamlNode scene = root.get("scene", "the scene name");
  set.scene = scene.string();
  if (set.scene != ctx.scene().name) scene.fail("'" + ctx.scene().name + "' (the scene's name)");
  if (auto r = root.find("rng_seed")) set.rng_seed = r->unsignedInteger();
  if (auto r = root.find("rejected")) {
    set.rejected = r->integer();
    if (set.rejected < 0) r->fail("an integer >= 0");
  }
  const auto dof = static_cast<size_t>(ctx.model().dof());
  KinematicsData data(ctx.model());
  const auto config = [&](const YamlNode& n) {
    const std::vector<double> v = n.numbers(dof);
    VecX q = Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(dof));
    if (!ctx.model().withinLimits(q, 1e-9)) n.fail("a configuration within the joint limits");
    return q;
  };
  set.goal = config(root.get("goal", std::to_string(dof) + " joint values"));
  const YamlNode seeds = root.get("seeds", "a list of seeds");
  if (!seeds.isSequence()) seeds.fail("a list of seeds");
  const std::vector<ConstraintSurface>& surfaces = ctx.scene().constraint;
  for (const YamlNode& n : seeds.items()) {
    if (!n.isMap()) n.fail("a seed {id, surface, free, object, start}");
    n.checkKeys({"id", "surface", "free", "object", "start"});
    Seed s;
    const YamlNode id = n.get("id", "an integer");
    s.id = id.integer();
    const int position = static_cast<int>(set.seeds.size());
    if (s.id != position) {
      id.fail(std::to_string(position) + " (seeds are numbered from 0 in file order)");
    }
    const YamlNode surf = n.get("surface", "a constraint surface index");
    s.point.surface = surf.integer();
    const YamlNode free = n.get("free", "a list of 3 numbers");
    const std::vector<double> fr = free.numbers(3);
    s.point.free = Vec3(fr[0], fr[1], fr[2]);
    const YamlNode o = n.get("object", "a map {x, y, theta}");
    if (!o.isMap()) o.fail("a map {x, y, theta}");
    o.checkKeys({"x", "y", "theta"});
    s.object = Pose2{o.getNumber("x"), o.getNumber("y"), o.getNumber("theta")};
    // A seed names a piece of the surface it was sampled on. Where this surface's pieces
    // differ (a reachable surface, whose pieces hold the graspable ones; a computed surface
    // whose gaps have closed since), the seed goes on the piece that holds its object pose:
    // pieces of a side share its frame, so its free coordinate is unchanged.
    if (!onPiece(ctx.scene(), s.point, s.object))
      for (size_t p = 0; p < surfaces.size(); ++p) {
        const SurfacePoint moved{static_cast<int>(p), s.point.free};
        if (onPiece(ctx.scene(), moved, s.object)) {
          s.point = moved;
          break;
        }
      }
    if (s.point.surface < 0 || s.point.surface >= static_cast<int>(surfaces.size()))
      surf.fail("an index of the scene's constraint surfaces (0.." +
                std::to_string(surfaces.size() - 1) + ")");
    const ConstraintSurface& c = surfaces[static_cast<size_t>(s.point.surface)];
    for (int k = 0; k < 3; ++k) {
      if (!(s.point.free[k] >= c.free_min[k] - kBoundTolerance &&
            s.point.free[k] <= c.free_max[k] + kBoundTolerance)) {
        free.fail("free coordinates (x, y, yaw) within the bounds of surface " +
                  std::to_string(s.point.surface) + ", " +
                  formatNumbers({c.free_min.x(), c.free_min.y(), c.free_min.z()}) + " to " +
                  formatNumbers({c.free_max.x(), c.free_max.y(), c.free_max.z()}));
      }
    }
    // The object's pose follows from the surface point; a mismatch means a hand-edited or
    // stale file (the seeds were sampled for another version of the scene).
    if (!onPiece(ctx.scene(), s.point, s.object)) {
      const Pose2 at = planarOf(surfacePose(ctx.scene(), s.point));
      o.fail("the object's pose at the seed's surface point, {x: " + formatNumber(at.x) + ", y: " +
             formatNumber(at.y) + ", theta: " + formatNumber(at.theta) + "} (within 1e-6)");
    }
    const YamlNode start = n.get("start", std::to_string(dof) + " joint values");
    s.start = config(start);
    // The start holds the object at that pose (to the tolerances the seeds are sampled to,
    // with room): a start edited apart from its object would seed a run from another pose.
    const Iso3 want = surfacePose(ctx.scene(), s.point);
    const Iso3 held = ctx.objectPose(s.start, data);
    const double pos = (held.translation() - want.translation()).norm();
    const double rot = rotationLog(held.linear() * want.linear().transpose()).norm();
    if (!(pos <= kSeedPoseToleranceM && rot <= kSeedPoseToleranceRad))
      start.fail("a grasp of the seed's object pose (within " + formatNumber(kSeedPoseToleranceM) +
                     " m and " + formatNumber(kSeedPoseToleranceRad) + " rad)",
                 "it holds the object " + formatNumber(pos) + " m and " + formatNumber(rot) +
                     " rad from it");
    set.seeds.push_back(s);
  }
  if (set.seeds.empty()) seeds.fail("at least one seed");
  return set;
}

}  // namespace pgb
