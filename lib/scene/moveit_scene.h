// MoveIt's plain-text scene geometry format (`.scene`), as PlanningScene::saveGeometryToStream
// writes it and PlanningScene::loadGeometryFromStream reads it. Format and the forms accepted:
// scenes/README.md, "MoveIt .scene files".
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"

namespace pgb {

/// One object ("* id" block) of a .scene file.
struct MoveItSceneObject {
  std::string id;
  int line = 0;                  ///< line of its "*" marker, from 1
  Iso3 pose = Iso3::Identity();  ///< object pose (identity in the format without pose lines)
  /// Box, sphere, cylinder and mesh shapes, posed in the file's frame: pose * shape pose.
  std::vector<Shape> shapes;
};

struct MoveItScene {
  std::string name;         ///< the first line, trimmed
  bool pose_lines = false;  ///< the newer format: an object pose after each id, and subframes
  std::vector<MoveItSceneObject> objects;
};

/// Parses the text of a .scene file. Which format it is follows MoveIt's own test: the line
/// after the first line that starts with "*" holds a space (an object pose) or not (a shape
/// count). Stricter than MoveIt: every number must be finite, sizes positive, quaternions
/// unit (within 1e-3), ids non-empty and unique, at least one shape per object, and nothing
/// may follow the end marker ".".
/// @throws InputError naming `file_for_messages`, the line and column of the offending token
///         and its key in MoveIt's message terms, e.g.
///         "w.scene:7:1: collision_objects[0].primitives[0].dimensions: expected 2 positive
///         numbers (radius length) for a cylinder, got 0.05 0".
MoveItScene parseMoveItScene(const std::string& text, const std::string& file_for_messages);

}  // namespace pgb
