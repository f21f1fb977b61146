// Misuse of the command line: the real pregrasp-bench binary (PGB_CLI) is run with bad
// arguments; each must exit with code 2 (README "Exit codes"), print the listed message
// on stderr and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

struct Result {
  int exit_code = -1;
  std::string err;  ///< stderr
};

// Runs the shell command `cmd`: its exit code and what it wrote to the pipe (stdout).
struct Output {
  int exit_code = -1;
  std::string text;
};
Output shellOutput(const std::string& cmd) {
  Output o;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return o;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) o.text.append(buf.data(), n);
  const int status = pclose(p);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

// Runs the binary from the source directory with `args` (shell words), stdout discarded.
Result runCli(const std::string& args) {
  const Output o =
      shellOutput("cd '" PGB_SOURCE_DIR "' && '" PGB_CLI "' " + args + " 2>&1 >/dev/null");
  return Result{o.exit_code, o.text};
}

// A run directory that must not come into existence.
std::string outDir(const std::string& name) {
  const std::string dir = std::string(PGB_BINARY_DIR) + "/cli_test_out/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

struct Misuse {
  const char* name;
  const char* args;     ///< {OUT} stands for a run directory that must not be created
  const char* message;  ///< a line of stderr, exactly
};

// clang-format off
const Misuse kMisuses[] = {
    {"no_command", "", "A subcommand is required"},
    {"unknown_command", "frobnicate scenes/book_01.yaml",
     "error: unknown command 'frobnicate' (commands: check, export-ompl, geometry, merge, optimize, options, push, robot, run, seeds, sweep, validate)"},
    {"unknown_flag", "run scenes/book_01.yaml --bogus --out {OUT}",
     "The following argument was not expected: --bogus"},
    {"missing_scene_argument", "run --out {OUT}", "scenes is required"},
    {"missing_option_value", "run scenes/book_01.yaml --out {OUT} --config",
     "--config: 1 required TEXT missing"},
    {"bad_protocol", "run scenes/book_01.yaml --protocol fastest --out {OUT}",
     "error: --protocol: expected single, time_matched, equal_iterations or alpha_sweep, got 'fastest'"},
    {"alpha_out_of_range", "run scenes/book_01.yaml --alpha 1.5 --out {OUT}",
     "error: --alpha: expected a number in [0, 1], got 1.5"},
    {"alpha_nan", "run scenes/book_01.yaml --alpha nan --out {OUT}",
     "error: --alpha: expected a number in [0, 1], got nan"},
    {"alpha_not_a_number", "run scenes/book_01.yaml --alpha half --out {OUT}",
     "Could not convert: --alpha = half"},
    {"nonexistent_scene", "run scenes/book_99.yaml --out {OUT}",
     "error: scenes/book_99.yaml: expected a regular file, got nothing (no such file)"},
    {"nonexistent_config", "run scenes/book_01.yaml --config configs/missing.yaml --out {OUT}",
     "error: configs/missing.yaml: expected a regular file, got nothing (no such file)"},
    {"bad_config", "run scenes/book_01.yaml --config tests/bench/bad_configs/alpha_out_of_range.yaml --out {OUT}",
     "error: tests/bench/bad_configs/alpha_out_of_range.yaml:17:8: alpha: expected a number in [0, 1], got 1.5"},
    {"validate_nonexistent_scene", "validate scenes/book_99.yaml",
     "error: scenes/book_99.yaml: expected a regular file, got nothing (no such file)"},
    {"validate_bad_scene", "validate tests/scene/bad/bad_task.yaml",
     "error: tests/scene/bad/bad_task.yaml:2:7: task: expected one of book, drill, got shelf"},
    {"export_ompl_without_out", "export-ompl {OUT}", "--out is required"},
    {"export_ompl_nonexistent_dir", "export-ompl {OUT} --out {OUT}/bench.log",
     "error: {OUT}/runs.jsonl: expected a regular file, got nothing (no such file)"},
    {"geometry_nonexistent_scene", "geometry scenes/book_99.yaml --out {OUT}/g.json",
     "error: scenes/book_99.yaml: expected a scene file, got nothing"},
    {"geometry_run_without_key", "geometry scenes/book_01.yaml --run {OUT} --out {OUT}/g.json",
     "error: --run and --key go together (the run directory and the record's key)"},
    {"geometry_nonexistent_run", "geometry scenes/book_01.yaml --run {OUT} --key 0123456789abcdef --out {OUT}/g.json",
     "error: {OUT}/runs.jsonl: expected a run directory with runs.jsonl, got nothing"},
    {"geometry_run_and_trajectory", "geometry scenes/book_01.yaml --run {OUT} --key 0123456789abcdef --trajectory {OUT}/t.json --out {OUT}/g.json",
     "error: --trajectory: give either a run (--run, --key) or a trajectory file"},
    {"geometry_no_snapshots", "geometry scenes/book_01.yaml --snapshots 0 --out {OUT}/g.json",
     "error: --snapshots: expected at least 1"},
    {"geometry_map_of_drill", "geometry scenes/drill_01.yaml --map --out {OUT}/g.json",
     "error: scenes/drill_01.yaml: task: --map: a drill scene has no pushing lattice"},
    {"geometry_nonexistent_trajectory", "geometry scenes/book_01.yaml --trajectory {OUT}/t.json --out {OUT}/g.json",
     "error: {OUT}/t.json: expected a regular file, got nothing (no such file)"},
    // Numbers must be finite, seeds non-negative, --jobs at least 1.
    {"run_time_limit_nan", "run scenes/book_01.yaml --time-limit nan --out {OUT}",
     "error: --time-limit: expected seconds >= 0 (0 = no limit), got nan"},
    {"run_jobs_zero", "run scenes/book_01.yaml --jobs 0 --out {OUT}",
     "error: --jobs: expected a number >= 1, got 0"},
    {"sweep_jobs_zero", "sweep configs/sweep_example.yaml --jobs 0 --out {OUT}",
     "error: --jobs: expected a number >= 1, got 0"},
    {"push_to_nan", "push scenes/book_01.yaml --to nan,0,0 --out {OUT}/p.json",
     "--to: expected a finite number, got nan"},
    {"push_to_inf", "push scenes/book_01.yaml --to 0.8,inf,0 --out {OUT}/p.json",
     "--to: expected a finite number, got inf"},
    {"push_negative_rng_seed", "push scenes/book_01.yaml --rng-seed -1 --out {OUT}/p.json",
     "--rng-seed: expected a non-negative integer, got -1"},
    {"geometry_to_nan", "geometry scenes/book_01.yaml --push --to 0.8,0.2,-nan --out {OUT}/g.json",
     "--to: expected a finite number, got -nan"},
    {"robot_q_nan", "robot tests/scene/good/tiny_arm.urdf --base base --tip hand --q 0,nan,0",
     "--q: expected a finite number, got nan"},
    {"robot_q_overflow", "robot tests/scene/good/tiny_arm.urdf --base base --tip hand --q 0,1e999,0",
     "--q: expected a finite number, got 1e999"},
    {"seeds_negative_rng_seed", "seeds scenes/book_01.yaml --rng-seed -1 --out {OUT}/s.yaml",
     "--rng-seed: expected a non-negative integer, got -1"},
    // --out naming a regular file is bad usage; the file is left alone.
    {"run_out_is_a_file", "run scenes/book_01.yaml --out tests/cli/huge_obstacle.yaml",
     "error: tests/cli/huge_obstacle.yaml: --out: expected a directory, got a regular file"},
    {"sweep_out_is_a_file", "sweep configs/sweep_example.yaml --out tests/cli/huge_obstacle.yaml",
     "error: tests/cli/huge_obstacle.yaml: --out: expected a directory, got a regular file"},
    {"merge_out_is_a_file", "merge {OUT} --out tests/cli/huge_obstacle.yaml",
     "error: tests/cli/huge_obstacle.yaml: --out: expected a directory, got a regular file"},
    // Input files must be regular files (a directory, /dev/zero: 4 GB, then bad_alloc).
    {"validate_directory", "validate tests/scene",
     "error: tests/scene: expected a regular file, got a directory"},
    {"validate_device", "validate /dev/zero",
     "error: /dev/zero: expected a regular file, got a character device"},
    {"check_directory", "check tests/scene --baseline results/default/summary.json",
     "error: tests/scene: expected a regular file, got a directory"},
    {"max_input_mb_zero", "--max-input-mb 0 validate scenes/book_01.yaml",
     "--max-input-mb: Value 0 not in range 1 to 1048576"},
    // An obstacle too large for the distance field: the file and the section are named.
    {"validate_huge_obstacle", "validate tests/cli/huge_obstacle.yaml",
     "error: tests/cli/huge_obstacle.yaml: world.collision_objects: expected objects whose distance field has at most 67108864 voxels, got a bounding box of 1e+06 x 2.25 x 1.78 m (padding 0.3 m included), 5.13e+11 voxels at SdfOptions.resolution_m 0.02 (an object too large or too far away?)"},
    // A sweep that fails on its scene leaves no directory.
    {"sweep_bad_scene", "sweep tests/cli/sweep_bad_scene.yaml --out {OUT}",
     "error: tests/scene/bad/bad_task.yaml:2:7: task: expected one of book, drill, got shelf"},
};
// clang-format on

std::string expand(std::string s, const std::string& out) {
  const std::string key = "{OUT}";
  for (auto at = s.find(key); at != std::string::npos; at = s.find(key))
    s.replace(at, key.size(), out);
  return s;
}

class CliMisuse : public ::testing::TestWithParam<Misuse> {};

TEST_P(CliMisuse, ExitsWithCode2AndTheMessage) {
  const Misuse& m = GetParam();
  const std::string out = outDir(m.name);
  const Result r = runCli(expand(m.args, out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(("\n" + r.err).find("\n" + expand(m.message, out) + "\n"), std::string::npos)
      << "stderr was:\n"
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << out;
}

std::string misuseName(const ::testing::TestParamInfo<Misuse>& p) { return p.param.name; }

INSTANTIATE_TEST_SUITE_P(Cli, CliMisuse, ::testing::ValuesIn(kMisuses), misuseName);

TEST(Cli, ProtocolHelpNamesEveryProtocol) {
  const Output o = shellOutput("'" PGB_CLI "' run --help");
  EXPECT_EQ(o.exit_code, 0);
  const std::string& out = o.text;
  for (const char* protocol : {"single", "time_matched", "alpha_sweep", "equal_iterations"})
    EXPECT_NE(out.find(protocol), std::string::npos) << protocol << " not in\n" << out;
}

// `validate --torque` prints what scenes/README.md reports of the drill scenes: on the iiwa no
// seed grasp at o_s is beyond the effort limits; on HERB's WAM (drill_04, a 3 kg tool) all are.
TEST(Cli, ValidateTorqueCountsTheLiftsBeyondTheEffortLimits) {
  const Output o = shellOutput("cd '" PGB_SOURCE_DIR "' && '" PGB_CLI
                               "' validate --torque scenes/drill_01.yaml scenes/drill_04.yaml");
  EXPECT_EQ(o.exit_code, 0);
  const std::string& out = o.text;
  const std::size_t wam = out.find("drill_04.yaml");
  ASSERT_NE(wam, std::string::npos) << out;
  const std::string iiwa_part = out.substr(0, wam), wam_part = out.substr(wam);
  EXPECT_NE(iiwa_part.find("1.8 kg held"), std::string::npos) << out;
  EXPECT_NE(iiwa_part.find("the seeds' grasps at o_s above the limits: 0 of 8"), std::string::npos)
      << out;
  EXPECT_NE(wam_part.find("3 kg held"), std::string::npos) << out;
  EXPECT_NE(wam_part.find("the seeds' grasps at o_s above the limits: 8 of 8"), std::string::npos)
      << out;
}

// A valid world in which the task cannot be done is a finding, exit 1 (not 2, bad input), with
// what blocks it named: no graspable pose on the surface, an object inside a fixed link.
TEST(Cli, WorldsThatBlockTheTaskExitWithCode1NamingWhatBlocks) {
  const Result blocked = runCli("validate tests/cli/blocked_edges.yaml");
  EXPECT_EQ(blocked.exit_code, 1) << blocked.err;
  EXPECT_NE(blocked.err.find("error: tests/cli/blocked_edges.yaml: constraint: no pose on the "
                             "sides asked for is graspable by right_hand_grasp"),
            std::string::npos)
      << blocked.err;
  EXPECT_NE(blocked.err.find("the grasps found collide with canopy at "), std::string::npos)
      << blocked.err;
  const Result inside = runCli("validate tests/cli/object_in_base.yaml scenes/book_02.yaml");
  EXPECT_EQ(inside.exit_code, 1) << inside.err;
  EXPECT_NE(inside.err.find("error: tests/cli/object_in_base.yaml: world: crate intersects the "
                            "robot's fixed link herb_base"),
            std::string::npos)
      << inside.err;
  // The next file is still validated.
  const Output next = shellOutput("cd '" PGB_SOURCE_DIR "' && '" PGB_CLI
                                  "' validate tests/cli/object_in_base.yaml scenes/book_02.yaml "
                                  "2>/dev/null");
  EXPECT_EQ(next.exit_code, 1);
  EXPECT_NE(next.text.find("scenes/book_02.yaml: book scene 'book_02'"), std::string::npos)
      << next.text;
}

TEST(Cli, VersionExitsWithCode0) {
  const Result r = runCli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
