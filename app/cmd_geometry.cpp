// `pregrasp-bench geometry SCENE... [--run DIR --key KEY... | --trajectory FILE] [--push] [--map]
// [--to x,y,theta] [--snapshots N] [--plain-lattice] [--out FILE.json]`: what a picture of a scene
// or a run needs from the C++ side, as JSON in world coordinates: the support, the obstacles'
// primitives, the robot's fixed links, the object's start, the goal, the constraint surface; with
// --push the push path (object poses, the pushed side and contact of every segment, the hand's box
// and the push arm's hand positions); with --map the start-cost map u_R* as a grid (least over
// headings, reachable cells only) with the obstacle cells and o*; with a trajectory (a record's,
// or a file's) the object's pose at every waypoint and the robot's link primitives at a few
// snapshots. Several scenes share one process, so the arms' reach map is built once; the output
// is then {"scenes": [...]}. scripts/render.py draws it. Exit 0 on success, 1 when a push target
// is unreachable (the JSON is written), 2 on bad input (nothing written).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "core/error.h"
#include "experiment/algorithms.h"
#include "push/push_model.h"
#include "records/json_input.h"
#include "records/record.h"
#include "records/run_log.h"
#include "robot/kinematics.h"
#include "scene/loader.h"
#include "tasks/push_arm.h"
#include "tasks/reconfiguration.h"
#include "tasks/surface.h"
#include "tasks/surface_feasibility.h"

namespace pgb::app {
namespace {

using nlohmann::json;

struct GeometryArgs {
  std::vector<std::string> scenes, keys;
  std::string run, trajectory, out;
  std::vector<double> to;
  bool push = false, map = false, plain_lattice = false;
  int snapshots = 5;
};

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
json pose2(const Pose2& p) { return {p.x, p.y, p.theta}; }

json rotation(const Mat3& R) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({R(i, 0), R(i, 1), R(i, 2)});
  return rows;
}

// A primitive at its world pose.
json shapeJson(const Shape& s, const Iso3& world) {
  json j = {{"type", toString(s.type)},
            {"position", vec(world.translation())},
            {"rotation", rotation(world.linear())}};
  switch (s.type) {
    case Shape::Type::Box:
      j["size"] = vec(s.box_size);
      break;
    case Shape::Type::Sphere:
      j["radius"] = s.radius;
      break;
    case Shape::Type::Cylinder:
      j["radius"] = s.radius;
      j["height"] = s.height;
      break;
  }
  return j;
}

json isoJson(const Iso3& T) {
  return {{"position", vec(T.translation())}, {"rotation", rotation(T.linear())}};
}

// Robot link primitives at the current kinematics; moving links or static links only.
json linkShapes(const RobotModel& model, const KinematicsData& data, bool moving) {
  json out = json::array();
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const LinkInfo& link = model.link(i);
    if ((link.frame != 0) != moving) continue;
    const Iso3 T = linkPose(model, data, i);
    for (const Shape& s : link.collision) {
      json j = shapeJson(s, T * s.pose);
      j["link"] = link.name;
      out.push_back(std::move(j));
    }
  }
  return out;
}

json sceneJson(const TaskContext& ctx) {
  const Scene& sc = ctx.scene();
  json j;
  j["scene"] = sc.name;
  j["file"] = sc.file;
  j["task"] = toString(sc.task);
  j["support"] = {{"id", sc.support.id},
                  {"top_z", sc.support.top_z},
                  {"min", {sc.support.min.x(), sc.support.min.y()}},
                  {"max", {sc.support.max.x(), sc.support.max.y()}}};
  j["world"] = json::array();
  for (const CollisionObject& o : sc.world) {
    json shapes = json::array();
    for (const Shape& s : o.shapes) shapes.push_back(shapeJson(s, s.pose));
    j["world"].push_back({{"id", o.id}, {"shapes", shapes}});
  }
  j["object"] = {
      {"name", sc.object.name},          {"size", vec(sc.object.size)},
      {"mass_kg", sc.object.mass_kg},    {"symmetry", sc.object.symmetry},
      {"start", pose2(sc.object.start)}, {"start_z", sc.support.top_z + 0.5 * sc.object.size.z()}};
  j["goal"] = {{"object", isoJson(sc.goal.object_pose)},
               {"transport", isoJson(sc.goal.transportPose())}};
  // The constraint surface as the polygon of the object centre's positions (a segment for an
  // edge), from the corners of the free (x, y) bounds.
  j["constraint"] = json::array();
  for (int i = 0; i < static_cast<int>(sc.constraint.size()); ++i) {
    const ConstraintSurface& c = sc.constraint[static_cast<size_t>(i)];
    json poly = json::array();
    const double xs[4] = {c.free_min.x(), c.free_max.x(), c.free_max.x(), c.free_min.x()};
    const double ys[4] = {c.free_min.y(), c.free_min.y(), c.free_max.y(), c.free_max.y()};
    const int corners = c.free_min.y() == c.free_max.y() ? 2 : 4;
    for (int k = 0; k < corners; ++k) {
      SurfacePoint p;
      p.surface = i;
      p.free = Vec3(xs[k], ys[k], 0.0);
      const Vec3 t = surfacePose(sc, p).translation();
      poly.push_back({t.x(), t.y(), t.z()});
    }
    j["constraint"].push_back({{"name", c.name}, {"polygon", poly}});
  }
  KinematicsData data(ctx.model());
  forwardKinematics(ctx.model(), data,
                    ctx.goal().reachable ? ctx.goal().q : VecX::Zero(ctx.model().dof()));
  j["robot"] = {{"name", ctx.model().name()},
                {"base", vec(ctx.model().basePose().translation())},
                {"dof", ctx.model().dof()},
                {"tip_link", ctx.model().link(ctx.tipLink()).name},
                {"static", linkShapes(ctx.model(), data, false)}};
  return j;
}

