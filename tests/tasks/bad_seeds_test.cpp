// Every file in tests/tasks/bad_seeds/ is the seed file of scene book_01 (scene/book_01.yaml, its
// first two seeds) with exactly one defect; loading it must fail with exactly the message listed
// here (file:line:column: key path: expected ..., got ...).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/bad_files.h"
#include "core/error.h"
#include "scene/loader.h"
#include "tasks/seeds.h"

namespace pgb {
namespace {

const std::string kBadDir = std::string(PGB_SOURCE_DIR) + "/tests/tasks/bad_seeds/";

const TaskContext& bookContext() {
  static const TaskContext ctx(loadScene(kBadDir + "scene/book_01.yaml"), ContextOptions{});
  return ctx;
}

using BadCase = test::BadFile;

// clang-format off
const BadCase kCases[] = {
    {"duplicate_key.yaml",
     "duplicate_key.yaml:5:1: rng_seed: expected each key once, got it twice"},
    {"empty.yaml",
     "empty.yaml:1:1: expected a seed file (a map of scene, goal, seeds, ...), got null"},
    {"free_out_of_bounds.yaml",
     "free_out_of_bounds.yaml:9:11: seeds[0].free: expected free coordinates (x, y, yaw) within the bounds of surface 0, [0.13, 0, 0] to [0.57, 0, 0], got [0.4264810434490881, 0.05, 0]"},
    {"goal_outside_limits.yaml",
     "goal_outside_limits.yaml:5:7: goal: expected a configuration within the joint limits, got [0.19088360587297493, 4.8744011762789234, -1.593287165206890..."},
    {"goal_wrong_length.yaml",
     "goal_wrong_length.yaml:5:7: goal: expected a list of 7 numbers, got [0.19088360587297493, 1.8744011762789234, -1.593287165206890..."},
    {"id_out_of_order.yaml",
     "id_out_of_order.yaml:12:9: seeds[1].id: expected 1 (seeds are numbered from 0 in file order), got 3"},
    {"missing_goal.yaml",
     "missing_goal.yaml:2:1: goal: expected 7 joint values (required key), got nothing"},
    {"no_seeds.yaml",
     "no_seeds.yaml:6:8: seeds: expected at least one seed, got []"},
    {"object_mismatch.yaml",
     "object_mismatch.yaml:15:13: seeds[1].object: expected the object's pose at the seed's surface point, {x: 0.791654, y: -0.225, theta: 3.14159} (within 1e-6), got {x: 0.89165392464990814, y: -0.22500000000000001, theta: 3.1..."},
    {"object_missing_theta.yaml",
     "object_missing_theta.yaml:10:13: seeds[0].object.theta: expected a number (required key), got nothing"},
    {"rejected_negative.yaml",
     "rejected_negative.yaml:4:11: rejected: expected an integer >= 0, got -4"},
    {"rng_seed_negative.yaml",
     "rng_seed_negative.yaml:3:11: rng_seed: expected a non-negative integer, got -1"},
    {"seed_not_a_map.yaml",
     "seed_not_a_map.yaml:7:5: seeds[0]: expected a seed {id, surface, free, object, start}, got 0"},
    {"seeds_not_a_list.yaml",
     "seeds_not_a_list.yaml:6:8: seeds: expected a list of seeds, got 14"},
    {"start_nan.yaml",
     "start_nan.yaml:11:96: seeds[0].start[4]: expected a finite number, got .nan"},
    {"start_not_holding_object.yaml",
     "start_not_holding_object.yaml:11:12: seeds[0].start: expected a grasp of the seed's object pose (within 0.001 m and 0.01 rad), got [-1.0759873915027742, 1.6097035851673946, 0.3386664036556113... (it holds the object 0.308532 m and 0.5 rad from it)"},
    {"start_outside_limits.yaml",
     "start_outside_limits.yaml:11:12: seeds[0].start: expected a configuration within the joint limits, got [-7.5759873915027742, 1.6097035851673946, 0.3386664036556113..."},
    {"start_wrong_length.yaml",
     "start_wrong_length.yaml:11:12: seeds[0].start: expected a list of 7 numbers, got [1.6097035851673946, 0.33866640365561135, 1.2492112622947869..."},
    {"surface_out_of_range.yaml",
     "surface_out_of_range.yaml:14:14: seeds[1].surface: expected an index of the scene's constraint surfaces (0..0), got 1"},
    {"unknown_seed_key.yaml",
     "unknown_seed_key.yaml:14:5: seeds[1].cost: expected one of the keys {id, surface, free, object, start}, got unknown key cost"},
    {"unknown_top_key.yaml",
     "unknown_top_key.yaml:5:1: count: expected one of the keys {scene, rng_seed, rejected, goal, seeds}, got unknown key count"},
    {"wrong_scene.yaml",
     "wrong_scene.yaml:2:8: scene: expected 'book_01' (the scene's name), got book_02"},
    {"yaml_syntax_error.yaml",
     "yaml_syntax_error.yaml:12:7: expected valid YAML, got a syntax error: end of sequence flow not found"},
};
// clang-format on

// One test for all files: the scene's context is built once (CTest runs each test in a
// process of its own, and the context takes seconds under the sanitizers).
TEST(BadSeeds, EachFileFailsWithItsExactMessage) {
  for (const BadCase& c : kCases) {
    SCOPED_TRACE(c.file);
    try {
      loadSeeds(kBadDir + c.file, bookContext());
      ADD_FAILURE() << c.file << " loaded without error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), kBadDir + c.message);
      EXPECT_EQ(e.where().file, kBadDir + c.file);
    }
  }
}

// Every bad file has an entry, so none goes untested.
TEST(BadSeedsTable, CoversEveryFile) { test::expectTableCoversDirectory(kCases, kBadDir, 12); }

// The committed seed files pass the same checks.
TEST(BadSeedsTable, CommittedSeedFilesLoad) {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PGB_SOURCE_DIR) + "/scenes/seeds")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    const TaskContext ctx(loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/" + name + ".yaml"),
                          ContextOptions{});
    EXPECT_NO_THROW(loadSeeds(entry.path().string(), ctx)) << entry.path();
  }
}

}  // namespace
}  // namespace pgb
