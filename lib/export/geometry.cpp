#include "export/geometry.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "export/geometry_json.h"
#include "records/json_input.h"
#include "records/record.h"
#include "records/run_log.h"
#include "scene/loader.h"

namespace pgb::bench {
namespace {

using nlohmann::json;

// Usage first: nothing is computed for a bad request.
void checkRequest(const GeometryRequest& a) {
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
  for (const std::string& f : a.scenes)
    if (!std::filesystem::is_regular_file(f))
      throw InputError(SourceLocation{f, 0, 0, ""}, "expected a scene file, got nothing");
}

// The records of the request's keys, in their order.
std::vector<RunRecord> requestedRecords(const GeometryRequest& a) {
  std::vector<RunRecord> records;
  if (a.run.empty()) return records;
  const std::string log = (std::filesystem::path(a.run) / "runs.jsonl").string();
  if (!std::filesystem::is_regular_file(log))
    throw InputError(SourceLocation{log, 0, 0, ""},
                     "expected a run directory with runs.jsonl, got nothing");
  const std::vector<RunRecord> all = readRunLog(log).records;
  for (const std::string& key : a.keys) {
    auto it =
        std::find_if(all.begin(), all.end(), [&](const RunRecord& r) { return r.key == key; });
    if (it == all.end()) throw InputError(SourceLocation{log, 0, 0, key}, "no run with this key");
    records.push_back(*it);
  }
  return records;
}

// Each scene's record (null for none): one per scene, and each record's scene among them.
std::vector<const RunRecord*> recordsOfScenes(const std::vector<Scene>& scenes,
                                              const std::vector<RunRecord>& records,
                                              const std::string& run) {
  std::vector<const RunRecord*> of_scene(scenes.size(), nullptr);
  for (const RunRecord& r : records) {
    size_t i = 0;
    while (i < scenes.size() && scenes[i].name != r.scene) ++i;
    if (i == scenes.size())
      throw InputError(SourceLocation{run, 0, 0, r.key},
                       "the run is of scene " + r.scene + ", which is not among the scenes given");
    if (of_scene[i] != nullptr)
      throw InputError(
          SourceLocation{run, 0, 0, r.key},
          "--key: one run per scene, and " + of_scene[i]->key + " is of " + r.scene + " too");
    of_scene[i] = &r;
  }
  return of_scene;
}

// The lattice and master seed of the runs: as the records' runs were made (the first record's
// options), else the defaults of configs/book.yaml; --plain-lattice over either.
RunnerOptions runsOptions(const GeometryRequest& a, const std::vector<RunRecord>& records) {
  RunnerOptions o;
  o.master_seed = 1;
  o.arm_aware_push = true;
  if (!records.empty()) {
    const json& ro = records.front().options;
    if (ro.contains("master_seed") && ro["master_seed"].is_number_unsigned())
      o.master_seed = ro["master_seed"].get<std::uint64_t>();
    if (ro.contains("arm_aware_push") && ro["arm_aware_push"].is_boolean())
      o.arm_aware_push = ro["arm_aware_push"].get<bool>();
  }
  if (a.plain_lattice) o.arm_aware_push = false;
  return o;
}

json recordJson(const RunRecord& r) {
  json pp = json::array();
  for (const Pose2& p : r.push_path) pp.push_back(poseJson(p));
  return {{"key", r.key},
          {"algorithm", r.algorithm},
          {"seed", r.seed},
          {"protocol", toString(r.protocol)},
          {"alpha", r.alpha},
          {"status", toString(r.status)},
          {"grasp_pose", poseJson(r.grasp_pose)},
          {"push_path", pp}};
}

// The trajectory to draw and where it comes from: the file's, the record's, or none.
std::pair<MatX, std::string> trajectoryToDraw(const GeometryRequest& a, const RunRecord* record,
                                              const json& file_json, int dof) {
  if (!a.trajectory.empty())
    return {trajectoryFromJson(file_json, a.trajectory, dof), a.trajectory};
  if (!record) return {MatX(), ""};
  if (record->trajectory.rows() > 0 && record->trajectory.cols() != dof)
    throw InputError(SourceLocation{a.run, 0, 0, record->key},
                     "trajectory: expected " + std::to_string(dof) + " joints, got " +
                         std::to_string(record->trajectory.cols()));
  return {record->trajectory, a.run + " " + record->key};
}

// The map and push parts of a book scene.
void addPush(SceneSetup& setup, const RunRecord* record, const GeometryRequest& a, json& j,
             bool& unreachable) {
  setup.surface();
  if (a.map) j["map"] = mapJson(setup);
  if (!a.push) return;
  std::optional<Pose2> target;
  if (record)
    target = record->grasp_pose;
  else if (!a.to.empty())
    target = Pose2{a.to[0], a.to[1], a.to[2]};
  else if (const SurfaceCell* best = leastCostFeasibleCell(setup.surface()))
    target = best->pose;
  if (target) {
    j["push"] = pushJson(setup, *target);
    unreachable = unreachable || !j["push"]["reachable"].get<bool>();
  } else {
    j["push"] = {{"reachable", false},
                 {"message",
                  "no graspable pose on the constraint surface is reached by a push the arm "
                  "can follow"}};
    unreachable = true;
  }
}

json oneScene(const std::string& file, const RunRecord* record, const json& trajectory_json,
              const GeometryRequest& a, const RunnerOptions& options, bool& unreachable) {
  const auto setup = namingFile(
      file, [&] { return std::make_unique<SceneSetup>(file, options, SceneSetup::NoSeeds{}); });
  setup->setPrecomputeThreads(a.threads);
  const TaskContext& ctx = setup->context();
  const auto [traj, source] = trajectoryToDraw(a, record, trajectory_json, ctx.model().dof());
  json j = sceneJson(ctx);
  if (record) j["record"] = recordJson(*record);
  if ((a.push || a.map) && ctx.scene().task != TaskType::Drill) {
    j["lattice"] = {{"arm_aware", options.arm_aware_push},
                    {"build_time_s", setup->reconfiguration().buildTime()}};
    addPush(*setup, record, a, j, unreachable);
  }
  if (traj.rows() > 0) j["trajectory"] = trajectoryJson(ctx, traj, a.snapshots, source);
  return j;
}

}  // namespace

GeometryResult sceneGeometry(const GeometryRequest& a) {
  checkRequest(a);
  const json trajectory = a.trajectory.empty() ? json() : loadJsonFile(a.trajectory);
  const std::vector<RunRecord> records = requestedRecords(a);
  std::vector<Scene> scenes;
  for (const std::string& f : a.scenes) scenes.push_back(loadScene(f));
  const std::vector<const RunRecord*> of_scene = recordsOfScenes(scenes, records, a.run);
  for (const Scene& sc : scenes)
    if (sc.task == TaskType::Drill && (a.push || a.map))
      throw InputError(
          SourceLocation{sc.file, 0, 0, "task"},
          std::string(a.push ? "--push" : "--map") + ": a drill scene has no pushing lattice");
  const RunnerOptions options = runsOptions(a, records);
  GeometryResult result;
  if (scenes.size() == 1) {
    result.json = oneScene(a.scenes[0], of_scene[0], trajectory, a, options, result.unreachable);
    return result;
  }
  result.json["scenes"] = json::array();
  for (size_t i = 0; i < scenes.size(); ++i)
    result.json["scenes"].push_back(
        oneScene(a.scenes[i], of_scene[i], trajectory, a, options, result.unreachable));
  return result;
}

}  // namespace pgb::bench