// The contact segment (world) of side s on the object at p: the middle of the face opposite
// to the motion, as wide as the hand touches it.
json contactSegment(const Pose2& p, const Vec3& size, PushSide s, double hand_width_m) {
  const PushContact c = pushContact(size, s, hand_width_m);
  const Eigen::Vector2d d = pushDirection(s);
  const Eigen::Vector2d across(-d.y(), d.x());
  const double co = std::cos(p.theta), sn = std::sin(p.theta);
  json seg = json::array();
  for (double sign : {-1.0, 1.0}) {
    const Eigen::Vector2d l = -c.depth_m * d + sign * c.half_length_m * across;
    seg.push_back({p.x + co * l.x() - sn * l.y(), p.y + sn * l.x() + co * l.y()});
  }
  return seg;
}

json pushJson(const TaskContext& ctx, const Reconfiguration& rec, ArmPushPlanner& planner,
              const Pose2& target, int& exit_code) {
  const PushProblem& pb = rec.problem();
  const PushOptions& o = pb.options();
  const StateId goal = pb.nearestState(target);
  json j;
  j["target"] = pose2(target);
  j["hand"] = {{"depth_m", o.hand_depth_m}, {"width_m", o.hand_width_m}};
  j["reachable"] = goal >= 0 && rec.costToCome().reached(goal);
  j["segments"] = json::array();
  j["samples"] = json::array();
  if (!j["reachable"].get<bool>()) {
    exit_code = kExitCheckFailed;
    return j;
  }
  j["cost_m"] = rec.costMap().value(target);
  // As the runner: the push arm follows the lattice path, re-planning around actions it
  // cannot follow, from the removals made for the surface; the path drawn is the one it
  // followed.
  const PushArmResult arm = planner.plan(goal);
  const PushPath path = arm.path.found ? arm.path : extractPath(pb, rec.costToCome(), goal);
  j["length_m"] = path.length_m;
  for (const PathSegment& s : path.segments)
    j["segments"].push_back({{"from", pose2(pb.pose(s.from))},
                             {"to", pose2(pb.pose(s.to))},
                             {"side", toString(s.side)},
                             {"length_m", s.length_m}});
  for (const PathSample& s : samplePath(pb, path))
    j["samples"].push_back(
        {{"object", pose2(s.object)},
         {"hand", pose2(s.hand)},
         {"side", toString(s.side)},
         {"segment", s.segment},
         {"contact", contactSegment(s.object, pb.objectSize(), s.side, o.hand_width_m)}});
  json hands = json::array();
  for (size_t i = 0; i < arm.arm.size(); ++i) {
    const TaskContext::PushArm& pa = ctx.pushArms()[static_cast<size_t>(arm.arm_index[i])];
    KinematicsData data(pa.model);
    forwardKinematics(pa.model, data, arm.arm[i]);
    const Iso3 tip = linkPose(pa.model, data, pa.model.tipLink());
    hands.push_back({{"position", vec(tip.translation())}, {"arm", pa.tip_link}});
  }
  j["arm"] = {{"feasible", arm.feasible},
              {"message", arm.message},
              {"replans", arm.replans},
              {"hands", hands}};
  return j;
}

