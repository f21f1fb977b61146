// The paper's constraint surface (constraint.surface: reachable) in a run, on
// tests/tasks/computed_surface/near_box.yaml (a box on the near edge): a trajectory whose
// start holds the book where the box stands fails as unreachable and names the box, one
// that starts beside it does not; seeds sampled on the scene's graspable surface load on the
// reachable one at the same poses; a config's context.surface overrides the scene's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "experiment/book_run_steps.h"
#include "experiment/scene_setup.h"
#include "records/runner_options.h"
#include "scene/yaml_reader.h"
#include "tasks/seeds.h"
#include "tasks/surface.h"

namespace pgb::bench {
namespace {

const std::string kScene =
    std::string(PGB_SOURCE_DIR) + "/tests/tasks/computed_surface/near_box.yaml";

// The piece of c holding sample s.
int pieceOf(const ComputedSurface& c, const SideSample& s) {
  for (size_t p = 0; p < c.pieces.size(); ++p)
    if (c.piece_side[p] == s.side && s.free >= c.pieces[p].free_min.x() - 1e-9 &&
        s.free <= c.pieces[p].free_max.x() + 1e-9)
      return static_cast<int>(p);
  return -1;
}

TEST(ReachableSurface, AStartWhereTheBoxStandsIsUnreachableAndNamesIt) {
  const RunnerOptions options;
  SceneSetup setup(kScene, options, SceneSetup::NoSeeds{});
  const TaskContext& ctx = setup.context();
  ASSERT_EQ(ctx.surfaceKind(), SurfaceKind::Reachable);
  ASSERT_TRUE(ctx.goal().collision_free);
  const ComputedSurface& c = ctx.computedSurface();
  const SideSample* occupied = nullptr;
  const SideSample* free = nullptr;
  for (const SideSample& s : c.samples) {
    if (!s.on_surface || s.side != 0) continue;
    if (!s.occupied_by.empty() && !occupied) occupied = &s;
    if (s.graspable() && !free) free = &s;
  }
  ASSERT_NE(occupied, nullptr);
  ASSERT_NE(free, nullptr);

  const auto run = [&](const SideSample& s) {
    ChompResult res;
    res.status = ChompStatus::Converged;
    res.trajectory = straightLine(s.q, ctx.goal().q, 21);
    RunRecord r;
    validateBookRun(setup, res, pieceOf(c, s), options, r);
    return r;
  };
  const RunRecord at_box = run(*occupied);
  EXPECT_FALSE(at_box.success);
  EXPECT_EQ(at_box.status, RunStatus::Unreachable);
  EXPECT_NE(at_box.message.find("occupied by box"), std::string::npos) << at_box.message;
  // Scored all the same, by the one function (the failure is the validation's, not the cost's).
  EXPECT_TRUE(std::isfinite(at_box.cost.transport));
  const RunRecord beside = run(*free);
  EXPECT_EQ(beside.message.find("occupied"), std::string::npos) << beside.message;
}

TEST(ReachableSurface, GraspableSeedsLoadOnTheReachableSurfaceAtTheirPoses) {
  RunnerOptions graspable;
  graspable.context.surface = SurfaceKind::Graspable;
  SceneSetup g(kScene, graspable, SceneSetup::NoSeeds{});
  ASSERT_EQ(g.context().surfaceKind(), SurfaceKind::Graspable);
  const SeedSet set = sampleSeeds(g.context(), 6, 5);
  const auto dir =
      std::filesystem::temp_directory_path() / ("pgb_reachable_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "near_box.yaml").string();
  writeSeeds(set, path);

  SceneSetup r(kScene, RunnerOptions{}, SceneSetup::NoSeeds{});
  ASSERT_EQ(r.context().surfaceKind(), SurfaceKind::Reachable);
  ASSERT_NE(r.context().scene().constraint.size(), g.context().scene().constraint.size());
  const SeedSet loaded = loadSeeds(path, r.context());
  ASSERT_EQ(loaded.seeds.size(), set.seeds.size());
  for (size_t i = 0; i < set.seeds.size(); ++i) {
    const Seed& s = loaded.seeds[i];
    const Pose2 at = planarOf(surfacePose(r.context().scene(), s.point));
    EXPECT_NEAR(at.x, set.seeds[i].object.x, 1e-6);
    EXPECT_NEAR(at.y, set.seeds[i].object.y, 1e-6);
    EXPECT_EQ(s.start, set.seeds[i].start);
  }
  // The same file on the graspable surface it was sampled on loads unchanged.
  const SeedSet again = loadSeeds(path, g.context());
  for (size_t i = 0; i < set.seeds.size(); ++i)
    EXPECT_EQ(again.seeds[i].point.surface, set.seeds[i].point.surface);
  std::filesystem::remove_all(dir);
}

TEST(ReachableSurface, AConfigNamesTheSurfaceAndRejectsOtherNames) {
  const RunnerOptions o =
      runnerOptionsFromYaml(YamlNode::parse("context: {surface: reachable}\n", "c.yaml"));
  ASSERT_TRUE(o.context.surface);
  EXPECT_EQ(*o.context.surface, SurfaceKind::Reachable);
  EXPECT_EQ(toJson(o)["context"]["surface"], "reachable");
  // Unset, the echo has no key (records of the scenes' own surfaces keep their keys).
  EXPECT_FALSE(toJson(RunnerOptions{})["context"].contains("surface"));
  try {
    runnerOptionsFromYaml(YamlNode::parse("context:\n  surface: occupied\n", "c.yaml"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("c.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("graspable or reachable"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace pgb::bench
