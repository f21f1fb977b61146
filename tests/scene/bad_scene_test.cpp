// Every file in tests/scene/bad/ has exactly one defect; loading it must fail with
// exactly the message listed here (file:line:column: key path: expected ..., got ...).
// tests/scene/bad/worlds/ holds the world files some of them include; a defect in one of
// those is reported in that file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/bad_files.h"
#include "core/error.h"
#include "scene/loader.h"

namespace pgb {
namespace {

const std::string kBadDir = std::string(PGB_SOURCE_DIR) + "/tests/scene/bad/";

// message: what(), with the directory left out; {DIR} stands for it.
using BadCase = test::BadFile;

// clang-format off
const BadCase kCases[] = {
    // Found by the scene loader's fuzz target: yaml-cpp reports empty documents after it
    // without end; the loader looks at the next document only.
    {"anchors_without_end.yaml",
     "anchors_without_end.yaml:1:1: expected a scene (a map of task, robot, world, ...), got null"},
    {"allowed_collision_triple.yaml",
     "allowed_collision_triple.yaml:54:22: allowed_collisions[0]: expected a pair [name, name], got [book, table, hand]"},
    {"allowed_collision_unknown_name.yaml",
     "allowed_collision_unknown_name.yaml:54:44: allowed_collisions[1][1]: expected the id of a collision object, the object's name or a robot link name, got vase"},
    {"approach_negative_distance.yaml",
     "approach_negative_distance.yaml:47:46: goal.approach.distance: expected a positive number (m), got -0.1"},
    {"approach_zero_direction.yaml",
     "approach_zero_direction.yaml:47:25: goal.approach.direction: expected a non-zero direction, got [0, 0, 0]"},
    {"bad_constraint_type.yaml",
     "bad_constraint_type.yaml:49:9: constraint.type: expected one of edge, plane, got line"},
    {"bad_frame_id.yaml",
     "bad_frame_id.yaml:12:26: world.collision_objects[0].header.frame_id: expected world, an empty frame_id or a link of the URDF fixed to robot.base_link, got map (no link \"map\" in tiny_arm.urdf; a world file's own frame names are mapped onto the robot's by world.frames, e.g. frames: {map: base})"},
    {"bad_operation.yaml",
     "bad_operation.yaml:13:18: world.collision_objects[0].operation: expected add (or MoveIt's 0), got remove"},
    {"bad_symmetry.yaml",
     "bad_symmetry.yaml:44:13: object.symmetry: expected 1, 2 or 4, got 3"},
    {"bad_task.yaml",
     "bad_task.yaml:2:7: task: expected one of book, drill, got shelf"},
    {"box_two_dims.yaml",
     "box_two_dims.yaml:17:23: world.collision_objects[0].primitives[0].dimensions: expected 3 positive numbers [x, y, z] for a box, got [1.2, 1.0]"},
    {"broken_urdf.yaml",
     "broken_urdf.yaml:4:9: robot.urdf: expected a readable URDF file, got broken.urdf (urdfdom could not parse {DIR}broken.urdf)"},
    {"cone_primitive.yaml",
     "cone_primitive.yaml:26:17: world.collision_objects[1].primitives[1].type: expected one of box, sphere, cylinder (or MoveIt's 1, 2, 3), got 4"},
    {"cylinder_three_dims.yaml",
     "cylinder_three_dims.yaml:27:23: world.collision_objects[1].primitives[1].dimensions: expected 2 positive numbers [height, radius] for a cylinder, got [1.2, 0.02, 0.02]"},
    {"degenerate_edge.yaml",
     "degenerate_edge.yaml:52:7: constraint.edges[0]: expected an edge whose from and to differ, got {from: [0.4, 0.6], to: [0.4, 0.6], overhang: 0.04}"},
    {"duplicate_key.yaml",
     "duplicate_key.yaml:38:1: support: expected each key once, got it twice"},
    {"duplicate_object_id.yaml",
     "duplicate_object_id.yaml:32:11: world.collision_objects[2].id: expected a unique id, got table (already the id of world.collision_objects[0])"},
    {"edge_off_a_turned_support.yaml",
     "edge_off_a_turned_support.yaml:52:7: constraint.edges[0]: expected an edge along a side of the top face of \"table\" (within 0.01 m; x in [-0.0343146, 1.16569], y in [-1.06569, -0.0656854] in the support's frame, turned by 0.785398 rad; its corners in the world: [0.729289, -0.777817] [1.57782, 0.0707107] [0.870711, 0.777817] [0.0221825, -0.0707107]), got {from: [0.4, 0.6], to: [1.2, 0.6], overhang: 0.04}"},
    {"edge_off_boundary.yaml",
     "edge_off_boundary.yaml:52:7: constraint.edges[0]: expected an edge along a side of the top face of \"table\" (within 0.01 m; x in [0.3, 1.3], y in [-0.6, 0.6]), got {from: [0.4, 0.5], to: [1.2, 0.5], overhang: 0.04}"},
    {"edge_shorter_than_object.yaml",
     "edge_shorter_than_object.yaml:52:7: constraint.edges[0]: expected an edge at least as long as object.size.x = 0.24 m, got {from: [0.4, 0.6], to: [0.5, 0.6], overhang: 0.04} (length 0.1 m)"},
    {"edge_support_on_left.yaml",
     "edge_support_on_left.yaml:52:7: constraint.edges[0]: expected an edge with the support on its right (-y into the support), got {from: [1.2, 0.6], to: [0.4, 0.6], overhang: 0.04} (the support lies on its left: swap from and to)"},
    {"empty.yaml",
     "empty.yaml:1:1: expected a scene (a map of task, robot, world, ...), got null"},
    {"empty_collision_object.yaml",
     "empty_collision_object.yaml:32:5: world.collision_objects[2]: expected a collision object {id, primitives, primitive_poses, ...}, got null"},
    {"frame_behind_joint.yaml",
     "frame_behind_joint.yaml:12:26: world.collision_objects[0].header.frame_id: expected world, an empty frame_id or a link of the URDF fixed to robot.base_link, got camera (\"camera\" moves with the joint \"shoulder\" between it and \"base\")"},
    {"goal_configuration_wrong_length.yaml",
     "goal_configuration_wrong_length.yaml:47:18: goal.configuration: expected a list of 3 joint values (rad), one per movable joint from base_link to tip_link, got [1.5, 0.3, 0.1, 0.0]"},
    {"home_wrong_length.yaml",
     "home_wrong_length.yaml:8:9: robot.home: expected a list of 3 joint values (rad), one per movable joint from base_link to tip_link, got [0.1, -0.2]"},
    {"include_bad_extension.yaml",
     "include_bad_extension.yaml:10:9: world.file: expected a .yaml, .yml (a planning scene's world) or .scene (MoveIt's text format) file, got worlds/lamp.txt"},
    {"include_duplicate_id.yaml",
     "include_duplicate_id.yaml:33:11: world.collision_objects[2].id: expected a unique id, got lamp (already the id of collision_objects[0] in {DIR}worlds/lamp.scene:2)"},
    {"include_missing_file.yaml",
     "include_missing_file.yaml:10:9: world.file: expected a readable .yaml, .yml or .scene file, got worlds/missing.scene (no such file: {DIR}worlds/missing.scene)"},
    {"include_nested.yaml",
     "worlds/nested.yaml:3:9: world.file: expected no file in an included world (includes do not nest), got lamp.scene, in the world included at {DIR}include_nested.yaml:10:9"},
    {"include_scene_error.yaml",
     "worlds/bad_cylinder.scene:12:1: collision_objects[1].primitives[0].dimensions: expected 2 positive numbers (radius length) for a cylinder, got 0.02 0, in the world included at {DIR}include_scene_error.yaml:10:9"},
    {"include_self.yaml",
     "include_self.yaml:2:1: task: expected one of the keys {world, name, robot_model_name, robot_state, fixed_frame_transforms, allowed_collision_matrix, link_padding, link_scale, object_colors, is_diff}, got unknown key task, in the world included at {DIR}include_self.yaml:10:9"},
    {"include_truncated_mesh.yaml",
     "worlds/truncated_mesh.scene:13:1: collision_objects[0].primitives[0].triangles[3]: expected a vertex index in [0, 4), got ., in the world included at {DIR}include_truncated_mesh.yaml:10:9"},
    {"include_yaml_duplicate_id.yaml",
     "worlds/duplicate_ids.yaml:7:11: world.collision_objects[1].id: expected a unique id, got lamp (already the id of world.collision_objects[0]), in the world included at {DIR}include_yaml_duplicate_id.yaml:10:9"},
    {"include_yaml_error.yaml",
     "worlds/bad_primitive.yaml:13:17: world.collision_objects[1].primitives[0].type: expected one of box, sphere, cylinder (or MoveIt's 1, 2, 3), got 4, in the world included at {DIR}include_yaml_error.yaml:10:9"},
    {"inf_value.yaml",
     "inf_value.yaml:36:28: world.collision_objects[2].primitive_poses[0].position[1]: expected a finite number, got -.inf"},
    // 40000 digits: the number check once recursed per character and overflowed the stack.
    {"long_number.yaml",
     "long_number.yaml:41:9: object.mass: expected a finite number, got 111111111111111111111111111111111111111111111111111111111111..."},
    {"mass_not_number.yaml",
     "mass_not_number.yaml:41:9: object.mass: expected a number, got heavy"},
    {"mass_quoted.yaml",
     "mass_quoted.yaml:41:9: object.mass: expected a number, got \"0.6\""},
    {"mesh_index_out_of_range.yaml",
     "mesh_index_out_of_range.yaml:33:85: world.collision_objects[2].meshes[0].triangles[0][2]: expected a vertex index in [0, 3), got 3"},
    {"mesh_nan_vertex.yaml",
     "mesh_nan_vertex.yaml:33:40: world.collision_objects[2].meshes[0].vertices[1][0]: expected a finite number, got .nan"},
    {"mesh_no_triangles.yaml",
     "mesh_no_triangles.yaml:33:77: world.collision_objects[2].meshes[0].triangles: expected a list of 1 or more triangles {vertex_indices: [i, j, k]}, got []"},
    {"mesh_repeated_vertex.yaml",
     "mesh_repeated_vertex.yaml:33:95: world.collision_objects[2].meshes[0].triangles[0].vertex_indices: expected 3 distinct vertex indices, got [0, 2, 0]"},
    {"mesh_resource_missing.yaml",
     "mesh_resource_missing.yaml:33:27: world.collision_objects[2].meshes[0].resource: expected a readable mesh file, got package://no_such_package/meshes/lamp.stl (no package \"no_such_package\" holding meshes/lamp.stl on world.package_path or ROS_PACKAGE_PATH (searched: nothing))"},
    {"mesh_resource_not_a_mesh.yaml",
     "mesh_resource_not_a_mesh.yaml:33:27: world.collision_objects[2].meshes[0].resource: expected a mesh file assimp reads with 1 or more triangles, got worlds/bad_primitive.yaml ({DIR}worlds/bad_primitive.yaml: assimp could not read it: No suitable reader found for the file format of file \"bad_primitive.yaml\".)"},
    {"mesh_without_poses.yaml",
     "mesh_without_poses.yaml:32:7: world.collision_objects[2].mesh_poses: expected a list of poses, one per mesh (required key), got nothing"},
    {"missing_object_size.yaml",
     "missing_object_size.yaml:39:3: object.size: expected 3 positive numbers (required key), got nothing"},
    {"missing_tip_link.yaml",
     "missing_tip_link.yaml:4:3: robot.tip_link: expected a link name (required key), got nothing"},
    {"missing_urdf.yaml",
     "missing_urdf.yaml:4:9: robot.urdf: expected a readable URDF file, got robots/missing.urdf (no such file: {DIR}robots/missing.urdf)"},
    {"nan_value.yaml",
     "nan_value.yaml:41:9: object.mass: expected a finite number, got .nan"},
    // The name names files (seeds/<name>.yaml): seeds without --out wrote outside seeds/.
    {"name_with_slash.yaml",
     "name_with_slash.yaml:1:7: name: expected a name without '/' or control characters (it names files: seeds/<name>.yaml), got ../../x"},
    {"negative_clearance.yaml",
     "negative_clearance.yaml:50:14: constraint.clearance: expected a non-negative number (m), got -0.002"},
    {"negative_dimension.yaml",
     "negative_dimension.yaml:27:23: world.collision_objects[1].primitives[1].dimensions: expected 2 positive numbers [height, radius] for a cylinder, got [1.2, -0.02]"},
    {"negative_mass.yaml",
     "negative_mass.yaml:41:9: object.mass: expected a positive number (kg), got -0.6"},
    {"no_edges.yaml",
     "no_edges.yaml:51:10: constraint.edges: expected a list of 1 or more edges, got []"},
    {"offset_without_file.yaml",
     "offset_without_file.yaml:10:11: world.offset: expected an offset only beside a file (it places the included objects), got {position: [0, 0, 0.1]}"},
    {"overflow_value.yaml",
     "overflow_value.yaml:42:34: object.start.theta: expected a finite number, got 1e999"},
    {"gap_ik_attempts_negative.yaml",
     "gap_ik_attempts_negative.yaml:52:20: constraint.gap_ik_attempts: expected an integer in [0, 10000], got -1"},
    {"overhang_too_large.yaml",
     "overhang_too_large.yaml:53:53: constraint.edges[1].overhang: expected an overhang in (0, object.size.y / 2 = 0.09) m, got 0.1"},
    {"plane_object.yaml",
     "plane_object.yaml:33:15: world.collision_objects[2].planes: expected no planes (an empty list or no key), got [{coef: [0, 0, 1, 0]}] (planes are not supported: obstacles are boxes, spheres, cylinders and meshes)"},
    {"plane_with_edges.yaml",
     "plane_with_edges.yaml:52:5: constraint.edges: expected no edges (they belong to type edge), got [{from: [0.4, 0.6], to: [1.2, 0.6], overhang: 0.04}, {from: ..."},
    {"position_map_missing_z.yaml",
     "position_map_missing_z.yaml:29:21: world.collision_objects[1].primitive_poses[0].position.z: expected a number (required key), got nothing"},
    {"primitive_poses_too_short.yaml",
     "primitive_poses_too_short.yaml:29:9: world.collision_objects[1].primitive_poses: expected a list of 2 poses, one per primitive, got [{position: {x: 0.0, y: 0.9, z: 1.1}, orientation: {x: 0, y:..."},
    {"push_tip_fixed_to_base.yaml",
     "push_tip_fixed_to_base.yaml:8:26: robot.push_tip_links[1]: expected a link with a movable joint between it and base_link base, got mount (0 movable joints)"},
    {"quaternion_three_numbers.yaml",
     "quaternion_three_numbers.yaml:43:48: object.grasp.orientation: expected a quaternion [x, y, z, w], got [1, 0, 0]"},
    {"robot_not_a_map.yaml",
     "robot_not_a_map.yaml:3:8: robot: expected a map, got herb"},
    {"second_document.yaml",
     "second_document.yaml:58:1: expected one YAML document, got a second (after a \"---\" line): every setting must be in the first"},
    {"size_two_numbers.yaml",
     "size_two_numbers.yaml:40:9: object.size: expected 3 positive numbers, got [0.24, 0.18]"},
    {"size_zero.yaml",
     "size_zero.yaml:40:9: object.size: expected 3 positive numbers, got [0.24, 0, 0.03]"},
    {"sphere_two_dims.yaml",
     "sphere_two_dims.yaml:34:38: world.collision_objects[2].primitives[0].dimensions: expected 1 positive number [radius] for a sphere, got [0.1, 0.2]"},
    {"start_off_support.yaml",
     "start_off_support.yaml:42:10: object.start: expected a start on the top face of \"table\" (x in [0.3, 1.3], y in [-0.6, 0.6]), got {x: 1.4, y: 0.1, theta: 0.3}"},
    {"support_not_box.yaml",
     "support_not_box.yaml:37:10: support: expected the id of a collision object made of one box, got lamp (it has a sphere)"},
    {"support_not_found.yaml",
     "support_not_found.yaml:37:10: support: expected the id of a collision object, got desk (ids: table, shelf, lamp)"},
    {"support_tilted.yaml",
     "support_tilted.yaml:37:10: support: expected the id of a box rotated only about z (its top face level), got table (its roll, pitch, yaw are [0.785398, 0, 0] rad)"},
    {"support_two_primitives.yaml",
     "support_two_primitives.yaml:37:10: support: expected the id of a collision object made of one box, got shelf (it has 2 primitives)"},
    {"tip_link_fixed_to_base.yaml",
     "tip_link_fixed_to_base.yaml:7:13: robot.tip_link: expected a link with a movable joint between it and base_link base, got mount (0 movable joints)"},
    {"tip_not_below_base.yaml",
     "tip_not_below_base.yaml:7:13: robot.tip_link: expected a link below base_link, got camera (\"camera\" is not below \"link2\")"},
    {"unknown_primitive_key.yaml",
     "unknown_primitive_key.yaml:18:11: world.collision_objects[0].primitives[0].material: expected one of the keys {type, dimensions}, got unknown key material"},
    {"unknown_top_key.yaml",
     "unknown_top_key.yaml:3:1: colour: expected one of the keys {name, task, robot, world, support, object, goal, constraint, allowed_collisions}, got unknown key colour"},
    {"unnormalised_quaternion.yaml",
     "unnormalised_quaternion.yaml:20:24: world.collision_objects[0].primitive_poses[0].orientation: expected a unit quaternion [x, y, z, w] (|norm - 1| <= 0.02), got [0, 0, 0.5, 0.5] (norm 0.707107)"},
    {"urdf_without_base_link.yaml",
     "urdf_without_base_link.yaml:6:14: robot.base_link: expected a link of the URDF, got torso (no link \"torso\" in tiny_arm.urdf)"},
    {"urdf_without_tip_link.yaml",
     "urdf_without_tip_link.yaml:7:13: robot.tip_link: expected a link of the URDF, got gripper (no link \"gripper\" in tiny_arm.urdf)"},
    {"yaml_bad_indent.yaml",
     "yaml_bad_indent.yaml:6:4: expected valid YAML, got a syntax error: end of map not found"},
    {"yaml_syntax_error.yaml",
     "yaml_syntax_error.yaml:9:6: expected valid YAML, got a syntax error: end of sequence flow not found"},
};
// clang-format on

std::string expand(std::string s) {
  const std::string key = "{DIR}";
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key)) {
    s.replace(at, key.size(), kBadDir);
  }
  return kBadDir + s;
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, FailsWithExactMessage) {
  const BadCase& c = GetParam();
  ::unsetenv("ROS_PACKAGE_PATH");  // package:// searches world.package_path alone
  try {
    loadScene(kBadDir + c.file);
    FAIL() << c.file << " loaded without error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expand(c.message));
    // The scene itself, or the world file it includes when the defect is there.
    const std::string message = c.message;
    EXPECT_EQ(e.where().file, kBadDir + message.substr(0, message.find(':')));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadScene, ::testing::ValuesIn(kCases), test::badFileTestName);

// Every bad file has an entry, so none goes untested.
TEST(BadSceneTable, CoversEveryFile) { test::expectTableCoversDirectory(kCases, kBadDir, 20); }

}  // namespace
}  // namespace pgb