json mapJson(const Reconfiguration& rec, const SurfaceFeasibility& surface) {
  const PushProblem& pb = rec.problem();
  const GridFrame& g = pb.states();
  const int K = pb.numHeadings();
  json values = json::array();
  json headings = json::array();
  std::size_t reachable_cells = 0;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      double best = INFINITY;
      int n = 0;
      for (int k = 0; k < K; ++k) {
        if (!rec.costToCome().reached(pb.state(ix, iy, k))) continue;
        best = std::min(best, static_cast<double>(rec.costMap().latticeValue(ix, iy, k)));
        ++n;
      }
      values.push_back(n > 0 ? json(best) : json(nullptr));
      headings.push_back(n);
      reachable_cells += n > 0 ? 1 : 0;
    }
  }
  const OccupancyGrid& occ = pb.obstacles();
  json occupied = json::array();
  for (std::uint8_t v : occ.occupied) occupied.push_back(v ? 1 : 0);
  json j = {{"origin", {g.origin_x, g.origin_y}},
            {"resolution_m", g.resolution_m},
            {"nx", g.nx},
            {"ny", g.ny},
            {"headings", K},
            {"value_m", values},
            {"reachable_headings", headings},
            {"reachable_cells", reachable_cells},
            {"max_cost_m", rec.costMap().maxReachableCost()},
            {"obstacles",
             {{"origin", {occ.frame.origin_x, occ.frame.origin_y}},
              {"resolution_m", occ.frame.resolution_m},
              {"nx", occ.frame.nx},
              {"ny", occ.frame.ny},
              {"occupied", occupied}}}};
  const SurfaceCell* best = leastCostFeasibleCell(surface);
  j["argmin"] =
      best ? json{{"pose", pose2(best->pose)}, {"cost_m", best->feasible_cost_m}} : json(nullptr);
  return j;
}

json trajectoryJson(const TaskContext& ctx, const MatX& traj, int snapshots,
                    const std::string& source) {
  const RobotModel& model = ctx.model();
  KinematicsData data(model);
  json j;
  j["source"] = source;
  j["waypoints"] = traj.rows();
  j["object"] = json::array();
  j["tip"] = json::array();
  for (int i = 0; i < traj.rows(); ++i) {
    const VecX q = traj.row(i).transpose();
    j["object"].push_back(isoJson(ctx.objectPose(q, data)));
    j["tip"].push_back(vec(linkPose(model, data, ctx.tipLink()).translation()));
  }
  j["snapshots"] = json::array();
  const int n = std::min<int>(snapshots, static_cast<int>(traj.rows()));
  for (int s = 0; s < n; ++s) {
    const int i =
        n == 1
            ? 0
            : static_cast<int>(std::lround(static_cast<double>(s) * (traj.rows() - 1) / (n - 1)));
    const VecX q = traj.row(i).transpose();
    const Iso3 object = ctx.objectPose(q, data);  // runs forwardKinematics at q
    j["snapshots"].push_back({{"index", i},
                              {"q", std::vector<double>(q.data(), q.data() + q.size())},
                              {"links", linkShapes(model, data, true)},
                              {"object", isoJson(object)}});
  }
  j["insertion"] = json::array();
  const MatX& ins = ctx.insertion().waypoints;
  for (int i = 0; i < ins.rows(); ++i)
    j["insertion"].push_back(isoJson(ctx.objectPose(ins.row(i).transpose(), data)));
  return j;
}

// The trajectory of a --trajectory file's JSON (read once, before the scenes).
MatX trajectoryOf(const json& j, const std::string& file, int dof) {
  const json& t = j.is_object() && j.contains("trajectory") ? j["trajectory"] : j;
  if (!t.is_array() || t.empty())
    throw InputError(SourceLocation{file, 0, 0, "trajectory"},
                     "expected a non-empty list of waypoints (lists of " + std::to_string(dof) +
                         " joint values)");
  MatX m(static_cast<Eigen::Index>(t.size()), dof);
  for (size_t i = 0; i < t.size(); ++i) {
    const json& row = t[i];
    if (!row.is_array() || static_cast<int>(row.size()) != dof)
      throw InputError(SourceLocation{file, 0, 0, "trajectory[" + std::to_string(i) + "]"},
                       "expected a list of " + std::to_string(dof) + " joint values");
    for (int k = 0; k < dof; ++k) {
      if (!row[static_cast<size_t>(k)].is_number())
        throw InputError(SourceLocation{file, 0, 0, "trajectory[" + std::to_string(i) + "]"},
                         "expected numbers");
      m(static_cast<Eigen::Index>(i), k) = row[static_cast<size_t>(k)].get<double>();
    }
  }
  return m;
}

