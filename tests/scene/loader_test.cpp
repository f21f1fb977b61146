#include "scene/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/mesh.h"
#include "core/rng.h"

namespace pgb {
namespace {

const std::string kDir = std::string(PGB_SOURCE_DIR) + "/tests/scene/";

void expectPose(const Iso3& T, const Vec3& p, const Mat3& R, double tol = 1e-9) {
  EXPECT_NEAR((T.translation() - p).norm(), 0.0, tol) << T.translation().transpose();
  EXPECT_NEAR((T.linear() - R).norm(), 0.0, 1e-6) << T.linear();
}

Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

TEST(LoadScene, GoodBookScene) {
  const Scene s = loadScene(kDir + "good/book.yaml");
  EXPECT_EQ(s.name, "book_test");
  EXPECT_EQ(s.file, kDir + "good/book.yaml");
  EXPECT_EQ(s.task, TaskType::Book);
  EXPECT_STREQ(toString(s.task), "book");

  // Robot: the URDF path is resolved against the scene's directory.
  EXPECT_EQ(s.robot.urdf, kDir + "good/tiny_arm.urdf");
  EXPECT_EQ(s.robot.base_link, "base");
  EXPECT_EQ(s.robot.tip_link, "hand");
  expectPose(s.robot.base_pose, Vec3(0, 0, 0.1), Mat3::Identity());
  ASSERT_TRUE(s.robot.home.has_value());
  ASSERT_EQ(s.robot.home->size(), 3);
  EXPECT_DOUBLE_EQ((*s.robot.home)[0], 0.1);
  EXPECT_DOUBLE_EQ((*s.robot.home)[1], -0.2);
  EXPECT_DOUBLE_EQ((*s.robot.home)[2], 0.05);

  // World: primitive poses composed with the object pose.
  ASSERT_EQ(s.world.size(), 3u);
  const CollisionObject& table = s.world[0];
  EXPECT_EQ(table.id, "table");
  ASSERT_EQ(table.shapes.size(), 1u);
  EXPECT_EQ(table.shapes[0].type, Shape::Type::Box);
  EXPECT_EQ(table.shapes[0].box_size, Vec3(1.2, 1.0, 0.7));
  expectPose(table.shapes[0].pose, Vec3(0.8, 0, 0.35), rotZ(M_PI / 2));

  const CollisionObject& shelf = s.world[1];
  EXPECT_EQ(shelf.id, "shelf");
  ASSERT_EQ(shelf.shapes.size(), 2u);
  EXPECT_EQ(shelf.shapes[0].type, Shape::Type::Box);
  EXPECT_EQ(shelf.shapes[0].box_size, Vec3(0.3, 0.8, 0.02));
  expectPose(shelf.shapes[0].pose, Vec3(0, 0.9, 1.1), Mat3::Identity());
  EXPECT_EQ(shelf.shapes[1].type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(shelf.shapes[1].height, 1.2);
  EXPECT_DOUBLE_EQ(shelf.shapes[1].radius, 0.02);
  expectPose(shelf.shapes[1].pose, Vec3(0, 0.9, 0.6), Mat3::Identity());

  const CollisionObject& lamp = s.world[2];
  ASSERT_EQ(lamp.shapes.size(), 1u);
  EXPECT_EQ(lamp.shapes[0].type, Shape::Type::Sphere);
  EXPECT_DOUBLE_EQ(lamp.shapes[0].radius, 0.1);
  expectPose(lamp.shapes[0].pose, Vec3(1.0, -0.3, 0.9), Mat3::Identity());

  // Support: the rotated table's top face.
  EXPECT_EQ(s.support.id, "table");
  EXPECT_NEAR(s.support.top_z, 0.7, 1e-12);
  EXPECT_NEAR(s.support.min.x(), 0.3, 1e-6);
  EXPECT_NEAR(s.support.max.x(), 1.3, 1e-6);
  EXPECT_NEAR(s.support.min.y(), -0.6, 1e-6);
  EXPECT_NEAR(s.support.max.y(), 0.6, 1e-6);

  // Object.
  EXPECT_EQ(s.object.name, "book");
  EXPECT_EQ(s.object.size, Vec3(0.24, 0.18, 0.03));
  EXPECT_DOUBLE_EQ(s.object.mass_kg, 0.6);
  EXPECT_DOUBLE_EQ(s.object.start.x, 0.7);
  EXPECT_DOUBLE_EQ(s.object.start.y, 0.1);
  EXPECT_DOUBLE_EQ(s.object.start.theta, 0.3);
  EXPECT_EQ(s.object.symmetry, 1);
  expectPose(s.object.grasp, Vec3(0, 0, 0.05), Vec3(1, -1, -1).asDiagonal().toDenseMatrix());

  // Goal.
  expectPose(s.goal.object_pose, Vec3(0, 0.9, 1.2), Mat3::Identity());
  ASSERT_TRUE(s.goal.configuration.has_value());
  EXPECT_EQ(*s.goal.configuration, Eigen::Vector3d(1.5, 0.3, 0.1));

  // Constraint: one surface per edge. Height = top 0.7 + book 0.015 + clearance 0.002.
  ASSERT_EQ(s.constraint.size(), 2u);
  const ConstraintSurface& e0 = s.constraint[0];
  EXPECT_EQ(e0.name, "edge_0");
  // Along +x on the side y = 0.6; the book's centre 0.09 - 0.04 = 0.05 inside.
  expectPose(e0.frame, Vec3(0.4, 0.55, 0.717), Mat3::Identity(), 1e-6);
  EXPECT_EQ(e0.select, (std::array<bool, 6>{false, true, true, true, true, true}));
  EXPECT_NEAR((e0.free_min - Vec3(0.12, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((e0.free_max - Vec3(0.68, 0, 0)).norm(), 0.0, 1e-9);

  const ConstraintSurface& e1 = s.constraint[1];
  EXPECT_EQ(e1.name, "edge_1");
  // Along -y on the side x = 1.3: frame x = -y_world, y = +x_world.
  expectPose(e1.frame, Vec3(1.26, 0.5, 0.717), rotZ(-M_PI / 2), 1e-6);
  EXPECT_NEAR((e1.free_max - Vec3(0.88, 0, 0)).norm(), 0.0, 1e-9);

  ASSERT_EQ(s.allowed_collisions.size(), 2u);
  EXPECT_EQ(s.allowed_collisions[1], std::make_pair(std::string("hand"), std::string("book")));
}

// A drill scene from text: plane constraint, defaults for everything optional.
TEST(ParseScene, PlaneConstraintAndDefaults) {
  const std::string yaml = R"(task: drill
robot: {urdf: tiny_arm.urdf, base_link: mount, tip_link: link3}
world:
  collision_objects:
    - id: bench
      primitives: [{type: box, dimensions: [1.0, 2.0, 0.5]}]
      primitive_poses: [{position: [1, 0, 0.25], orientation: [0, 0, 1, 0]}]
support: bench
object: {size: [0.2, 0.1, 0.3], mass: 1.5, start: {x: 1.2, y: -0.5}, grasp: {}}
goal: {object_pose: {position: [0.5, 0, 1.0]}}
constraint: {type: plane}
)";
  const Scene s = parseScene(yaml, "scenes/drill_7.yaml", kDir + "good");
  EXPECT_EQ(s.name, "drill_7");
  EXPECT_EQ(s.task, TaskType::Drill);
  EXPECT_FALSE(s.robot.home.has_value());
  EXPECT_FALSE(s.goal.configuration.has_value());
  expectPose(s.robot.base_pose, Vec3::Zero(), Mat3::Identity());
  EXPECT_EQ(s.object.name, "object");
  EXPECT_EQ(s.object.symmetry, 1);
  EXPECT_DOUBLE_EQ(s.object.start.theta, 0.0);
  EXPECT_TRUE(s.allowed_collisions.empty());
  // Rotated by pi about z: same footprint x in [0.5, 1.5], y in [-1, 1].
  EXPECT_NEAR(s.support.min.x(), 0.5, 1e-9);
  EXPECT_NEAR(s.support.max.y(), 1.0, 1e-9);
  ASSERT_EQ(s.constraint.size(), 1u);
  const ConstraintSurface& c = s.constraint[0];
  EXPECT_EQ(c.name, "plane");
  // Height = 0.5 + 0.15 + default clearance 0.001.
  expectPose(c.frame, Vec3(1.0, 0.0, 0.651), Mat3::Identity(), 1e-9);
  EXPECT_EQ(c.select, (std::array<bool, 6>{false, false, true, true, true, false}));
  EXPECT_NEAR((c.free_min - Vec3(-0.5, -1.0, -M_PI)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.free_max - Vec3(0.5, 1.0, M_PI)).norm(), 0.0, 1e-9);
}

// The plane's free x, y bounds inset by `margin`; margin is refused for edges and when it
// leaves no room.
TEST(ParseScene, PlaneMargin) {
  const std::string head = R"(task: drill
robot: {urdf: tiny_arm.urdf, base_link: mount, tip_link: link3}
world:
  collision_objects:
    - id: bench
      primitives: [{type: box, dimensions: [1.0, 2.0, 0.5]}]
      primitive_poses: [{position: [1, 0, 0.25]}]
support: bench
object: {size: [0.2, 0.1, 0.3], mass: 1.5, start: {x: 1.2, y: -0.5}, grasp: {}}
goal: {object_pose: {position: [0.5, 0, 1.0]}}
)";
  const Scene s =
      parseScene(head + "constraint: {type: plane, margin: 0.1}\n", "d.yaml", kDir + "good");
  EXPECT_NEAR((s.constraint[0].free_min - Vec3(-0.4, -0.9, -M_PI)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.constraint[0].free_max - Vec3(0.4, 0.9, M_PI)).norm(), 0.0, 1e-9);
  EXPECT_THROW(
      parseScene(head + "constraint: {type: plane, margin: 0.5}\n", "d.yaml", kDir + "good"),
      InputError);
  EXPECT_THROW(
      parseScene(head + "constraint: {type: plane, margin: -0.1}\n", "d.yaml", kDir + "good"),
      InputError);
  EXPECT_THROW(parseScene(head + "constraint: {type: edge, margin: 0.1, edges: [{from: [0.5, 1], "
                                 "to: [1.5, 1], overhang: 0.02}]}\n",
                          "d.yaml", kDir + "good"),
               InputError);
}

TEST(ParseScene, GoalApproachIsNormalisedAndMovesTheTransportPose) {
  const std::string yaml = R"(task: drill
robot: {urdf: tiny_arm.urdf, base_link: mount, tip_link: link3}
world: {collision_objects: [{id: bench, primitives: [{type: box, dimensions: [1, 2, 0.5]}],
                             primitive_poses: [{position: [1, 0, 0.25]}]}]}
support: bench
object: {size: [0.2, 0.1, 0.3], mass: 1.5, start: {x: 1.2, y: -0.5}, grasp: {}}
goal: {object_pose: {position: [0.5, 0, 1.0]}, approach: {direction: [0, 3, 4], distance: 0.1}}
constraint: {type: plane}
)";
  const Scene s = parseScene(yaml, "scenes/drill_8.yaml", kDir + "good");
  ASSERT_TRUE(s.goal.approach.has_value());
  EXPECT_NEAR((s.goal.approach->direction - Vec3(0, 0.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.goal.approach->distance_m, 0.1);
  expectPose(s.goal.transportPose(), Vec3(0.5, 0.06, 1.08), Mat3::Identity(), 1e-12);
  expectPose(s.goal.object_pose, Vec3(0.5, 0, 1.0), Mat3::Identity(), 1e-12);
}

// A scene for tests/scene/good/mobile_arm.urdf (root base_link; torso fixed to it, raised by
// 0.4 and turned by 90 degrees; laser fixed to base_link; the arm behind the joint shoulder),
// the world's objects after the support given by `world_rest` (lines of the world map).
std::string mobileScene(const std::string& robot, const std::string& world_rest) {
  return "task: drill\nrobot: " + robot + R"(
world:
)" + world_rest +
         R"(
support: table
object: {size: [0.2, 0.1, 0.03], mass: 0.5, start: {x: 2, y: 2}, grasp: {}}
goal: {object_pose: {position: [1.5, 2, 1.0]}}
constraint: {type: plane}
)";
}

const char* const kTable = R"(    - id: table
      primitives: [{type: box, dimensions: [1, 1, 0.7]}]
      primitive_poses: [{position: [2, 2, 0.35]}]
)";

// The world of a scene that includes `file`, placed by an offset at `position` turned by 90
// degrees about z, beside the inline table.
std::string includedWorld(const std::string& file, const std::string& position) {
  return "  file: " + file + "\n  offset: {position: " + position +
         ", orientation: [0, 0, 0.7071068, 0.7071068]}\n  collision_objects:\n" +
         std::string(kTable);
}

// The robot at (1, 2, 0), turned by 90 degrees about z; the chain from base_link.
const char* const kMobileRobot =
    "{urdf: mobile_arm.urdf, base_link: base_link, tip_link: tool,\n"
    "        base_pose: {position: [1, 2, 0], orientation: [0, 0, 0.7071068, 0.7071068]}}";

const CollisionObject& objectById(const Scene& s, const std::string& id) {
  for (const auto& c : s.world) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no object " + id);
}

// An object of a MotionBenchMaker problem set pasted into a scene as it is: frame_id
// base_link, the robot's root. MoveIt places it at base_link's pose: here the robot's base
// pose, (1, 2, 0) turned by 90 degrees. By hand: Rz(90) (0.7, -0.2, 0.8) = (0.2, 0.7, 0.8),
// plus (1, 2, 0): (1.2, 2.7, 0.8); orientation Rz(90) Rz(45) = Rz(135). A SolidPrimitive
// CYLINDER's dimensions are [height, radius].
TEST(ParseScene, MotionBenchMakerObjectInTheRobotsBaseLink) {
  const std::string world = std::string("  collision_objects:\n") + kTable + R"(    - header:
        seq: 0
        stamp: {secs: 0, nsecs: 0}
        frame_id: base_link
      id: Can1
      type: {key: '', db: ''}
      primitives:
        - type: 3
          dimensions: [0.12, 0.04]
      primitive_poses:
        - position: {x: 0.7, y: -0.2, z: 0.8}
          orientation: {x: 0, y: 0, z: 0.3826834, w: 0.9238795}
      meshes: []
      mesh_poses: []
      planes: []
      plane_poses: []
      subframe_names: []
      subframe_poses: []
      operation: 0
)";
  const Scene s = parseScene(mobileScene(kMobileRobot, world), "mbm.yaml", kDir + "good");
  const CollisionObject& can = objectById(s, "Can1");
  ASSERT_EQ(can.shapes.size(), 1u);
  EXPECT_EQ(can.shapes[0].type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(can.shapes[0].height, 0.12);
  EXPECT_DOUBLE_EQ(can.shapes[0].radius, 0.04);
  expectPose(can.shapes[0].pose, Vec3(1.2, 2.7, 0.8), rotZ(3 * M_PI / 4), 1e-6);
  // The support is in the world frame, unmoved.
  expectPose(objectById(s, "table").shapes[0].pose, Vec3(2, 2, 0.35), Mat3::Identity());
}

// A lamp base as a closed mesh cube of 0.1 m, inline in MoveIt's .scene text and in a planning
// scene's YAML, and in the YAML a shade from an STL file on world.package_path, scaled and
// turned: shapes of type mesh with the file's triangles at their poses.
TEST(ParseScene, MeshesInlineAndFromFilesInBothFormats) {
  for (const std::string file : {"worlds/mesh_lamp.scene", "worlds/mesh_lamp.yaml"}) {
    const std::string world = "  file: " + file +
                              "\n  package_path: [worlds/packages]\n  collision_objects:\n" +
                              std::string(kTable);
    const Scene s = parseScene(mobileScene(kMobileRobot, world), "m.yaml", kDir + "good");
    const CollisionObject& lamp = objectById(s, "lamp");
    ASSERT_GE(lamp.shapes.size(), 1u) << file;
    const Shape& base = lamp.shapes[0];
    ASSERT_EQ(base.type, Shape::Type::Mesh) << file;
    EXPECT_EQ(base.mesh->vertices.size(), 8u);
    EXPECT_EQ(base.mesh->triangles.size(), 12u);
    EXPECT_TRUE(base.mesh->closed);
    expectPose(base.pose, Vec3(1, -0.3, 0.85), Mat3::Identity(), 1e-12);
    EXPECT_NEAR(signedDistance(base, Vec3(1, -0.3, 0.85)), -0.05, 1e-12);
    EXPECT_NEAR(signedDistance(base, Vec3(1.2, -0.3, 0.85)), 0.15, 1e-12);
    if (file.find(".yaml") == std::string::npos) continue;
    ASSERT_EQ(lamp.shapes.size(), 2u);
    const Shape& shade = lamp.shapes[1];
    ASSERT_EQ(shade.type, Shape::Type::Mesh);
    EXPECT_EQ(shade.mesh->triangles.size(), 12u);
    EXPECT_TRUE(shade.mesh->closed);  // the STL's repeated corners joined
    EXPECT_LT((shade.mesh->box.sizes() - Vec3(0.2, 0.1, 0.05)).norm(), 1e-6);
    expectPose(shade.pose, Vec3(1, -0.3, 1.0), rotZ(M_PI / 2), 1e-6);
    // Turned by 90 degrees: its 0.2 m side along world y.
    EXPECT_NEAR(signedDistance(shade, Vec3(1, -0.3 + 0.15, 1.0)), 0.05, 1e-6);
  }
}

// The book scene of tests/scene/good/book.yaml with its table axis-aligned, every pose of it
// (table, obstacles, robot base, start, goal, hand-entered edges) turned about the world's z
// axis by psi.
std::string turnedBook(double psi) {
  const Mat3 R = rotZ(psi);
  std::ostringstream s;
  s.precision(17);
  const auto p3 = [&](double x, double y, double z) {
    const Vec3 p = R * Vec3(x, y, z);
    std::ostringstream o;
    o.precision(17);
    o << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
    return o.str();
  };
  const auto p2 = [&](double x, double y) {
    const Vec3 p = R * Vec3(x, y, 0);
    std::ostringstream o;
    o.precision(17);
    o << "[" << p.x() << ", " << p.y() << "]";
    return o.str();
  };
  const auto yaw = [&](double a) {
    std::ostringstream o;
    o.precision(17);
    o << "[0, 0, " << std::sin((a + psi) / 2) << ", " << std::cos((a + psi) / 2) << "]";
    return o.str();
  };
  const Vec3 start = R * Vec3(0.7, 0.1, 0);
  s << "name: turned\ntask: book\nrobot:\n  urdf: tiny_arm.urdf\n  base_link: base\n"
    << "  tip_link: hand\n  home: [0.1, -0.2, 0.05]\n"
    << "  base_pose: {position: " << p3(0, 0, 0.1) << ", orientation: " << yaw(0) << "}\n"
    << "world:\n  collision_objects:\n"
    << "    - id: table\n      primitives: [{type: box, dimensions: [1.2, 1.0, 0.7]}]\n"
    << "      primitive_poses: [{position: " << p3(0.8, 0, 0.35) << ", orientation: " << yaw(0)
    << "}]\n"
    << "    - id: lamp\n      primitives: [{type: sphere, dimensions: [0.1]}]\n"
    << "      primitive_poses: [{position: " << p3(1.0, -0.3, 0.9) << ", orientation: " << yaw(0)
    << "}]\n"
    << "    - id: box\n      primitives: [{type: box, dimensions: [0.1, 0.2, 0.1]}]\n"
    << "      primitive_poses: [{position: " << p3(0.6, 0.3, 0.8) << ", orientation: " << yaw(0.2)
    << "}]\n"
    << "support: table\nobject:\n  name: book\n  size: [0.24, 0.18, 0.03]\n  mass: 0.6\n"
    << "  start: {x: " << start.x() << ", y: " << start.y() << ", theta: " << 0.3 + psi << "}\n"
    << "  grasp: {position: [0, 0, 0.05], orientation: [1, 0, 0, 0]}\n"
    << "goal:\n  object_pose: {position: " << p3(0.0, 0.9, 1.2) << ", orientation: " << yaw(0)
    << "}\n"
    << "constraint:\n  type: edge\n  edges:\n"
    << "    - {from: " << p2(0.4, 0.5) << ", to: " << p2(1.2, 0.5) << ", overhang: 0.04}\n"
    << "    - {from: " << p2(1.4, 0.4) << ", to: " << p2(1.4, -0.4) << ", overhang: 0.05}\n";
  return s.str();
}

// A support turned by any yaw: the scene is read into the support's frame, where it is the
// scene of the unturned table (every pose the same within 1e-9), and Scene::frame is the turn.
TEST(ParseScene, ASupportTurnedByAnyYawIsTheSameSceneInItsFrame) {
  const Scene a = parseScene(turnedBook(0.0), "turned.yaml", kDir + "good");
  EXPECT_TRUE(a.frame.isApprox(Iso3::Identity(), 1e-15));
  for (const double psi : {0.3, -0.6, 0.3 + 2 * M_PI}) {
    SCOPED_TRACE(psi);
    const Scene b = parseScene(turnedBook(psi), "turned.yaml", kDir + "good");
    expectPose(b.frame, Vec3::Zero(), rotZ(psi));
    expectPose(b.robot.base_pose, a.robot.base_pose.translation(), a.robot.base_pose.linear());
    ASSERT_EQ(b.world.size(), a.world.size());
    for (std::size_t i = 0; i < a.world.size(); ++i) {
      ASSERT_EQ(b.world[i].shapes.size(), a.world[i].shapes.size());
      for (std::size_t k = 0; k < a.world[i].shapes.size(); ++k) {
        const Iso3& T = a.world[i].shapes[k].pose;
        expectPose(b.world[i].shapes[k].pose, T.translation(), T.linear());
      }
    }
    EXPECT_NEAR(b.support.top_z, a.support.top_z, 1e-9);
    EXPECT_LT((b.support.min - a.support.min).norm(), 1e-9);
    EXPECT_LT((b.support.max - a.support.max).norm(), 1e-9);
    EXPECT_NEAR(b.object.start.x, a.object.start.x, 1e-9);
    EXPECT_NEAR(b.object.start.y, a.object.start.y, 1e-9);
    EXPECT_NEAR(b.object.start.theta, a.object.start.theta, 1e-9);
    expectPose(b.goal.object_pose, a.goal.object_pose.translation(), a.goal.object_pose.linear());
    ASSERT_EQ(b.constraint.size(), a.constraint.size());
    for (std::size_t i = 0; i < a.constraint.size(); ++i) {
      expectPose(b.constraint[i].frame, a.constraint[i].frame.translation(),
                 a.constraint[i].frame.linear());
      EXPECT_LT((b.constraint[i].free_min - a.constraint[i].free_min).norm(), 1e-9);
      EXPECT_LT((b.constraint[i].free_max - a.constraint[i].free_max).norm(), 1e-9);
    }
  }
}

// The same object and one in the fixed link torso, from a MotionBenchMaker-style file beside
// the scene's own table, then the whole file placed by an offset.
TEST(ParseScene, IncludedPlanningSceneYaml) {
  const std::string world =
      "  file: worlds/clutter_mbm.yaml\n  collision_objects:\n" + std::string(kTable);
  const Scene s = parseScene(mobileScene(kMobileRobot, world), "mbm.yaml", kDir + "good");
  ASSERT_EQ(s.world.size(), 3u);
  EXPECT_EQ(s.world[0].id, "Can1");  // the included objects first
  EXPECT_EQ(s.world[1].id, "tray");
  EXPECT_EQ(s.world[2].id, "table");
  expectPose(s.world[0].shapes[0].pose, Vec3(1.2, 2.7, 0.8), rotZ(3 * M_PI / 4), 1e-6);
  // torso in base_link: (0.05, 0, 0.4), Rz(90). The box at (0.1, 0.2, 0) in torso is at
  // (0.05, 0, 0.4) + Rz(90) (0.1, 0.2, 0) = (-0.15, 0.1, 0.4) in base_link, and in the world
  // at (1, 2, 0) + Rz(90) (-0.15, 0.1, 0.4) = (0.9, 1.85, 0.4), turned by 90 + 90 degrees.
  const Shape& tray = s.world[1].shapes[0];
  EXPECT_EQ(tray.type, Shape::Type::Box);
  EXPECT_EQ(tray.box_size, Vec3(0.3, 0.2, 0.02));
  expectPose(tray.pose, Vec3(0.9, 1.85, 0.4), rotZ(M_PI), 1e-6);

  // offset (0, 0, 0.5), Rz(90): Rz(90) (1.2, 2.7, 0.8) + (0, 0, 0.5) = (-2.7, 1.2, 1.3).
  const std::string moved = includedWorld("worlds/clutter_mbm.yaml", "[0, 0, 0.5]");
  const Scene m = parseScene(mobileScene(kMobileRobot, moved), "mbm.yaml", kDir + "good");
  expectPose(m.world[0].shapes[0].pose, Vec3(-2.7, 1.2, 1.3), rotZ(5 * M_PI / 4), 1e-6);
  expectPose(m.world[2].shapes[0].pose, Vec3(2, 2, 0.35), Mat3::Identity());  // not moved
}

// frame_id of links reached from the chain's base (here torso) up and down through fixed
// joints; a link behind a movable joint and an unknown link are refused, naming them.
TEST(ParseScene, FrameIdOfLinksFixedToTheChainBase) {
  const std::string robot = "{urdf: mobile_arm.urdf, base_link: torso, tip_link: tool}";
  auto scene = [&](const std::string& frame) {
    return mobileScene(robot, "  collision_objects:\n" + std::string(kTable) +
                                  "    - id: thing\n      header: {frame_id: " + frame +
                                  "}\n      primitives: [{type: sphere, dimensions: [0.1]}]\n"
                                  "      primitive_poses: [{}]\n");
  };
  // laser in torso = (base_link <- torso)^-1 (base_link <- laser)
  //   = Rz(-90) T(-0.05, 0, -0.4) T(0.2, 0, 0.1) Rz(180) = T(Rz(-90) (0.15, 0, -0.3)) Rz(90)
  //   = T(0, -0.15, -0.3) Rz(90).
  const Scene laser = parseScene(scene("laser"), "f.yaml", kDir + "good");
  expectPose(objectById(laser, "thing").shapes[0].pose, Vec3(0, -0.15, -0.3), rotZ(M_PI / 2),
             1e-12);
  // base_link in torso: Rz(-90) (-0.05, 0, -0.4) = (0, 0.05, -0.4), Rz(-90).
  const Scene root = parseScene(scene("base_link"), "f.yaml", kDir + "good");
  expectPose(objectById(root, "thing").shapes[0].pose, Vec3(0, 0.05, -0.4), rotZ(-M_PI / 2), 1e-12);
  const Scene self = parseScene(scene("torso"), "f.yaml", kDir + "good");
  expectPose(objectById(self, "thing").shapes[0].pose, Vec3::Zero(), Mat3::Identity());

  const std::string expected =
      "f.yaml:9:26: world.collision_objects[1].header.frame_id: expected world, an empty "
      "frame_id or a link of the URDF fixed to robot.base_link, got ";
  for (const std::string link : {"upper_arm", "forearm", "tool"}) {
    try {
      parseScene(scene(link), "f.yaml", kDir + "good");
      ADD_FAILURE() << link << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected + link + " (\"" + link +
                                           "\" moves with the joint \"shoulder\" between it "
                                           "and \"torso\")");
    }
  }
  try {
    parseScene(scene("map"), "f.yaml", kDir + "good");
    ADD_FAILURE() << "map accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              expected +
                  "map (no link \"map\" in mobile_arm.urdf; a world file's own frame names are "
                  "mapped onto the robot's by world.frames, e.g. frames: {map: torso})");
  }
}

