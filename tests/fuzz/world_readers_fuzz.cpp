// libFuzzer target for the readers of included world files' own formats: MoveIt's .scene text
// (meshes included), the octree data of a planning scene's octomap (binary and full forms) and
// mesh files through assimp (STL, OBJ, OFF, PLY, COLLADA: the second byte chooses the format).
// The first byte chooses the reader, the rest is its input. Bad input may only end in an
// InputError naming the file, line and column (.scene), an InvalidOctomap (octomap data) or
// an InvalidMesh (mesh files);
// any other exception, a crash, a hang or a sanitizer report is a finding. scripts/fuzz.sh
// runs it. The YAML around both (planning scenes, meshes inline) is the scene loader's target.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/mesh_file.h"
#include "scene/moveit_scene.h"
#include "scene/octomap_data.h"

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "world_readers_fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int reader = data[0] % 4;
  try {
    if (reader == 3) {
      if (size < 2) return 0;
      static const char* const kFormats[] = {"m.stl", "m.obj", "m.off", "m.ply", "m.dae"};
      const std::string bytes(reinterpret_cast<const char*>(data + 2), size - 2);
      pgb::readMeshBytes(bytes, kFormats[data[1] % 5], pgb::Vec3::Ones());
    } else if (reader == 0) {
      const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
      pgb::parseMoveItScene(text, "fuzz.scene");
    } else {
      const std::vector<std::uint8_t> bytes(data + 1, data + size);
      pgb::readOctomapData(bytes, reader == 1, "OcTree", 0.05);
    }
  } catch (const pgb::InputError& e) {
    const pgb::SourceLocation& at = e.where();
    if (reader != 0)
      finding(std::string("InputError from the octomap or mesh reader: ") + e.what());
    if (at.file != "fuzz.scene" || std::string(e.what()).rfind("fuzz.scene:", 0) != 0 ||
        at.line < 1 || at.column < 1) {
      finding("InputError not naming the file, line and column: " + std::string(e.what()));
    }
  } catch (const pgb::InvalidOctomap& e) {
    if (reader == 0 || reader == 3)
      finding(std::string("InvalidOctomap from another reader: ") + e.what());
  } catch (const pgb::InvalidMesh& e) {
    if (reader != 3) finding(std::string("InvalidMesh from another reader: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("exception of another type: ") + e.what());
  } catch (...) {
    finding("exception of unknown type");
  }
  return 0;
}