// One scene's JSON; `record` (may be null) gives the push target and the trajectory.
json sceneGeometry(Scene scene, const bench::RunRecord* record, const json& trajectory,
                   const GeometryArgs& a, bool arm_aware, std::uint64_t master_seed,
                   int& exit_code) {
  const bool drill = scene.task == TaskType::Drill;
  const ContextOptions context = bench::contextOptionsFor(scene.task);  // as the runs
  const std::string file = scene.file;
  const TaskContext ctx = namingFile(file, [&] { return TaskContext(std::move(scene), context); });
  MatX traj;
  std::string source;
  if (!a.trajectory.empty()) {
    traj = trajectoryOf(trajectory, a.trajectory, ctx.model().dof());
    source = a.trajectory;
  } else if (record) {
    traj = record->trajectory;
    source = a.run + " " + record->key;
    if (traj.rows() > 0 && traj.cols() != ctx.model().dof())
      throw InputError(SourceLocation{a.run, 0, 0, record->key},
                       "trajectory: expected " + std::to_string(ctx.model().dof()) +
                           " joints, got " + std::to_string(traj.cols()));
  }
  json j = sceneJson(ctx);
  if (record) {
    j["record"] = {{"key", record->key},
                   {"algorithm", record->algorithm},
                   {"seed", record->seed},
                   {"protocol", toString(record->protocol)},
                   {"alpha", record->alpha},
                   {"status", toString(record->status)},
                   {"grasp_pose", pose2(record->grasp_pose)}};
    json pp = json::array();
    for (const Pose2& p : record->push_path) pp.push_back(pose2(p));
    j["record"]["push_path"] = pp;
  }
  if ((a.push || a.map) && !drill) {
    PushArmOptions arm_options;
    // The reach map is the same for any thread count: use every core.
    arm_options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const Reconfiguration rec(ctx, PushOptions{}, arm_aware ? &arm_options : nullptr);
    j["lattice"] = {{"arm_aware", arm_aware}, {"build_time_s", rec.buildTime()}};
    // The runs' pushes: the surface's cells planned first (their removals kept), then the
    // target from those removals.
    ArmPushPlanner planner(ctx, rec.problem(), rec.costToCome(), PushArmOptions{},
                           deriveSeed(master_seed, "push_arm/" + ctx.scene().name));
    const SurfaceFeasibility surface = computeSurfaceFeasibility(ctx, rec, planner, master_seed);
    if (a.map) j["map"] = mapJson(rec, surface);
    if (a.push) {
      Pose2 target;
      bool have_target = true;
      if (record) {
        target = record->grasp_pose;
      } else if (!a.to.empty()) {
        target = Pose2{a.to[0], a.to[1], a.to[2]};
      } else {
        const SurfaceCell* best = leastCostFeasibleCell(surface);
        have_target = best != nullptr;
        if (best) target = best->pose;
      }
      if (have_target) {
        j["push"] = pushJson(ctx, rec, planner, target, exit_code);
      } else {
        j["push"] = {{"reachable", false},
                     {"message",
                      "no graspable pose on the constraint surface is reached by a "
                      "push the arm can follow"}};
        exit_code = kExitCheckFailed;
      }
    }
  }
  if (traj.rows() > 0) j["trajectory"] = trajectoryJson(ctx, traj, a.snapshots, source);
  return j;
}

