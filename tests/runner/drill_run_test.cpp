// A drill run on drill_01 with a small iteration budget: the record round-trips through its
// JSON form, the trace follows the optimizer's steps (the iteration observer), a larger beta_f
// lowers u_f, limits derated far enough give status torque, and the config's drill map is read
// strictly.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "experiment/drill.h"

namespace pgb::bench {
namespace {

const std::string kScene = std::string(PGB_SOURCE_DIR) + "/scenes/drill_01.yaml";

RunnerOptions smallOptions() {
  RunnerOptions o;
  o.max_seeds = 1;
  o.drill.chomp.n_points = 31;
  o.drill.chomp.max_iterations = 30;
  o.drill.beta_f = {0.0, 1.0};
  o.drill.beta_d = {20.0};
  return o;
}

SceneSetup& setup() {
  static SceneSetup s(kScene, smallOptions());
  return s;
}

// A broken invariant (here a seed index out of range) is a bug: it is thrown on to stop the
// batch, not recorded as a run with status error. Other exceptions still become records.
TEST(DrillRun, LogicErrorsAreThrownOnNotRecorded) {
  const RunnerOptions o = smallOptions();
  EXPECT_THROW(runDrill(setup(), 99, o.drill.weights()[0], o), std::out_of_range);
}

// The key holds the scene's content hash.
TEST(DrillRun, KeyHoldsTheSceneContentHash) {
  const RunnerOptions o = smallOptions();
  const RunRecord r = newDrillRecord(setup(), 0, o.drill.weights()[0], o);
  EXPECT_EQ(r.key, runKey(r.scene, 0, r.algorithm, r.protocol, r.alpha, configHash(r.options),
                          setup().context().scene().contentHash()));
  EXPECT_NE(r.key, runKey(r.scene, 0, r.algorithm, r.protocol, r.alpha, configHash(r.options)));
}

TEST(DrillRun, RecordTraceAndTorqueCost) {
  const RunnerOptions o = smallOptions();
  const DrillRun a = runDrill(setup(), 0, o.drill.weights()[0], o);
  const DrillRun b = runDrill(setup(), 0, o.drill.weights()[1], o);
  for (const DrillRun* r : {&a, &b}) {
    ASSERT_NE(r->record.status, RunStatus::Error) << r->record.message;
    EXPECT_EQ(r->record.task, TaskType::Drill);
    EXPECT_EQ(r->record.key, newDrillRecord(setup(), 0, r->trace.weights, o).key);
    // One step per iteration plus the projected seed; the last one is o_tau.
    ASSERT_EQ(static_cast<int>(r->trace.steps.size()), r->record.iterations + 1);
    EXPECT_NEAR(r->trace.steps.back().x, r->trace.grasp.x, 1e-12);
    EXPECT_NEAR(r->trace.steps.back().theta, r->trace.grasp.theta, 1e-12);
    EXPECT_NEAR(r->record.grasp_pose.y, r->trace.grasp.y, 1e-12);
    ASSERT_EQ(r->record.push_path.size(), 2u);
    EXPECT_NEAR(r->record.push_path[0].x, r->trace.start.x, 1e-12);
    EXPECT_NEAR(
        r->record.cost.reconfiguration,
        r->trace.weights.beta_f * r->trace.parts.u_f + r->trace.weights.beta_d * r->trace.parts.u_d,
        1e-9 * (1 + r->record.cost.reconfiguration));
    EXPECT_NEAR(r->record.cost.total, r->record.cost.transport + r->record.cost.reconfiguration,
                1e-9 * r->record.cost.total);
    const RunRecord back = recordFromJson(toJson(r->record));
    EXPECT_EQ(back.status, r->record.status);
    EXPECT_EQ(back.algorithm, drillAlgorithm(r->trace.weights));
    EXPECT_TRUE(toJson(r->trace).contains("steps"));
    // The record carries the trace, and it survives the round trip.
    EXPECT_EQ(r->record.drill, toJson(r->trace));
    EXPECT_EQ(back.drill, r->record.drill);
  }
  EXPECT_NE(a.record.key, b.record.key);
  // The torque cost's weight pulls the drill to a pose of lower u_f than without it.
  EXPECT_LT(b.trace.parts.u_f, a.trace.parts.u_f);
  EXPECT_LT(b.trace.parts.u_f, b.trace.seed_parts.u_f);
}

TEST(DrillRun, DeratedLimitsGiveStatusTorque) {
  RunnerOptions o = smallOptions();
  o.drill.torque_limit_fraction = 0.1;  // the shoulder alone needs more than 10 % of its limit
  const DrillRun r = runDrill(setup(), 0, o.drill.weights()[0], o);
  // The case reaches the torque check: its lift is collision-free (the check runs last).
  ASSERT_NE(r.record.status, RunStatus::Collision) << r.record.message;
  EXPECT_EQ(r.record.status, RunStatus::Torque) << r.record.message;
  EXPECT_FALSE(r.record.success);
  EXPECT_FALSE(r.trace.torque.feasible);
  EXPECT_GT(r.trace.torque.max_ratio, 1.0);
  EXPECT_NE(r.record.message.find("joint"), std::string::npos);
  EXPECT_EQ(recordFromJson(toJson(r.record)).status, RunStatus::Torque);
  EXPECT_STREQ(toString(RunStatus::Torque), "torque");
}

TEST(DrillOptions, ReadStrictly) {
  const YamlNode ok = YamlNode::parse(
      "max_seeds: 2\ndrill: {chomp: {lambda: 500.0}, sweep: beta_f, beta_f: [0.1, 1], "
      "beta_d: 20, torque_limit_fraction: 0.5}\n",
      "d.yaml");
  const RunnerOptions o = runnerOptionsFromYaml(ok);
  EXPECT_EQ(o.max_seeds, 2);
  EXPECT_EQ(o.drill.chomp.lambda, 500.0);
  EXPECT_EQ(o.chomp.lambda, RunnerOptions{}.chomp.lambda);  // the book's are not touched
  EXPECT_EQ(o.drill.chomp.n_points, drillChompDefaults().n_points);
  const std::vector<DrillWeights> w = o.drill.weights();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].beta_f, 1.0);
  EXPECT_EQ(w[1].beta_d, 20.0);
  EXPECT_EQ(o.drill.torque_limit_fraction, 0.5);
  EXPECT_EQ(o.drill.sweep, "beta_f");
  // A product, beta_f outermost.
  RunnerOptions p;
  p.drill.beta_f = {1, 2};
  p.drill.beta_d = {3, 4, 5};
  ASSERT_EQ(p.drill.weights().size(), 6u);
  EXPECT_EQ(p.drill.weights()[4].beta_f, 2.0);
  EXPECT_EQ(p.drill.weights()[4].beta_d, 4.0);
  // Each bad value is named with its line, column and key.
  const std::vector<std::pair<const char*, const char*>> bad = {
      {"drill: {beta_f: []}\n",
       "d.yaml:1:17: drill.beta_f: expected a number >= 0 or a list of distinct numbers >= 0, got "
       "[]"},
      {"drill: {beta_f: [-1]}\n", "d.yaml:1:18: drill.beta_f[0]: expected a number >= 0, got -1"},
      {"drill: {beta_d: [1, 1]}\n",
       "d.yaml:1:21: drill.beta_d[1]: expected a weight not listed before, got 1"},
      {"drill: {colour: red}\n", "colour"},
      {"drill: {torque_limit_fraction: 0}\n",
       "d.yaml:1:32: drill.torque_limit_fraction: expected a number > 0, got 0"},
      {"drill: {chomp: {lambda: -1}}\n",
       "d.yaml:1:25: drill.chomp.lambda: expected a number > 0, got -1"},
      {"drill: {chomp: {colour: 1}}\n", "colour"},
      {"drill: [1]\n", "d.yaml:1:8: drill: expected a map of drill options"},
      {"drill: {fd_step_rad: 0.5}\n", "fd_step_rad: expected a number in (0, 0.1)"},
  };
  for (const auto& [text, message] : bad) {
    try {
      runnerOptionsFromYaml(YamlNode::parse(text, "d.yaml"));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
          << text << " -> " << e.what();
    }
  }
}

}  // namespace
}  // namespace pgb::bench
