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

// Runs the binary from the source directory with `args` (shell words), stdout discarded.
Result runCli(const std::string& args) {
  const std::string cmd = "cd '" PGB_SOURCE_DIR "' && '" PGB_CLI "' " + args + " 2>&1 >/dev/null";
  Result r;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.err.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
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
     "error: unknown command 'frobnicate' (commands: check, export-ompl, geometry, merge, optimize, push, robot, run, seeds, sweep, validate)"},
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
     "error: scenes/book_99.yaml: expected a scene file, got nothing"},
    {"nonexistent_config", "run scenes/book_01.yaml --config configs/missing.yaml --out {OUT}",
     "error: configs/missing.yaml: cannot open file for reading"},
    {"bad_config", "run scenes/book_01.yaml --config tests/bench/bad_configs/alpha_out_of_range.yaml --out {OUT}",
     "error: tests/bench/bad_configs/alpha_out_of_range.yaml:16:8: alpha: expected a number in [0, 1], got 1.5"},
    {"validate_nonexistent_scene", "validate scenes/book_99.yaml",
     "error: scenes/book_99.yaml: cannot open scene file for reading"},
    {"validate_bad_scene", "validate tests/scene/bad/bad_task.yaml",
     "error: tests/scene/bad/bad_task.yaml:2:7: task: expected one of book, drill, got shelf"},
    {"export_ompl_without_out", "export-ompl {OUT}", "--out is required"},
    {"export_ompl_nonexistent_dir", "export-ompl {OUT} --out {OUT}/bench.log",
     "error: {OUT}/runs.jsonl: cannot read the run log"},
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
     "error: {OUT}/t.json: cannot read the file"},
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

TEST(Cli, VersionExitsWithCode0) {
  const Result r = runCli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