// world.frames: a world file's frame names read as the robot's. A mapped name goes before a
// link of the same name; targets are checked where they are written, and do not chain.
TEST(ParseScene, FrameAliasesMapAWorldsFramesOntoTheRobots) {
  const std::string robot = "{urdf: mobile_arm.urdf, base_link: torso, tip_link: tool}";
  auto scene = [&](const std::string& frames, const std::string& frame) {
    return mobileScene(robot, "  frames: " + frames + "\n  collision_objects:\n" +
                                  std::string(kTable) +
                                  "    - id: thing\n      header: {frame_id: " + frame +
                                  "}\n      primitives: [{type: sphere, dimensions: [0.1]}]\n"
                                  "      primitive_poses: [{}]\n");
  };
  // As in FrameIdOfLinksFixedToTheChainBase: laser in torso is T(0, -0.15, -0.3) Rz(90).
  const Scene odom =
      parseScene(scene("{odom: laser, map: world}", "odom"), "f.yaml", kDir + "good");
  expectPose(objectById(odom, "thing").shapes[0].pose, Vec3(0, -0.15, -0.3), rotZ(M_PI / 2), 1e-12);
  const Scene map = parseScene(scene("{odom: laser, map: world}", "map"), "f.yaml", kDir + "good");
  expectPose(objectById(map, "thing").shapes[0].pose, Vec3::Zero(), Mat3::Identity());
  // base_link is a link of the URDF (in torso at (0, 0.05, -0.4)); mapped, it is torso.
  const Scene root = parseScene(scene("{base_link: torso}", "base_link"), "f.yaml", kDir + "good");
  expectPose(objectById(root, "thing").shapes[0].pose, Vec3::Zero(), Mat3::Identity());
  // An unmapped name still reads as the URDF's link.
  const Scene laser = parseScene(scene("{odom: torso}", "laser"), "f.yaml", kDir + "good");
  expectPose(objectById(laser, "thing").shapes[0].pose, Vec3(0, -0.15, -0.3), rotZ(M_PI / 2),
             1e-12);

  auto refusal = [&](const std::string& frames) {
    try {
      parseScene(scene(frames, "a"), "f.yaml", kDir + "good");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string target =
      ": world.frames.a: expected world, an empty frame_id or a link of the URDF fixed to "
      "robot.base_link, got ";
  EXPECT_EQ(refusal("{a: b, b: a}"),
            "f.yaml:4:15" + target +
                "b (no link \"b\" in mobile_arm.urdf; a world file's own frame names are mapped "
                "onto the robot's by world.frames, e.g. frames: {b: torso}) (aliases do not chain: "
                "\"b\" is itself a name of world.frames)");
  EXPECT_EQ(refusal("{a: forearm}"),
            "f.yaml:4:15" + target +
                "forearm (\"forearm\" moves with the joint \"shoulder\" between it and \"torso\")");
  EXPECT_EQ(refusal("[base_link]"),
            "f.yaml:4:11: world.frames: expected a map from a world file's frame names to the "
            "robot's, got [base_link]");
}

// A MoveIt .scene file in the newer format (object poses, subframes), placed by an offset,
// beside an inline object. By hand, file frame: the mug's cylinder at (0.5, 0.2, 0.1) +
// Rz(90) (0, 0, 0.06) = (0.5, 0.2, 0.16), its handle at (0.5, 0.2, 0.1) + Rz(90) (0.05, 0,
// 0.06) = (0.5, 0.25, 0.16), both Rz(90); the ball at (-0.2, 0, 0.3). Offset T(1, 0, 0.7)
// Rz(90): (x, y, z) -> (1 - y, x, z + 0.7).
TEST(ParseScene, IncludedMoveItSceneWithOffset) {
  const std::string world = includedWorld("worlds/clutter.scene", "[1, 0, 0.7]");
  const Scene s = parseScene(mobileScene(kMobileRobot, world), "s.yaml", kDir + "good");
  ASSERT_EQ(s.world.size(), 3u);
  const CollisionObject& mug = s.world[0];
  EXPECT_EQ(mug.id, "mug");
  ASSERT_EQ(mug.shapes.size(), 2u);
  EXPECT_EQ(mug.shapes[0].type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(mug.shapes[0].radius, 0.04);  // the text's "radius length"
  EXPECT_DOUBLE_EQ(mug.shapes[0].height, 0.12);
  expectPose(mug.shapes[0].pose, Vec3(0.8, 0.5, 0.86), rotZ(M_PI), 1e-6);
  EXPECT_EQ(mug.shapes[1].type, Shape::Type::Box);
  EXPECT_EQ(mug.shapes[1].box_size, Vec3(0.02, 0.05, 0.08));
  expectPose(mug.shapes[1].pose, Vec3(0.75, 0.5, 0.86), rotZ(M_PI), 1e-6);
  const CollisionObject& ball = s.world[1];
  EXPECT_EQ(ball.id, "ball on a stand");
  EXPECT_EQ(ball.shapes[0].type, Shape::Type::Sphere);
  EXPECT_DOUBLE_EQ(ball.shapes[0].radius, 0.05);
  expectPose(ball.shapes[0].pose, Vec3(1, -0.2, 1.0), rotZ(M_PI / 2), 1e-6);
  EXPECT_EQ(s.world[2].id, "table");
}

// The older .scene format (no object pose, no subframes): shape poses in the world.
TEST(ParseScene, IncludedMoveItSceneOlderFormat) {
  const std::string world =
      "  file: worlds/clutter_old.scene\n  collision_objects:\n" + std::string(kTable);
  const Scene s = parseScene(mobileScene(kMobileRobot, world), "s.yaml", kDir + "good");
  ASSERT_EQ(s.world.size(), 3u);
  EXPECT_EQ(s.world[0].id, "crate");
  EXPECT_EQ(s.world[0].shapes[0].box_size, Vec3(0.4, 0.3, 0.2));
  expectPose(s.world[0].shapes[0].pose, Vec3(1, -0.5, 0.1), rotZ(M_PI / 4), 1e-6);
  EXPECT_EQ(s.world[1].id, "pipe");
  EXPECT_DOUBLE_EQ(s.world[1].shapes[0].radius, 0.03);
  EXPECT_DOUBLE_EQ(s.world[1].shapes[0].height, 0.5);
  expectPose(s.world[1].shapes[0].pose, Vec3(0, 0.6, 0.25),
             Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix(), 1e-6);
}

// A world made of an included file alone.
TEST(ParseScene, WorldFromAFileAlone) {
  const std::string yaml = R"(task: drill
robot: {urdf: tiny_arm.urdf, base_link: mount, tip_link: link3}
world: {file: worlds/clutter_old.scene}
support: crate
object: {size: [0.1, 0.1, 0.1], mass: 1.0, start: {x: 1, y: -0.5}, grasp: {}}
goal: {object_pose: {position: [0.5, 0, 1.0]}}
constraint: {type: plane}
)";
  // The crate is turned by a yaw that is not a multiple of 90 degrees: the scene is in its frame.
  EXPECT_FALSE(parseScene(yaml, "alone.yaml", kDir + "good").frame.isApprox(Iso3::Identity()));
  std::string straight = yaml;
  straight.replace(straight.find("support: crate"), 14, "support: pipe");
  try {
    parseScene(straight, "alone.yaml", kDir + "good");
    FAIL() << "a cylinder as support";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "alone.yaml:4:10: support: expected the id of a collision object made of one box, "
              "got pipe (it has a cylinder)");
  }
}

TEST(UrdfChain, CountsMovableJointsBetweenLinks) {
  const std::string urdf = kDir + "good/tiny_arm.urdf";
  EXPECT_EQ(urdfChainJointNames(urdf, "base", "hand"),
            (std::vector<std::string>{"shoulder", "elbow", "slide"}));
  EXPECT_EQ(urdfChainJointNames(urdf, "link1", "link3"),
            (std::vector<std::string>{"elbow", "slide"}));
  EXPECT_TRUE(urdfChainJointNames(urdf, "hand", "hand").empty());
  const UrdfChain c = urdfChain(urdf, "link2", "camera");
  EXPECT_EQ(c.status, UrdfChain::Status::TipNotBelowBase);
  EXPECT_EQ(c.message, "\"camera\" is not below \"link2\"");
  EXPECT_EQ(c.links.size(), 7u);
  EXPECT_EQ(urdfChain(urdf, "nope", "hand").status, UrdfChain::Status::NoBaseLink);
  EXPECT_EQ(urdfChain(urdf, "base", "nope").status, UrdfChain::Status::NoTipLink);
  EXPECT_EQ(urdfChain(kDir + "good/missing.urdf", "a", "b").status, UrdfChain::Status::Unreadable);
  EXPECT_THROW(urdfChainJointNames(urdf, "base", "nope"), InputError);
}

// The run keys' scene hash covers the scene file's and the URDF's bytes: an edit of either
// (a moved start, a changed link) gives another hash, the same bytes the same one.
TEST(LoadScene, ContentHashOfSceneAndUrdf) {
  const std::string dir = ::testing::TempDir() + "pgb_loader_content_hash";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto copy = [&](const std::string& from, const std::string& to,
                        const std::string& find = "", const std::string& replace = "") {
    std::ifstream in(from, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    if (!find.empty()) {
      ASSERT_NE(t.find(find), std::string::npos) << find;
      t.replace(t.find(find), find.size(), replace);
    }
    std::ofstream(dir + "/" + to, std::ios::binary) << t;
  };
  copy(kDir + "good/book.yaml", "book.yaml");
  copy(kDir + "good/tiny_arm.urdf", "tiny_arm.urdf");
  const Scene a = loadScene(dir + "/book.yaml");
  EXPECT_EQ(a.file_hash, loadScene(kDir + "good/book.yaml").file_hash);
  EXPECT_EQ(a.contentHash(), loadScene(kDir + "good/book.yaml").contentHash());
  EXPECT_EQ(a.contentHash().size(), 16u);
  std::ifstream urdf(kDir + "good/tiny_arm.urdf", std::ios::binary);
  std::ostringstream urdf_text;
  urdf_text << urdf.rdbuf();
  EXPECT_EQ(a.urdf_hash, stableHash(urdf_text.str()));

  copy(kDir + "good/book.yaml", "book.yaml", "start: {x: 0.7", "start: {x: 0.71");
  const Scene moved = loadScene(dir + "/book.yaml");
  EXPECT_NE(moved.file_hash, a.file_hash);
  EXPECT_EQ(moved.urdf_hash, a.urdf_hash);
  EXPECT_NE(moved.contentHash(), a.contentHash());

  copy(kDir + "good/book.yaml", "book.yaml");
  copy(kDir + "good/tiny_arm.urdf", "tiny_arm.urdf", "<robot", "<!-- edited -->\n<robot");
  const Scene edited_urdf = loadScene(dir + "/book.yaml");
  EXPECT_EQ(edited_urdf.file_hash, a.file_hash);
  EXPECT_NE(edited_urdf.urdf_hash, a.urdf_hash);
  EXPECT_NE(edited_urdf.contentHash(), a.contentHash());
  std::filesystem::remove_all(dir);
}

// A pair given again adds nothing: kept once, where it first appears (a long list of repeats
// costs no memory beyond the file's).
TEST(LoadScene, RepeatedAllowedPairsAreKeptOnce) {
  std::ifstream in(kDir + "good/book.yaml", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const std::string list = "allowed_collisions: [[book, table], [hand, book]]";
  ASSERT_NE(t.find(list), std::string::npos);
  std::string many = "allowed_collisions:\n";
  for (int i = 0; i < 1000; ++i) many += "  - [hand, book]\n  - [book, table]\n  - [table, book]\n";
  t.replace(t.find(list), list.size(), many);
  const Scene s = parseScene(t, "many.yaml", kDir + "good");
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(s.allowed_collisions,
            (std::vector<P>{P("hand", "book"), P("book", "table"), P("table", "book")}));
}

TEST(LoadScene, MissingFile) {
  try {
    loadScene(kDir + "no_such_scene.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (kDir + "no_such_scene.yaml: expected a regular file, got nothing (no "
                                   "such file)")
                               .c_str());
  }
}

}  // namespace
}  // namespace pgb
