// Sweep files: the grid's cartesian product, the overrides applied on the base config, and
// bad files named with file:line:column and key.
#include "batch/sweep.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "fixtures.h"

namespace pgb::bench {
namespace {

using testing::ScratchDir;

const std::string kSource = PGB_SOURCE_DIR;

std::string write(const ScratchDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir.file(name)) << text;
  return dir.file(name);
}

std::string sceneList() {
  return "scenes: ['" + kSource + "/scenes/book_0[1-2].yaml', " + kSource +
         "/scenes/book_01.yaml]\n";
}

TEST(Sweep, CartesianProductLastKeyFastestOverTheBaseConfig) {
  ScratchDir dir;
  write(dir, "base.yaml", "alpha: 0.4\nchomp: {lambda: 70.0, max_iterations: 30}\nmax_seeds: 2\n");
  const std::string file = write(dir, "sweep.yaml",
                                 sceneList() +
                                     "config: base.yaml\n"
                                     "protocol: equal_iterations\n"
                                     "grid:\n"
                                     "  alpha: [0.0, 1]\n"
                                     "  chomp.lambda: [50, 100, 200]\n");
  const SweepSpec s = loadSweep(file);
  ASSERT_EQ(s.scenes.size(), 2u);  // the pattern's two files; the repeated one dropped
  EXPECT_EQ(s.scenes[0], kSource + "/scenes/book_01.yaml");
  EXPECT_EQ(s.scenes[1], kSource + "/scenes/book_02.yaml");
  EXPECT_EQ(s.protocol, Protocol::EqualIterations);
  EXPECT_EQ(s.config, dir.file("base.yaml"));
  ASSERT_EQ(s.points.size(), 6u);
  const double alphas[] = {0, 0, 0, 1, 1, 1};
  const double lambdas[] = {50, 100, 200, 50, 100, 200};
  for (int i = 0; i < 6; ++i) {
    const SweepPoint& p = s.points[static_cast<size_t>(i)];
    EXPECT_DOUBLE_EQ(p.options.alpha, alphas[i]);
    EXPECT_DOUBLE_EQ(p.options.chomp.lambda, lambdas[i]);
    // What the grid does not vary comes from the base config, then the defaults.
    EXPECT_EQ(p.options.chomp.max_iterations, 30);
    EXPECT_EQ(p.options.max_seeds, 2);
    EXPECT_EQ(p.options.cost_scale_per_m, RunnerOptions{}.cost_scale_per_m);
  }
  EXPECT_EQ(s.points[1].name, "alpha=0.0,chomp.lambda=100");
  EXPECT_EQ(s.points[1].dir, "alpha=0.0__chomp.lambda=100");
  EXPECT_EQ(s.points[5].overrides, (std::vector<std::pair<std::string, std::string>>{
                                       {"alpha", "1"}, {"chomp.lambda", "200"}}));
}

TEST(Sweep, ListValuedOptionsAndDefaults) {
  ScratchDir dir;
  const std::string file =
      write(dir, "sweep.yaml",
            sceneList() + "grid:\n  algorithms: [[startset_chomp], [pregrasp_chomp, best_of]]\n");
  const SweepSpec s = loadSweep(file);
  EXPECT_TRUE(s.config.empty());
  EXPECT_EQ(s.protocol, Protocol::Single);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].options.algorithms, (std::vector<std::string>{"startset_chomp"}));
  EXPECT_EQ(s.points[1].options.algorithms,
            (std::vector<std::string>{"pregrasp_chomp", "best_of"}));
  EXPECT_EQ(s.points[1].dir, "algorithms=_pregrasp_chomp__best_of_");
}

TEST(Sweep, DrillKeysReachIntoTheDrillMapAndItsChomp) {
  ScratchDir dir;
  write(dir, "base.yaml", "drill: {beta_d: [5, 50], chomp: {max_iterations: 40}}\n");
  const std::string file = write(dir, "sweep.yaml",
                                 "scenes: ['" + kSource +
                                     "/scenes/drill_01.yaml']\nconfig: base.yaml\ngrid:\n"
                                     "  drill.beta_f: [0.1, [1, 3]]\n"
                                     "  drill.chomp.lambda: [500]\n");
  const SweepSpec s = loadSweep(file);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0].options.drill.beta_f, (std::vector<double>{0.1}));
  EXPECT_EQ(s.points[1].options.drill.beta_f, (std::vector<double>{1, 3}));
  for (const SweepPoint& p : s.points) {
    EXPECT_EQ(p.options.drill.beta_d, (std::vector<double>{5, 50}));  // the base config's
    EXPECT_EQ(p.options.drill.chomp.lambda, 500.0);
    EXPECT_EQ(p.options.drill.chomp.max_iterations, 40);
    EXPECT_EQ(p.options.chomp.lambda, RunnerOptions{}.chomp.lambda);  // the book's untouched
  }
  EXPECT_EQ(s.points[0].name, "drill.beta_f=0.1,drill.chomp.lambda=500");
  // A bad value inside the drill map is named at the sweep file's line and column.
  const std::string bad = write(dir, "bad.yaml",
                                "scenes: ['" + kSource +
                                    "/scenes/drill_01.yaml']\ngrid:\n  drill.chomp.lambda: "
                                    "[500, -1]\n");
  try {
    loadSweep(bad);
    ADD_FAILURE() << "accepted a negative lambda";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  ":3:29: grid.drill.chomp.lambda[1]: expected a number > 0, got -1"),
              std::string::npos)
        << e.what();
  }
}

