// The OMPL baselines (lib/baselines/ompl_baselines.h) in the runner, on book_01: their paths are
// free of collision by the exact checker (checked here more finely than the validation does)
// and within the joint limits, their reported costs are the shared cost function applied to
// the returned trajectory, their records do not depend on repetition or threads, and they
// are selectable by name in a config while bad names are still refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "baselines/ompl_baselines.h"
#include "batch/batch.h"
#include "batch/merge.h"
#include "core/error.h"
#include "robot/kinematics.h"
#include "tasks/transport.h"

namespace pgb::bench {
namespace {

const std::string kScene = std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml";

RunnerOptions baselineOptions() {
  RunnerOptions o;
  o.max_seeds = 2;
  o.algorithms = {"pregrasp_rrtconnect", "startset_rrtconnect", "pregrasp_rrtstar"};
  o.ompl.start_states = 4;
  o.ompl.rrtstar_iterations = 600;
  return o;
}

SceneSetup& setup() {
  static SceneSetup s(kScene, baselineOptions());
  return s;
}

const RunRecord& record(const std::string& algorithm) {
  static std::map<std::string, RunRecord> cache;
  auto it = cache.find(algorithm);
  if (it == cache.end())
    it = cache
             .emplace(algorithm,
                      runAlgorithm(setup(), 0, algorithm, Protocol::Single, baselineOptions()))
             .first;
  return it->second;
}

// The path of a successful record: free of collision by the exact checker, within the joint
// limits, CHOMP's waypoint count, at the goal.
void expectValidPath(const RunRecord& r) {
  const TaskContext& ctx = setup().context();
  const RobotModel& model = ctx.model();
  ASSERT_EQ(r.trajectory.rows(), baselineOptions().chomp.n_points);
  ASSERT_EQ(r.trajectory.cols(), model.dof());
  KinematicsData data(model);
  int segment = -1;
  // At the validation's step, the test of every algorithm's success (OMPL's motion validator
  // checks other points, a quarter of it apart: a contact thinner than that spacing can lie
  // between its points and still be found by a check elsewhere, so a finer check than the
  // validation's is not a property of the planner).
  const CollisionReport c =
      ctx.checker().checkTrajectory(r.trajectory, data, baselineOptions().check_step_rad, &segment);
  EXPECT_FALSE(c.collision) << c.pair << " on segment " << segment;
  for (Eigen::Index t = 0; t < r.trajectory.rows(); ++t)
    for (int j = 0; j < model.dof(); ++j) {
      EXPECT_GE(r.trajectory(t, j), model.lowerLimits()[j]) << "waypoint " << t << " joint " << j;
      EXPECT_LE(r.trajectory(t, j), model.upperLimits()[j]) << "waypoint " << t << " joint " << j;
    }
  EXPECT_EQ(VecX(r.trajectory.row(r.trajectory.rows() - 1).transpose()), setup().seeds().goal);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.time_s, 0.0);
  EXPECT_GT(r.push_path.size(), 0u);
}

// The costs of a successful record, recomputed from its trajectory by the shared functions
// (one formula, whether the start is fixed or free).
void expectSharedCost(const RunRecord& r) {
  const TaskContext& ctx = setup().context();
  const RunnerOptions o = baselineOptions();
  KinematicsData data(ctx.model());
  const VecX q0 = r.trajectory.row(0).transpose();
  const ChompCosts u = transportCosts(ctx, o.chomp, r.trajectory);
  EXPECT_NEAR(r.cost.transport, u.smoothness + u.obstacle + u.self,
              1e-12 * std::abs(r.cost.transport));
  // The trajectory moves: the smoothness term is not zero.
  EXPECT_GT(u.smoothness, 0.0);
  const Pose2 o_tau = planarOf(ctx.objectPose(q0, data));
  EXPECT_NEAR(r.grasp_pose.x, o_tau.x, 1e-12);
  EXPECT_NEAR(r.grasp_pose.y, o_tau.y, 1e-12);
  const double rec = o.cost_scale_per_m * setup().startCost().value(o_tau, nullptr);
  EXPECT_NEAR(r.cost.reconfiguration, rec, 1e-9 * std::abs(rec));
  EXPECT_GT(r.cost.reconfiguration, 0.0);
  EXPECT_NEAR(r.cost.total, o.alpha * rec + (1 - o.alpha) * r.cost.transport,
              1e-9 * std::abs(r.cost.total));
}

class EveryRrtConnect : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRrtConnect, PathIsCollisionFreeWithinLimitsAndEndsAtTheGoal) {
  const RunRecord& r = record(GetParam());
  ASSERT_TRUE(r.success) << toString(r.status) << ": " << r.message;
  expectValidPath(r);
}

