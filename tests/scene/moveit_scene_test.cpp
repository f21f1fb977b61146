// MoveIt's .scene text format (scene/moveit_scene.h): both versions of the format, the
// cylinder's "radius length" order, poses composed as MoveIt composes them, and every error
// with its line, column and key.
#include "scene/moveit_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "core/error.h"

namespace pgb {
namespace {

void expectPose(const Iso3& T, const Vec3& p, const Mat3& R, double tol = 1e-6) {
  EXPECT_NEAR((T.translation() - p).norm(), 0.0, tol) << T.translation().transpose();
  EXPECT_NEAR((T.linear() - R).norm(), 0.0, 1e-6) << T.linear();
}

Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// What PlanningScene::saveGeometryToStream writes since object poses and subframes were
// added (MoveIt 1 Noetic, MoveIt 2): an object pose after the id, shape poses relative to it.
TEST(MoveItScene, NewerFormatComposesObjectAndShapePoses) {
  const std::string text =
      "kitchen\n"
      "* bottle\n"
      "1 2 0.5\n"
      "0 0 0.7071068 0.7071068\n"
      "2\n"
      "cylinder\n"
      "0.035 0.26\n"
      "0 0 0.13\n"
      "0 0 0 1\n"
      "0 0 0 0\n"
      "sphere\n"
      "0.02\n"
      "0.1 0 0.3\n"
      "0 0 0 1\n"
      "1 1 1 1\n"
      "1\n"
      "cap\n"
      "0 0 0.26\n"
      "0 0 0 1\n"
      ".\n";
  const MoveItScene s = parseMoveItScene(text, "k.scene");
  EXPECT_EQ(s.name, "kitchen");
  EXPECT_TRUE(s.pose_lines);
  ASSERT_EQ(s.objects.size(), 1u);
  const MoveItSceneObject& b = s.objects[0];
  EXPECT_EQ(b.id, "bottle");
  EXPECT_EQ(b.line, 2);
  expectPose(b.pose, Vec3(1, 2, 0.5), rotZ(M_PI / 2));
  ASSERT_EQ(b.shapes.size(), 2u);
  // Cylinder: radius 0.035, length 0.26 (the text's order); at (1, 2, 0.5) + (0, 0, 0.13).
  EXPECT_EQ(b.shapes[0].type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(b.shapes[0].radius, 0.035);
  EXPECT_DOUBLE_EQ(b.shapes[0].height, 0.26);
  expectPose(b.shapes[0].pose, Vec3(1, 2, 0.63), rotZ(M_PI / 2));
  // Sphere at (1, 2, 0.5) + Rz(90) (0.1, 0, 0.3) = (1, 2.1, 0.8).
  EXPECT_EQ(b.shapes[1].type, Shape::Type::Sphere);
  EXPECT_DOUBLE_EQ(b.shapes[1].radius, 0.02);
  expectPose(b.shapes[1].pose, Vec3(1, 2.1, 0.8), rotZ(M_PI / 2));
}

// The older format (MoveIt 1 before Noetic): no object pose, no subframes; shape poses in the
// scene's frame. Values may spread over lines as MoveIt's stream reading allows; ids may hold
// spaces; CRLF line ends are accepted.
TEST(MoveItScene, OlderFormatAndLayout) {
  const std::string text =
      "(noname)+\r\n"
      "* big box\r\n"
      "1\r\n"
      "box\r\n"
      "0.4 0.3\r\n"
      "0.2\r\n"
      "1 -0.5 0.1 0 0 0.3826834 0.9238795\r\n"
      "0 0 0 0\r\n"
      "* pipe\r\n"
      "1\r\n"
      "cylinder\r\n"
      "0.03 0.5\r\n"
      "0 0.6 0.25\r\n"
      "0.7071068 0 0 0.7071068\r\n"
      "0.5 0.5 0.5 1\r\n"
      ".\r\n";
  const MoveItScene s = parseMoveItScene(text, "old.scene");
  EXPECT_FALSE(s.pose_lines);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].id, "big box");
  EXPECT_EQ(s.objects[0].shapes[0].box_size, Vec3(0.4, 0.3, 0.2));
  expectPose(s.objects[0].shapes[0].pose, Vec3(1, -0.5, 0.1), rotZ(M_PI / 4));
  EXPECT_EQ(s.objects[1].id, "pipe");
  EXPECT_EQ(s.objects[1].line, 9);
  EXPECT_DOUBLE_EQ(s.objects[1].shapes[0].radius, 0.03);
  EXPECT_DOUBLE_EQ(s.objects[1].shapes[0].height, 0.5);
  expectPose(s.objects[1].shapes[0].pose, Vec3(0, 0.6, 0.25),
             Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix());
}

TEST(MoveItScene, EmptySceneHasNoObjects) {
  const MoveItScene s = parseMoveItScene("nothing here\n.\n", "e.scene");
  EXPECT_EQ(s.name, "nothing here");
  EXPECT_TRUE(s.objects.empty());
}

struct BadText {
  const char* name;
  const char* text;
  const char* message;
};

void PrintTo(const BadText& c, std::ostream* os) { *os << c.name; }

// clang-format off
const BadText kBad[] = {
    {"cylinder_zero_length", "s\n* a\n1\ncylinder\n0.05 0\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n",
     "b.scene:5:1: collision_objects[0].primitives[0].dimensions: expected 2 positive numbers (radius length) for a cylinder, got 0.05 0"},
    {"box_negative", "s\n* a\n1\nbox\n0.1 -0.2 0.3\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n",
     "b.scene:5:1: collision_objects[0].primitives[0].dimensions: expected 3 positive numbers (x y z) for a box, got 0.1 -0.2 0.3"},
    {"mesh_truncated", "s\n* a\n1\nmesh\n3 1\n",
     "b.scene:6:1: collision_objects[0].primitives[0].vertices[0]: expected a number, got end of file"},
    {"plane", "s\n* a\n1\nplane\n0 0 1 0\n",
     "b.scene:4:1: collision_objects[0].primitives[0].type: expected one of box, sphere, cylinder, mesh, got plane (planes are not supported: obstacles are boxes, spheres, cylinders and meshes)"},
    {"cone", "s\n* a\n1\ncone\n0.1 0.2\n",
     "b.scene:4:1: collision_objects[0].primitives[0].type: expected one of box, sphere, cylinder, mesh, got cone (cones are not supported: obstacles are boxes, spheres, cylinders and meshes)"},
    {"unknown_shape", "s\n* a\n1\ncapsule\n",
     "b.scene:4:1: collision_objects[0].primitives[0].type: expected one of box, sphere, cylinder, mesh, got capsule"},
    {"no_end_marker", "s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n0 0 0 0\n",
     "b.scene:9:1: collision_objects[1]: expected an object marker \"*\" (followed by the object's id) or the end marker \".\", got end of file"},
    {"marker_without_space", "s\n*a\n1\n",
     "b.scene:2:1: collision_objects[0]: expected an object marker \"*\" (followed by the object's id) or the end marker \".\", got *a"},
    {"empty_id", "s\n*\n1\n",
     "b.scene:2:2: collision_objects[0].id: expected an object id after \"*\" on its line, got nothing"},
    {"duplicate_id", "s\n* a\n1\nsphere 0.1 0 0 0 0 0 0 1 0 0 0 0\n*  a\n1\nsphere 0.1 0 0 0 0 0 0 1 0 0 0 0\n.\n",
     "b.scene:5:4: collision_objects[1].id: expected a unique id, got a (already the id of collision_objects[0])"},
    {"no_shapes", "s\n* a\n0\n.\n",
     "b.scene:3:1: collision_objects[0].primitives: expected the number of the object's shapes (1 or more), got 0"},
    {"count_not_integer", "s\n* a\n1.5\n",
     "b.scene:3:1: collision_objects[0].primitives: expected the number of the object's shapes (1 or more), got 1.5"},
    {"nan_position", "s\n* a\n1\nsphere\n0.1\n0 nan 0\n",
     "b.scene:6:3: collision_objects[0].primitive_poses[0].position: expected a finite number, got nan"},
    {"word_for_number", "s\n* a\n1\nsphere\nbig\n",
     "b.scene:5:1: collision_objects[0].primitives[0].dimensions: expected a number, got big"},
    {"unnormalised_quaternion", "s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0.5 0.5\n",
     "b.scene:7:1: collision_objects[0].primitive_poses[0].orientation: expected a unit quaternion x y z w (|norm - 1| <= 0.02), got 0 0 0.5 0.5 (norm 0.707107)"},
    {"short_color", "s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n0 0 0\n",
     "b.scene:9:1: collision_objects[0].primitives[0].color: expected a number, got end of file"},
    {"bad_object_pose", "s\n* a\n0 0 0\n0 0 1\n",
     "b.scene:5:1: collision_objects[0].pose.orientation: expected a number, got end of file"},
    {"subframe_without_pose", "s\n* a\n0 0 0\n0 0 0 1\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n0 0 0 0\n1\ntip\n",
     "b.scene:13:1: collision_objects[0].subframe_poses[0].position: expected a number, got end of file"},
    {"text_after_end", "s\n.\nmore\n",
     "b.scene:3:1: expected nothing after the end marker \".\", got more"},
    {"empty_file", "",
     "b.scene:1:1: collision_objects[0]: expected an object marker \"*\" (followed by the object's id) or the end marker \".\", got end of file"},
};
// clang-format on

class BadMoveItScene : public ::testing::TestWithParam<BadText> {};

TEST_P(BadMoveItScene, FailsWithExactMessage) {
  const BadText& c = GetParam();
  try {
    parseMoveItScene(c.text, "b.scene");
    FAIL() << c.name << " parsed without error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), c.message);
    EXPECT_EQ(e.where().file, "b.scene");
  }
}

std::string badTextName(const ::testing::TestParamInfo<BadText>& p) { return p.param.name; }

INSTANTIATE_TEST_SUITE_P(Texts, BadMoveItScene, ::testing::ValuesIn(kBad), badTextName);

}  // namespace
}  // namespace pgb
