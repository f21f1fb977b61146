// The geometry JSON (lib/export): primitives and contacts against hand-computed positions, the
// trajectory's snapshots, the start-cost map and push path against properties that hold
// independently of how they were computed (the start costs nothing, a path is a chain whose
// lengths add up, the least-cost graspable pose costs no less than its cell), and the request's
// checks.
#include "export/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/error.h"
#include "experiment/scene_setup.h"
#include "export/geometry_json.h"
#include "scene/loader.h"
#include "tasks/surface.h"

namespace pgb::bench {
namespace {

using nlohmann::json;

const std::string kBook01 = std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml";
const std::string kDrill01 = std::string(PGB_SOURCE_DIR) + "/scenes/drill_01.yaml";

// book_01 with the paper's lattice (no reach map: quick), built once.
SceneSetup& plainBook01() {
  static SceneSetup setup = [] {
    RunnerOptions o;
    o.arm_aware_push = false;
    return SceneSetup(kBook01, o, SceneSetup::NoSeeds{});
  }();
  return setup;
}

TEST(GeometryJson, ABoxIsWrittenAtItsWorldPose) {
  Shape s;
  s.type = Shape::Type::Box;
  s.box_size = Vec3(0.1, 0.2, 0.3);
  Iso3 T = Iso3::Identity();
  T.translate(Vec3(1.0, 2.0, 3.0));
  T.rotate(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const json j = shapeJson(s, T);
  EXPECT_EQ(j["type"], "box");
  EXPECT_EQ(j["position"], json({1.0, 2.0, 3.0}));
  EXPECT_EQ(j["size"], json({0.1, 0.2, 0.3}));
  // The first row of a quarter turn about z: (cos, -sin, 0).
  EXPECT_NEAR(j["rotation"][0][0].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(j["rotation"][0][1].get<double>(), -1.0, 1e-15);
  EXPECT_FALSE(j.contains("radius"));
}

// The two ends of a contact segment, as a set of rounded (x, y) pairs.
std::set<std::pair<long, long>> ends(const json& seg) {
  std::set<std::pair<long, long>> out;
  for (const json& p : seg)
    out.insert({std::lround(p[0].get<double>() * 1e6), std::lround(p[1].get<double>() * 1e6)});
  return out;
}

TEST(GeometryJson, TheContactIsTheMiddleOfTheFaceBehindTheMotion) {
  // A 0.2 x 0.3 m object at (1, 2) turned a quarter: body x is world y, body y world -x. A
  // 0.1 m hand touches 0.05 m either side of the face's middle.
  const Pose2 p{1.0, 2.0, M_PI / 2};
  const Vec3 size(0.2, 0.3, 0.05);
  // Pushed along body +x (world +y): the face at body x = -0.1, world y = 1.9.
  EXPECT_EQ(ends(contactSegment(p, size, PushSide::PosX, 0.1)),
            ends(json({{0.95, 1.9}, {1.05, 1.9}})));
  // Pushed along body +y (world -x): the face at body y = -0.15, world x = 1.15.
  EXPECT_EQ(ends(contactSegment(p, size, PushSide::PosY, 0.1)),
            ends(json({{1.15, 1.95}, {1.15, 2.05}})));
  // A hand wider than the face touches all of it: body y = -0.15, body x within +-0.1.
  EXPECT_EQ(ends(contactSegment(p, size, PushSide::PosY, 1.0)),
            ends(json({{1.15, 1.9}, {1.15, 2.1}})));
}

TEST(GeometryJson, ATrajectoryIsReadFromAListOrAnObjectAndBadRowsAreNamed) {
  const json rows = {{0.0, 1.0}, {2.0, 3.0}};
  const MatX m = trajectoryFromJson(rows, "t.json", 2);
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(1, 0), 2.0);
  EXPECT_EQ(trajectoryFromJson(json{{"trajectory", rows}}, "t.json", 2), m);
  try {
    trajectoryFromJson(json({{0.0, 1.0}, {2.0}}), "t.json", 2);
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("trajectory[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(trajectoryFromJson(json::array(), "t.json", 2), InputError);
  EXPECT_THROW(trajectoryFromJson(json({{0.0, "a"}}), "t.json", 2), InputError);
}

TEST(GeometryJson, SnapshotsAreSpreadEvenlyWithTheEndsIncluded) {
  const TaskContext& ctx = plainBook01().context();
  const int dof = ctx.model().dof();
  MatX traj(5, dof);
  for (int i = 0; i < 5; ++i) traj.row(i).setConstant(0.05 * i);
  const auto indices = [&](int snapshots) {
    std::vector<int> out;
    const json j = trajectoryJson(ctx, traj, snapshots, "x");
    for (const json& s : j["snapshots"]) out.push_back(s["index"].get<int>());
    return out;
  };
  EXPECT_EQ(indices(3), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(indices(2), (std::vector<int>{0, 4}));
  EXPECT_EQ(indices(1), (std::vector<int>{0}));
  EXPECT_EQ(indices(9), (std::vector<int>{0, 1, 2, 3, 4}));
  const json j = trajectoryJson(ctx, traj, 3, "x");
  EXPECT_EQ(j["waypoints"], 5);
  EXPECT_EQ(j["object"].size(), 5u);
  EXPECT_EQ(j["snapshots"][1]["q"][0].get<double>(), 0.1);
}

TEST(GeometryJson, TheSceneHasItsObstaclesAndEdgesOnTheTable) {
  const TaskContext& ctx = plainBook01().context();
  const Scene& sc = ctx.scene();
  const json j = sceneJson(ctx);
  EXPECT_EQ(j["scene"], sc.name);
  EXPECT_EQ(j["world"].size(), sc.world.size());
  ASSERT_EQ(j["constraint"].size(), sc.constraint.size());
  ASSERT_FALSE(sc.constraint.empty());
  // The object's centre on the table, lifted by the surface's clearance (a millimetre).
  const double centre_z = sc.support.top_z + 0.5 * sc.object.size.z();
  for (size_t i = 0; i < sc.constraint.size(); ++i) {
    const json& poly = j["constraint"][i]["polygon"];
    ASSERT_GE(poly.size(), 2u);
    for (const json& p : poly) {
      EXPECT_NEAR(p[2].get<double>(), sc.constraint[i].frame.translation().z(), 1e-12);
      EXPECT_NEAR(p[2].get<double>(), centre_z, 2e-3);
    }
  }
  EXPECT_EQ(j["robot"]["dof"], ctx.model().dof());
  EXPECT_FALSE(j["robot"]["static"].empty());
}

// A reachable surface's occupied stretch: near_box.yaml's box stands on the near edge (x =
// 0.675 for the book's centre) where the book's centre is at y in (0.03, 0.37) (the scene
// file's comment); a graspable surface has none.
TEST(GeometryJson, AReachableSurfaceWritesWhereTheBoxOccupiesIt) {
  const TaskContext reach(
      loadScene(std::string(PGB_SOURCE_DIR) + "/tests/tasks/computed_surface/near_box.yaml"),
      ContextOptions{});
  const json j = sceneJson(reach);
  EXPECT_EQ(j["surface_kind"], "reachable");
  ASSERT_EQ(j["occupied"].size(), 1u);
  const json& o = j["occupied"][0];
  EXPECT_EQ(o["bodies"], json::array({"box"}));
  ASSERT_EQ(o["segment"].size(), 2u);
  for (const json& p : o["segment"]) EXPECT_NEAR(p[0].get<double>(), 0.675, 1e-9);
  EXPECT_NEAR(o["segment"][0][1].get<double>(), 0.03, 0.01);
  EXPECT_NEAR(o["segment"][1][1].get<double>(), 0.37, 0.01);
  const json g = sceneJson(plainBook01().context());
  EXPECT_EQ(g["surface_kind"], "graspable");
  EXPECT_TRUE(g["occupied"].empty());
}

TEST(GeometryJson, TheMapIsZeroAtTheStartAndNoMoreThanTheCheapestGraspablePush) {
  SceneSetup& setup = plainBook01();
  const json m = mapJson(setup);
  const int nx = m["nx"], ny = m["ny"];
  ASSERT_EQ(m["value_m"].size(), static_cast<size_t>(nx * ny));
  const double x0 = m["origin"][0], y0 = m["origin"][1], res = m["resolution_m"];
  const auto cell = [&](double x, double y) {
    return static_cast<size_t>(std::lround((y - y0) / res) * nx + std::lround((x - x0) / res));
  };
  size_t reached = 0;
  for (const json& v : m["value_m"]) {
    if (v.is_null()) continue;
    ++reached;
    EXPECT_GE(v.get<double>(), 0.0);
  }
  EXPECT_EQ(m["reachable_cells"], reached);
  const Pose2 start = setup.context().scene().object.start;
  EXPECT_EQ(m["value_m"][cell(start.x, start.y)].get<double>(), 0.0);
  ASSERT_TRUE(m["argmin"].is_object());
  const json& best = m["argmin"];
  const json& at = m["value_m"][cell(best["pose"][0], best["pose"][1])];
  ASSERT_FALSE(at.is_null());
  EXPECT_LE(at.get<double>(), best["cost_m"].get<double>() + 1e-9);
}

TEST(GeometryJson, APushIsAChainFromTheStartToTheTargetWhoseLengthsAddUp) {
  SceneSetup& setup = plainBook01();
  const SurfaceCell* best = leastCostFeasibleCell(setup.surface());
  ASSERT_NE(best, nullptr);
  const json p = pushJson(setup, best->pose);
  ASSERT_TRUE(p["reachable"].get<bool>());
  EXPECT_TRUE(p["arm"]["feasible"].get<bool>()) << p["arm"]["message"];
  const json& segs = p["segments"];
  ASSERT_FALSE(segs.empty());
  const Pose2 start = setup.context().scene().object.start;
  const double res = setup.reconfiguration().problem().states().resolution_m;
  EXPECT_LE(std::hypot(segs[0]["from"][0].get<double>() - start.x,
                       segs[0]["from"][1].get<double>() - start.y),
            res);
  double sum = 0.0;
  for (size_t i = 0; i < segs.size(); ++i) {
    sum += segs[i]["length_m"].get<double>();
    if (i > 0) {
      EXPECT_EQ(segs[i]["from"], segs[i - 1]["to"]);
    }
  }
  EXPECT_NEAR(sum, p["length_m"].get<double>(), 1e-9);
  EXPECT_LE(std::hypot(segs.back()["to"][0].get<double>() - best->pose.x,
                       segs.back()["to"][1].get<double>() - best->pose.y),
            res);
  EXPECT_FALSE(p["arm"]["hands"].empty());
  // Off the table: not reached, and nothing drawn.
  const json off = pushJson(setup, Pose2{-5.0, -5.0, 0.0});
  EXPECT_FALSE(off["reachable"].get<bool>());
  EXPECT_TRUE(off["segments"].empty());
}

TEST(Geometry, ABadRequestIsRefusedBeforeAnythingIsComputed) {
  GeometryRequest a;
  a.scenes = {kBook01};
  a.run = "/nonexistent";
  EXPECT_THROW(sceneGeometry(a), InputError);  // --run without --key
  a = GeometryRequest{};
  a.scenes = {kBook01};
  a.snapshots = 0;
  EXPECT_THROW(sceneGeometry(a), InputError);
  a.snapshots = 1;
  a.to = {0.1, 0.2};
  EXPECT_THROW(sceneGeometry(a), InputError);
  a = GeometryRequest{};
  a.scenes = {kDrill01};
  a.map = true;
  try {
    sceneGeometry(a);
    FAIL() << "a drill scene's map was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drill_01.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("task"), std::string::npos) << e.what();
  }
}

TEST(Geometry, SeveralScenesAreWrittenInTheirOrder) {
  GeometryRequest a;
  a.scenes = {kDrill01, kBook01};
  const GeometryResult r = sceneGeometry(a);
  EXPECT_FALSE(r.unreachable);
  ASSERT_EQ(r.json["scenes"].size(), 2u);
  EXPECT_EQ(r.json["scenes"][0]["scene"], "drill_01");
  EXPECT_EQ(r.json["scenes"][1]["scene"], "book_01");
  a.scenes = {kBook01};
  EXPECT_EQ(sceneGeometry(a).json["scene"], "book_01");
}

}  // namespace
}  // namespace pgb::bench