TEST_P(EveryRrtConnect, ReportedCostIsTheSharedCostOfItsTrajectory) {
  const RunRecord& r = record(GetParam());
  ASSERT_TRUE(r.success) << toString(r.status) << ": " << r.message;
  expectSharedCost(r);
}

INSTANTIATE_TEST_SUITE_P(Baselines, EveryRrtConnect,
                         ::testing::Values("pregrasp_rrtconnect", "startset_rrtconnect"));

// RRT* runs a fixed number of iterations and need not have reached the goal by then: a
// success is checked as the others, a failure must be the planner's timeout.
TEST(Baselines, RrtStarIsScoredAsTheOthersOrTimesOut) {
  const RunRecord& r = record("pregrasp_rrtstar");
  EXPECT_EQ(r.iterations, baselineOptions().ompl.rrtstar_iterations);
  if (r.success) {
    expectValidPath(r);
    expectSharedCost(r);
    // From the same IK solution at o* as Pre-Grasp RRT-Connect.
    EXPECT_EQ(VecX(r.trajectory.row(0).transpose()),
              VecX(record("pregrasp_rrtconnect").trajectory.row(0).transpose()));
  } else {
    EXPECT_EQ(r.status, RunStatus::Timeout);
    EXPECT_NE(r.message.find("RRT* found no path"), std::string::npos) << r.message;
    EXPECT_EQ(r.trajectory.rows(), 0);
  }
}

TEST(Baselines, PregraspStartsAtTheArgminAndStartSetAtOneOfItsStarts) {
  const RunRecord& pre = record("pregrasp_rrtconnect");
  ASSERT_TRUE(pre.success) << pre.message;
  const auto& best = setup().argmin();
  ASSERT_TRUE(best.has_value());
  const Pose2 o_star = planarOf(best->pose);
  EXPECT_NEAR(pre.grasp_pose.x, o_star.x, 1e-3);
  EXPECT_NEAR(pre.grasp_pose.y, o_star.y, 1e-3);
  EXPECT_EQ(pre.options["ompl_run"]["starts"].get<int>(), 1);
  const RunRecord& ss = record("startset_rrtconnect");
  ASSERT_TRUE(ss.success) << ss.message;
  // Of the 4 starts drawn, those on the surface within the limits, collision-free and with a
  // reachable o_tau are planned from.
  const int starts = ss.options["ompl_run"]["starts"].get<int>();
  EXPECT_GE(starts, 2);
  EXPECT_LE(starts, 4);
  const int reached = ss.options["ompl_run"]["start_reached"].get<int>();
  EXPECT_LT(reached, starts);
  // The path leaves from a start of the kind drawn: the seed's own start (index 0) or one put
  // on a piece of the surface, collision-free, with its pose reachable by pushing.
  const TaskContext& ctx = setup().context();
  const VecX q0 = ss.trajectory.row(0).transpose();
  // (the seed's start put on its piece by Newton steps moves by micro-radians; a drawn start
  // is elsewhere on the surface)
  const double from_seed = (q0 - setup().seeds().seeds.at(0).start).cwiseAbs().maxCoeff();
  if (reached == 0) {
    EXPECT_LT(from_seed, 1e-4);
  } else {
    EXPECT_GT(from_seed, 1e-2);
  }
  KinematicsData data(ctx.model());
  double residual = 1e300;
  for (int i = 0; i < static_cast<int>(ctx.scene().constraint.size()); ++i) {
    forwardKinematics(ctx.model(), data, q0);
    residual = std::min(residual, constraintResidual(ctx.model(), data, startConstraint(ctx, i)));
  }
  EXPECT_LE(residual, baselineOptions().constraint_tolerance);
  EXPECT_FALSE(ctx.checker().check(q0, data).collision);
  EXPECT_TRUE(setup().reconfiguration().costMap().reachable(ss.grasp_pose));
  // Start-Set's start is not Pre-Grasp's: it is charged another reconfiguration cost.
  EXPECT_NE(ss.cost.reconfiguration, pre.cost.reconfiguration);
}