int runGeometry(const GeometryArgs& a) {
  // Usage first: nothing is computed or written for a bad command line.
  if (a.run.empty() != a.keys.empty())
    throw InputError("--run and --key go together (the run directory and the record's key)");
  if (!a.run.empty() && !a.trajectory.empty())
    throw InputError("--trajectory: give either a run (--run, --key) or a trajectory file");
  if (!a.to.empty() && a.to.size() != 3)
    throw InputError("--to: expected x,y,theta, got " + std::to_string(a.to.size()) + " values");
  if (!a.to.empty() && !a.run.empty())
    throw InputError("--to: the push target is the record's grasp pose when --run is given");
  if (a.scenes.size() > 1 && (!a.trajectory.empty() || !a.to.empty()))
    throw InputError(std::string(a.to.empty() ? "--trajectory" : "--to") +
                     ": takes one scene, got " + std::to_string(a.scenes.size()));
  if (a.snapshots < 1) throw InputError("--snapshots: expected at least 1");
  const json trajectory = a.trajectory.empty() ? json() : bench::loadJsonFile(a.trajectory);
  for (const std::string& f : a.scenes)
    if (!std::filesystem::is_regular_file(f))
      throw InputError(SourceLocation{f, 0, 0, ""}, "expected a scene file, got nothing");
  std::vector<bench::RunRecord> records;
  if (!a.run.empty()) {
    const std::string log = (std::filesystem::path(a.run) / "runs.jsonl").string();
    if (!std::filesystem::is_regular_file(log))
      throw InputError(SourceLocation{log, 0, 0, ""},
                       "expected a run directory with runs.jsonl, got nothing");
    const std::vector<bench::RunRecord> all = bench::readRunLog(log).records;
    for (const std::string& key : a.keys) {
      auto it = std::find_if(all.begin(), all.end(),
                             [&](const bench::RunRecord& r) { return r.key == key; });
      if (it == all.end()) throw InputError(SourceLocation{log, 0, 0, key}, "no run with this key");
      records.push_back(*it);
    }
  }
  std::vector<Scene> scenes;
  for (const std::string& f : a.scenes) scenes.push_back(loadScene(f));
  std::vector<const bench::RunRecord*> of_scene(scenes.size(), nullptr);
  for (const bench::RunRecord& r : records) {
    size_t i = 0;
    while (i < scenes.size() && scenes[i].name != r.scene) ++i;
    if (i == scenes.size())
      throw InputError(SourceLocation{a.run, 0, 0, r.key},
                       "the run is of scene " + r.scene + ", which is not among the scenes given");
    if (of_scene[i] != nullptr)
      throw InputError(
          SourceLocation{a.run, 0, 0, r.key},
          "--key: one run per scene, and " + of_scene[i]->key + " is of " + r.scene + " too");
    of_scene[i] = &r;
  }
  for (const Scene& sc : scenes)
    if (sc.task == TaskType::Drill && (a.push || a.map))
      throw InputError(
          SourceLocation{sc.file, 0, 0, "task"},
          std::string(a.push ? "--push" : "--map") + ": a drill scene has no pushing lattice");
  std::uint64_t master_seed = 1;
  bool arm_aware = !a.plain_lattice;
  if (!records.empty()) {
    // As the runs were made: their master seed and lattice (the arms' reach map, built once
    // per process, is shared by the scenes).
    const json& o = records.front().options;
    if (o.contains("master_seed") && o["master_seed"].is_number_unsigned())
      master_seed = o["master_seed"].get<std::uint64_t>();
    if (o.contains("arm_aware_push") && o["arm_aware_push"].is_boolean())
      arm_aware = o["arm_aware_push"].get<bool>() && !a.plain_lattice;
  }
  int exit_code = kExitOk;
  json out;
  if (scenes.size() == 1) {
    out = sceneGeometry(std::move(scenes[0]), of_scene[0], trajectory, a, arm_aware, master_seed,
                        exit_code);
  } else {
    out["scenes"] = json::array();
    for (size_t i = 0; i < scenes.size(); ++i)
      out["scenes"].push_back(sceneGeometry(std::move(scenes[i]), of_scene[i], trajectory, a,
                                            arm_aware, master_seed, exit_code));
  }
  writeJson(out, a.out);
  return exit_code;
}

const CommandRegistrar kRegistrar(
    "geometry",
    "World geometry of scenes, push paths, start-cost maps and a run's arm motion (JSON, for "
    "scripts/render.py)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<GeometryArgs>();
      sub.add_option("scenes", a->scenes,
                     "scene YAML files (more than one: {\"scenes\": [...]} in their order)")
          ->required();
      sub.add_option("--run", a->run, "run directory holding runs.jsonl");
      sub.add_option("--key", a->keys,
                     "key of a run record in --run (repeatable, at most one per scene): its "
                     "trajectory and grasp pose");
      sub.add_option("--trajectory", a->trajectory,
                     "JSON file with a trajectory (a list of joint vectors, or an object with "
                     "\"trajectory\", as optimize --out writes); one scene only");
      sub.add_flag("--push", a->push,
                   "the push path to the record's grasp pose (--key), to --to, or to the "
                   "least-cost graspable pose");
      sub.add_flag("--map", a->map, "the start-cost map u_R* as a grid");
      sub.add_option("--to", a->to, "push target x,y,theta (m, m, rad); one scene only")
          ->delimiter(',')
          ->check(finiteNumber());
      sub.add_option("--snapshots", a->snapshots,
                     "waypoints at which the robot's primitives are written (default 5)");
      sub.add_flag("--plain-lattice", a->plain_lattice,
                   "do not restrict the lattice to the sides an arm can push (default: as the "
                   "runs of --run were made, else restricted, as configs/book.yaml)");
      sub.add_option("--out", a->out, "write the JSON here instead of stdout");
      return [a] { return runGeometry(*a); };
    });

}  // namespace
}  // namespace pgb::app
