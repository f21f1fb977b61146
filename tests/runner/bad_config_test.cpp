// Every file in tests/bench/bad_configs/ is configs/book.yaml with exactly one defect;
// loading it must fail with exactly the message listed here (file:line:column: key
// path: expected ..., got ...).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/bad_files.h"
#include "core/error.h"
#include "records/runner_options.h"

namespace pgb::bench {
namespace {

const std::string kBadDir = std::string(PGB_SOURCE_DIR) + "/tests/bench/bad_configs/";

using BadCase = test::BadFile;

// clang-format off
const BadCase kCases[] = {
    {"algorithms_not_a_list.yaml",
     "algorithms_not_a_list.yaml:24:13: algorithms: expected a list of 1 or more algorithms, got best_of"},
    // 40000 digits: the number check once recursed per character and overflowed the stack.
    {"alpha_long_number.yaml",
     "alpha_long_number.yaml:17:8: alpha: expected a finite number, got 111111111111111111111111111111111111111111111111111111111111..."},
    {"alpha_out_of_range.yaml",
     "alpha_out_of_range.yaml:17:8: alpha: expected a number in [0, 1], got 1.5"},
    {"alpha_quoted.yaml",
     "alpha_quoted.yaml:17:8: alpha: expected a number, got \"0.5\""},
    {"alphas_out_of_range.yaml",
     "alphas_out_of_range.yaml:23:32: alphas[4]: expected a number in [0, 1], got 1.25"},
    {"chomp_not_a_map.yaml",
     "chomp_not_a_map.yaml:2:8: chomp: expected a map of CHOMP options, got [101, velocity]"},
    {"convergence_window_zero.yaml",
     "convergence_window_zero.yaml:14:23: chomp.convergence_window: expected an integer >= 1, got 0"},
    {"duplicate_algorithm.yaml",
     "duplicate_algorithm.yaml:24:69: algorithms[3]: expected an algorithm not listed before, got pregrasp_chomp"},
    {"duplicate_alpha.yaml",
     "duplicate_alpha.yaml:23:26: alphas[3]: expected a weighting not listed before, got 0.25"},
    {"duplicate_key.yaml",
     "duplicate_key.yaml:27:1: alpha: expected each key once, got it twice"},
    {"empty.yaml",
     "empty.yaml:1:1: expected a map of runner options, got null"},
    {"equal_iterations_zero.yaml",
     "equal_iterations_zero.yaml:28:19: equal_iterations: expected an integer >= 1, got 0"},
    {"lambda_negative.yaml",
     "lambda_negative.yaml:5:11: chomp.lambda: expected a number > 0, got -100"},
    {"master_seed_negative.yaml",
     "master_seed_negative.yaml:25:14: master_seed: expected a non-negative integer, got -1"},
    {"max_iterations_overflow.yaml",
     "max_iterations_overflow.yaml:12:19: chomp.max_iterations: expected an integer within int range, got 20000000000"},
    {"n_points_not_integer.yaml",
     "n_points_not_integer.yaml:3:13: chomp.n_points: expected an integer, got 101.5"},
    {"no_algorithms.yaml",
     "no_algorithms.yaml:24:13: algorithms: expected a list of 1 or more algorithms, got []"},
    {"smoothness_unknown.yaml",
     "smoothness_unknown.yaml:4:15: chomp.smoothness: expected velocity or acceleration, got jerk"},
    {"time_limit_infinite.yaml",
     "time_limit_infinite.yaml:15:17: chomp.time_limit_s: expected a finite number, got .inf"},
    {"unknown_algorithm.yaml",
     "unknown_algorithm.yaml:24:37: algorithms[1]: expected one of reconfiguration_chomp, pregrasp_chomp, startset_chomp, best_of, pregrasp_rrtconnect, startset_rrtconnect, pregrasp_rrtstar, got rrt_connect"},
    {"unknown_chomp_key.yaml",
     "unknown_chomp_key.yaml:5:3: chomp.lamda: expected one of the keys {n_points, smoothness, lambda, epsilon_m, obstacle_weight, self_epsilon_m, self_weight, max_joint_step_rad, max_start_step_m, max_iterations, relative_tolerance, convergence_window, sufficient_decrease, max_backtracks, time_limit_s, constraint_tolerance, max_newton_steps, max_limit_corrections, object_sphere_tolerance_m, collision_check_interval, max_recoveries, planner_restarts, recovery_weight_factor, recovery_iterations, recovery_perturbation_rad}, got unknown key lamda"},
    {"push_resolution_too_large.yaml",
     "push_resolution_too_large.yaml:32:17: push.resolution_m: expected a number in [0.001, 0.1], got 0.5"},
    {"context_ik_unknown_key.yaml",
     "context_ik_unknown_key.yaml:32:5: context.ik.restart: expected one of the keys {max_iterations, restarts, position_tolerance_m, orientation_tolerance_rad, damping, max_step_rad}, got unknown key restart"},
    {"unknown_top_key.yaml",
     "unknown_top_key.yaml:17:1: alhpa: expected one of the keys {chomp, alpha, cost_scale_per_m, algorithms, master_seed, max_seeds, alphas, equal_iterations, grasp_attempts, arm_aware_push, check_step_rad, joint_tolerance_rad, constraint_tolerance, run_time_limit_s, drill, ompl, push, push_arm, context}, got unknown key alhpa"},
    {"yaml_syntax_error.yaml",
     "yaml_syntax_error.yaml:24:11: expected valid YAML, got a syntax error: end of sequence flow not found"},
};
// clang-format on

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, FailsWithExactMessage) {
  const BadCase& c = GetParam();
  try {
    loadRunnerOptions(kBadDir + c.file);
    FAIL() << c.file << " loaded without error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kBadDir + c.message);
    EXPECT_EQ(e.where().file, kBadDir + c.file);
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadConfig, ::testing::ValuesIn(kCases), test::badFileTestName);

// Every bad file has an entry, so none goes untested.
TEST(BadConfigTable, CoversEveryFile) { test::expectTableCoversDirectory(kCases, kBadDir, 12); }

}  // namespace
}  // namespace pgb::bench