TEST(Baselines, RecordsAreTheSameRunTwiceAndInTwoThreads) {
  const RunnerOptions o = baselineOptions();
  for (const std::string a : {"pregrasp_rrtconnect", "startset_rrtconnect"}) {
    SCOPED_TRACE(a);
    const RunRecord& first = record(a);
    // Two threads at once, each on its own seed and on the other's, so OMPL's process-global
    // seed sequence is drawn in an interleaved order.
    SceneSetup& scene = setup();
    RunRecord again[4];
    std::thread t0([&] {
      again[0] = runAlgorithm(scene, 0, a, Protocol::Single, o);
      again[2] = runAlgorithm(scene, 1, a, Protocol::Single, o);
    });
    std::thread t1([&] {
      again[1] = runAlgorithm(scene, 1, a, Protocol::Single, o);
      again[3] = runAlgorithm(scene, 0, a, Protocol::Single, o);
    });
    t0.join();
    t1.join();
    for (const RunRecord* r : {&again[0], &again[3]}) {
      EXPECT_EQ(r->key, first.key);
      ASSERT_EQ(r->trajectory.rows(), first.trajectory.rows());
      EXPECT_TRUE(r->trajectory == first.trajectory);
      EXPECT_EQ(withoutTimings(*r), withoutTimings(first));
    }
    EXPECT_EQ(withoutTimings(again[1]), withoutTimings(again[2]));
    ASSERT_EQ(again[1].trajectory.rows(), again[2].trajectory.rows());
    EXPECT_TRUE(again[1].trajectory == again[2].trajectory);
    // Different seeds, different records: the comparison above can fail.
    EXPECT_NE(withoutTimings(again[1]), withoutTimings(first));
  }
}

TEST(Baselines, TimeMatchedAndAlphaSweepRunTheBaselines) {
  RunnerOptions o = baselineOptions();
  o.max_seeds = 1;
  o.algorithms = {"pregrasp_chomp", "pregrasp_rrtconnect"};
  o.chomp.n_points = 31;
  o.chomp.max_iterations = 30;
  SceneSetup& s = setup();
  const std::vector<CaseRun> tm = runCase(s, 0, o, Protocol::TimeMatched, {});
  ASSERT_EQ(tm.size(), 2u);
  for (const CaseRun& c : tm) EXPECT_EQ(c.record.protocol, Protocol::TimeMatched);
  const RunRecord& rrt = tm[1].record;
  EXPECT_EQ(rrt.algorithm, "pregrasp_rrtconnect");
  ASSERT_TRUE(rrt.success) << rrt.message;
  EXPECT_EQ(rrt.trajectory.rows(), 31);
  // The budget is the slower first run: the faster algorithm restarted until it had spent
  // about as much, so neither spent much less than the other.
  EXPECT_GT(std::min(tm[0].record.time_s, rrt.time_s),
            0.5 * std::max(tm[0].record.time_s, rrt.time_s) - 0.05);
  o.algorithms = {"startset_rrtconnect"};
  o.alpha = 1.0;
  const std::vector<CaseRun> sweep = runCase(s, 0, o, Protocol::AlphaSweep, {});
  ASSERT_EQ(sweep.size(), 1u);
  const RunRecord& r = sweep[0].record;
  ASSERT_TRUE(r.success) << r.message;
  // alpha 1: the total is the reconfiguration cost and the transport's floor share (eq. 2 as
  // lib/chomp/README.md scores it).
  EXPECT_NEAR(r.cost.total, r.cost.reconfiguration + transportShare(1.0) * r.cost.transport,
              1e-12 * r.cost.total);
  EXPECT_EQ(transportShare(1.0), 1e-3);
}