TEST(Sweep, TheBundledExampleLoads) {
  const SweepSpec s = loadSweep(kSource + "/configs/sweep_example.yaml");
  EXPECT_EQ(s.scenes.size(), 3u);
  EXPECT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points.front().name, "alpha=0.25,chomp.lambda=100.0");
  const SweepSpec d = loadSweep(kSource + "/configs/sweep_drill.yaml");
  EXPECT_EQ(d.scenes.size(), 6u);  // drill_01 to drill_06
  EXPECT_EQ(d.points.size(), 4u);
}

struct BadSweep {
  const char* text;
  const char* message;  ///< what(), after "<file>:"
};

class BadSweepTest : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepTest, NamesLineColumnAndKey) {
  ScratchDir dir;
  write(dir, "base.yaml", "alpha: 0.5\n");
  const std::string file = write(dir, "sweep.yaml", GetParam().text);
  try {
    loadSweep(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    // The whole message, or (a long list of keys) its beginning.
    EXPECT_EQ(std::string(e.what()).rfind(file + ":" + GetParam().message, 0), 0u) << e.what();
  }
}

const std::string kScenes = "scenes: [" + kSource + "/scenes/book_01.yaml]\n";

// clang-format off
INSTANTIATE_TEST_SUITE_P(Files, BadSweepTest, ::testing::Values(
    BadSweep{"grid: {alpha: [0.5]}\n",
             "1:1: scenes: expected a list of scene files or patterns (required key), got nothing"},
    BadSweep{"scenes: [nowhere_*.yaml]\ngrid: {alpha: [0.5]}\n",
             "1:10: scenes[0]: expected a scene file or a pattern matching one (relative to the sweep file), got nowhere_*.yaml"},
    BadSweep{"scenes: []\ngrid: {alpha: [0.5]}\n",
             "1:9: scenes: expected a non-empty list of scene files or patterns, got []"},
    BadSweep{"scenes: [x]\ncolour: red\n",
             "2:1: colour: expected one of the keys {scenes, config, protocol, grid}, got unknown key colour"},
    BadSweep{"protocol: matched\nscenes: [base.yaml]\ngrid: {alpha: [0.5]}\n",
             "1:11: protocol: expected single, time_matched, equal_iterations or alpha_sweep, got matched"},
    BadSweep{"config: missing.yaml\nscenes: [base.yaml]\ngrid: {alpha: [0.5]}\n",
             "1:9: config: expected a runner config file (relative to the sweep file), got missing.yaml"},
    BadSweep{"scenes: [base.yaml]\n",
             "1:1: grid: expected a map of option -> list of values (required key), got nothing"},
    BadSweep{"scenes: [base.yaml]\ngrid: {}\n",
             "2:7: grid: expected a non-empty map of option -> list of values, got {}"},
    BadSweep{"scenes: [base.yaml]\ngrid: {alpha: 0.5}\n",
             "2:15: grid.alpha: expected a non-empty list of values, got 0.5"},
    BadSweep{"scenes: [base.yaml]\ngrid: {alpha: [0.5, 2]}\n",
             "2:21: grid.alpha[1]: expected a number in [0, 1], got 2"},
    BadSweep{"scenes: [base.yaml]\ngrid: {alpha: [0.5, 0.5]}\n",
             "2:21: grid.alpha[1]: expected values that are all different, got 0.5"},
    BadSweep{"scenes: [base.yaml]\ngrid:\n  chomp.lambda: [10, -1]\n",
             "3:22: grid.chomp.lambda[1]: expected a number > 0, got -1"},
    BadSweep{"scenes: [base.yaml]\ngrid:\n  chomp.colour: [1]\n",
             "3:3: grid.chomp.colour: expected one of the keys {"},
    BadSweep{"scenes: [base.yaml]\ngrid:\n  chomp.max_iterations: [1.5]\n",
             "3:26: grid.chomp.max_iterations[0]: expected an integer, got 1.5"}));
// clang-format on

}  // namespace
}  // namespace pgb::bench
