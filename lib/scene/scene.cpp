#include "scene/scene.h"

#include <cstdio>

#include "core/enum_names.h"
#include "core/rng.h"

namespace pgb {

namespace {
std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}
}  // namespace

std::string Scene::contentHash() const {
  std::string text = "pgb-scene-v1\x1f" + hex16(file_hash) + "\x1f" + hex16(urdf_hash);
  if (world_hash != 0) text += "\x1f" + hex16(world_hash);
  return hex16(stableHash(text));
}

namespace {
constexpr EnumName<TaskType> kTaskNames[] = {{TaskType::Book, "book"}, {TaskType::Drill, "drill"}};
}  // namespace

const char* toString(TaskType t) { return nameIn(kTaskNames, t); }

namespace {
constexpr EnumName<SurfaceKind> kSurfaceKinds[] = {{SurfaceKind::Graspable, "graspable"},
                                                   {SurfaceKind::Reachable, "reachable"}};
}  // namespace

const char* toString(SurfaceKind k) { return nameIn(kSurfaceKinds, k); }
std::optional<SurfaceKind> surfaceKindFromString(const std::string& s) {
  return valueIn(kSurfaceKinds, s);
}

}  // namespace pgb