RunnerOptions fromYaml(const std::string& text) {
  return runnerOptionsFromYaml(YamlNode::parse(text, "c.yaml"));
}

std::string errorOf(const std::string& text) {
  try {
    fromYaml(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A start OMPL judges invalid (here beyond a joint limit) is reported as such, which the
// runner records as unreachable, not as a timeout.
TEST(Baselines, AnInvalidStartIsReportedAsSuch) {
  const TaskContext& ctx = setup().context();
  const VecX goal = setup().seeds().goal;
  VecX start = goal;
  start[0] = ctx.model().upperLimits()[0] + 0.5;
  const OmplPlanResult r = planOmpl(ctx, {start}, goal, OmplPlanner::RrtConnect,
                                    baselineOptions().ompl, 31, 0.04, 10.0, 1);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.invalid_start) << r.message;
  EXPECT_FALSE(r.timeout);
}

TEST(Baselines, SelectableByNameInAConfigAndBadNamesRejected) {
  const RunnerOptions o = fromYaml(
      "algorithms: [pregrasp_chomp, pregrasp_rrtconnect, startset_rrtconnect, "
      "pregrasp_rrtstar]\nompl: {start_states: 3, rrtstar_iterations: 50, simplify: false}\n");
  EXPECT_EQ(o.algorithms, (std::vector<std::string>{"pregrasp_chomp", "pregrasp_rrtconnect",
                                                    "startset_rrtconnect", "pregrasp_rrtstar"}));
  EXPECT_EQ(o.ompl.start_states, 3);
  EXPECT_EQ(o.ompl.rrtstar_iterations, 50);
  EXPECT_FALSE(o.ompl.simplify);
  EXPECT_TRUE(toJson(o).contains("ompl"));
  // The default list and its keys are those of the CHOMP variants.
  EXPECT_EQ(RunnerOptions{}.algorithms, defaultAlgorithms());
  EXPECT_FALSE(toJson(RunnerOptions{}).contains("ompl"));
  EXPECT_NE(errorOf("algorithms: [pregrasp_rrt_connect]\n").find("c.yaml:1:14: algorithms[0]"),
            std::string::npos)
      << errorOf("algorithms: [pregrasp_rrt_connect]\n");
  EXPECT_NE(errorOf("algorithms: [rrtconnect]\n").find("pregrasp_rrtstar, got rrtconnect"),
            std::string::npos);
  EXPECT_NE(errorOf("ompl: {start_state: 3}\n").find("unknown key start_state"), std::string::npos);
  EXPECT_NE(errorOf("ompl: {start_states: 0}\n").find("c.yaml:1:22: ompl.start_states"),
            std::string::npos)
      << errorOf("ompl: {start_states: 0}\n");
  // The baseline config: every CHOMP variant, then the RRT-Connect baselines.
  const RunnerOptions book =
      loadRunnerOptions(std::string(PGB_SOURCE_DIR) + "/configs/book_baselines.yaml");
  std::vector<std::string> expected = defaultAlgorithms();
  expected.insert(expected.end(), {"pregrasp_rrtconnect", "startset_rrtconnect"});
  EXPECT_EQ(book.algorithms, expected);
}

}  // namespace
}  // namespace pgb::bench
