// A drill run on drill_01 with a small iteration budget: the record round-trips through its
// JSON form, the trace follows the optimizer's steps (the iteration observer), a larger beta_f
// lowers u_f, limits derated far enough give status torque, and the config is read strictly.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/drill.h"
#include "core/error.h"

namespace pgb::bench {
namespace {

const std::string kScene = std::string(PGB_SOURCE_DIR) + "/scenes/drill_01.yaml";

DrillOptions smallOptions() {
  DrillOptions o;
  o.runner.max_seeds = 1;
  o.runner.chomp.n_points = 31;
  o.runner.chomp.max_iterations = 30;
  o.runner.chomp.lambda = 1000.0;
  o.weights = {{0.0, 20.0}, {1.0, 20.0}};
  return o;
}

SceneSetup& setup() {
  static SceneSetup s(kScene, smallOptions().runner, "", drillContextOptions());
  return s;
}

TEST(DrillRun, RecordTraceAndTorqueCost) {
  const DrillOptions o = smallOptions();
  const DrillRun a = runDrill(setup(), 0, o.weights[0], o);
  const DrillRun b = runDrill(setup(), 0, o.weights[1], o);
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
  }
  EXPECT_NE(a.record.key, b.record.key);
  // The torque cost's weight pulls the drill to a pose of lower u_f than without it.
  EXPECT_LT(b.trace.parts.u_f, a.trace.parts.u_f);
  EXPECT_LT(b.trace.parts.u_f, b.trace.seed_parts.u_f);
}

TEST(DrillRun, DeratedLimitsGiveStatusTorque) {
  DrillOptions o = smallOptions();
  o.torque_limit_fraction = 0.1;  // the shoulder alone needs more than 10 % of its limit
  const DrillRun r = runDrill(setup(), 0, o.weights[0], o);
  if (r.record.status == RunStatus::Collision) GTEST_SKIP() << "collision comes first";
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
      "runner: {max_seeds: 2, chomp: {lambda: 1000.0}}\nsweep: beta_f\n"
      "weights: [{beta_f: 0.1, beta_d: 20}, {beta_f: 1, beta_d: 20}]\n"
      "torque_limit_fraction: 0.5\n",
      "d.yaml");
  const DrillOptions o = drillOptionsFromYaml(ok);
  EXPECT_EQ(o.runner.max_seeds, 2);
  EXPECT_EQ(o.runner.chomp.lambda, 1000.0);
  ASSERT_EQ(o.weights.size(), 2u);
  EXPECT_EQ(o.weights[1].beta_f, 1.0);
  EXPECT_EQ(o.torque_limit_fraction, 0.5);
  for (const char* bad : {"weights: []\n", "weights: [{beta_f: -1, beta_d: 1}]\n",
                          "weights: [{beta_f: 1}]\n", "weights: [{beta_f: 1, beta_d: 1, x: 2}]\n",
                          "colour: red\nweights: [{beta_f: 1, beta_d: 1}]\n",
                          "torque_limit_fraction: 0\nweights: [{beta_f: 1, beta_d: 1}]\n"})
    EXPECT_THROW(drillOptionsFromYaml(YamlNode::parse(bad, "d.yaml")), InputError) << bad;
}

}  // namespace
}  // namespace pgb::bench
