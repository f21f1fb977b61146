// Hand-made hard inputs for the scene loader (tests/scene/hard_inputs/): deep nesting,
// alias fan-out, a node that holds itself, aliases and collections as keys, merge keys, tags,
// a NUL byte, a byte order mark, two documents, a device file or a directory as the URDF. Each must
// load or fail with an InputError naming the file, line and column; nothing else may happen (the
// fuzz target in tests/fuzz/ holds the loader to the same rule). Inputs the fuzzer once found go
// here too, once fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "scene/loader.h"

namespace pgb {
namespace {

const std::string kDir = std::string(PGB_SOURCE_DIR) + "/tests/scene/hard_inputs/";

TEST(HardInputs, LoadOrFailWithAnInputErrorNamingTheLine) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string path = entry.path().string();
    try {
      loadScene(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path) << e.what();
      EXPECT_GE(e.where().line, 1) << e.what();
      EXPECT_GE(e.where().column, 1) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": " << e.what();
    }
  }
  EXPECT_GE(files, 10);
}

// A node that holds itself (an alias of its own anchor) is described, not followed forever.
TEST(HardInputs, SelfAliasIsDescribedShortly) {
  try {
    loadScene(kDir + "self_alias.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              kDir +
                  "self_alias.yaml:13:18: world.collision_objects[0].operation: expected add (or "
                  "MoveIt's 0), got " +
                  std::string(60, '[') + "...");
  }
}

TEST(HardInputs, DeviceFileAsUrdfIsNamedAsSuch) {
  try {
    loadScene(kDir + "urdf_device_file.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              kDir +
                  "urdf_device_file.yaml:4:9: robot.urdf: expected a readable URDF file, got "
                  "/dev/zero (not a regular file: /dev/zero)");
  }
}

}  // namespace
}  // namespace pgb
