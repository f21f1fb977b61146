// Scenes for the push tests, built in code.
#pragma once

#include <vector>

#include "core/geometry.h"
#include "scene/scene.h"

namespace pgb::test {

/// Table top 1.0 x 1.6 m at z 0.74 (x in [0, 1], y in [-0.8, 0.8]) and a
/// 0.24 x 0.18 x 0.03 book at `start`.
inline Scene tableScene(const Pose2& start = {0.5, 0.0, 0.0}) {
  Scene s;
  s.name = "test_table";
  s.support.id = "table";
  s.support.top_z = 0.74;
  s.support.min = Eigen::Vector2d(0.0, -0.8);
  s.support.max = Eigen::Vector2d(1.0, 0.8);
  CollisionObject table;
  table.id = "table";
  table.shapes.push_back(Shape::box(Vec3(1.0, 1.6, 0.74), makePose(0.5, 0.0, 0.37)));
  s.world.push_back(table);
  s.object.name = "book";
  s.object.size = Vec3(0.24, 0.18, 0.03);
  s.object.start = start;
  s.object.symmetry = 1;
  return s;
}

/// Adds a box obstacle resting on the table (footprint sx x sy at (x, y), yaw).
inline void addBox(Scene& s, const std::string& id, double x, double y, double sx, double sy,
                   double yaw = 0.0, double height = 0.2) {
  CollisionObject o;
  o.id = id;
  o.shapes.push_back(
      Shape::box(Vec3(sx, sy, height), makePose(x, y, s.support.top_z + 0.5 * height, 0, 0, yaw)));
  s.world.push_back(o);
}

/// The benchmark's book scene: four box obstacles.
inline Scene bookScene() {
  Scene s = tableScene({0.55, -0.35, 0.3});
  addBox(s, "box1", 0.30, 0.05, 0.15, 0.20);
  addBox(s, "box2", 0.70, 0.30, 0.20, 0.12, 0.4);
  addBox(s, "box3", 0.45, 0.55, 0.10, 0.10);
  addBox(s, "box4", 0.80, -0.45, 0.12, 0.25, -0.3);
  return s;
}

}  // namespace pgb::test
