// CHOMP descends the objective it reports, on every bundled book case, and every algorithm
// is scored by that objective (lib/chomp/README.md): the whole single-protocol batch of the
// book scenes with the default options, and the H2 cases (alpha_sweep, alpha = 0) with
// Start-Set CHOMP seeded at Pre-Grasp CHOMP's result.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <thread>

#include "batch/batch.h"
#include "chomp/optimizer.h"
#include "tasks/transport.h"

namespace pgb::bench {
namespace {

std::vector<std::string> bookScenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PGB_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".yaml" && e.path().filename().string().rfind("book_", 0) == 0)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string tempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("pgb_descent_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}

struct Batch {
  std::vector<std::unique_ptr<SceneSetup>> setups;
  std::vector<RunRecord> records;
};

Batch runBooks(const RunnerOptions& options, Protocol protocol, const std::vector<double>& alphas,
               const std::string& name) {
  Batch b;
  std::vector<SceneSetup*> ptrs;
  for (const std::string& f : bookScenes()) {
    b.setups.push_back(std::make_unique<SceneSetup>(f, options));
    b.setups.back()->setPrecomputeThreads(2);
    ptrs.push_back(b.setups.back().get());
  }
  RunLog log(tempDir(name));
  BatchOptions batch;
  batch.jobs = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  batch.alphas = alphas;
  b.records = runBatch(ptrs, options, protocol, log, batch).records;
  return b;
}

bool isChomp(const std::string& a) {
  return a == "reconfiguration_chomp" || a == "pregrasp_chomp" || a == "startset_chomp";
}

TEST(BookDescent, EveryBundledCaseDescendsAndIsScoredByItsObjective) {
  RunnerOptions options;  // the defaults, those of configs/book.yaml
  options.algorithms = {"reconfiguration_chomp", "pregrasp_chomp", "startset_chomp"};
  const Batch b = runBooks(options, Protocol::Single, {}, "single");
  ASSERT_EQ(b.setups.size(), 9u);
  int runs = 0, scored = 0, no_trace = 0;
  for (const RunRecord& r : b.records) {
    if (!isChomp(r.algorithm)) continue;
    SCOPED_TRACE(r.scene + " seed " + std::to_string(r.seed) + " " + r.algorithm + " (" +
                 toString(r.status) + ": " + r.message + ")");
    if (!r.optimizer) {
      // Only a run that failed before CHOMP started (no grasp at o_tau) has no trace.
      EXPECT_EQ(r.algorithm, "pregrasp_chomp");
      EXPECT_FALSE(r.success);
      ++no_trace;
      continue;
    }
    ++runs;
    const OptimizerTrace& t = *r.optimizer;
    // The objective the line search descends never rises (a recovery starts a new one).
    EXPECT_EQ(t.rises, 0);
    if (t.recoveries == 0 && r.iterations < options.chomp.max_iterations) {
      // Without a recovery the run ended on a collision-free iterate or on a collision it
      // could not recover from (max_recoveries) at its least objective.
      EXPECT_LE(t.objective, t.objective_seed);
      EXPECT_EQ(t.objective, t.objective_min);
    }
    if (!std::isfinite(r.cost.total)) continue;
    // The optimiser's objective is the score up to the transport's share (algorithms.h).
    const double share = transportShare(r.alpha);
    const double expected =
        r.algorithm == "reconfiguration_chomp" ? r.cost.total / share : r.cost.transport;
    EXPECT_NEAR(t.objective, expected, 1e-9 * std::abs(expected));
    ++scored;
  }
  // Every case of the three algorithms ran CHOMP but the Pre-Grasp runs that failed before it
  // (no grasp at o*), and those are fewer than a third of its cases.
  EXPECT_EQ(runs + no_trace, 9 * 14 * 3);
  EXPECT_LT(no_trace, 9 * 14 / 3);
  EXPECT_GE(scored, runs * 9 / 10);
}

TEST(BookDescent, StartSetSeededAtPreGraspsResultNeverEndsAboveIt) {
  // H2 (alpha_sweep) at alpha = 0 on the cases of configs/book_h2.yaml: Pre-Grasp CHOMP's
  // trajectory starts on the surface, so it is a feasible seed for Start-Set CHOMP, whose
  // objective (U_T) is the one Pre-Grasp CHOMP was scored by.
  RunnerOptions options;
  options.max_seeds = 4;
  options.alphas = {0.0};
  options.alpha = 0.0;
  options.algorithms = {"pregrasp_chomp"};
  const Batch b = runBooks(options, Protocol::AlphaSweep, {0.0}, "h2");
  int compared = 0;
  for (const RunRecord& r : b.records) {
    // A collision-free seed: the exact checker sees it at iteration 0, and the result is the
    // collision-free iterate of least objective (lib/chomp/README.md, collision recovery).
    if (r.algorithm != "pregrasp_chomp" || r.trajectory.rows() == 0 || !r.success) continue;
    SCOPED_TRACE(r.scene + " seed " + std::to_string(r.seed));
    const SceneSetup* setup = nullptr;
    for (const auto& s : b.setups)
      if (s->context().scene().name == r.scene) setup = s.get();
    ASSERT_NE(setup, nullptr);
    const TaskContext& ctx = setup->context();
    const ChompOptions chomp = options.chompFor(Protocol::AlphaSweep);
    const double pregrasp = transportCosts(ctx, chomp, r.trajectory).total();
    EXPECT_NEAR(pregrasp, r.cost.transport, 1e-9 * pregrasp);
    // The surface piece the Pre-Grasp start lies on: the one of least residual.
    KinematicsData data(ctx.model());
    int surface = 0;
    double best = 1e300;
    for (int i = 0; i < static_cast<int>(ctx.scene().constraint.size()); ++i) {
      forwardKinematics(ctx.model(), data, r.trajectory.row(0).transpose());
      const double h = constraintResidual(ctx.model(), data, startConstraint(ctx, i));
      if (h < best) best = h, surface = i;
    }
    ASSERT_LE(best, 1e-6);
    const ChompResult s =
        optimizeTrajectory(transportProblem(ctx, surface, nullptr), chomp, r.trajectory);
    ASSERT_FALSE(s.cost_history.empty());
    // The seed's objective is Pre-Grasp's score (its projection changes nothing: it is on
    // the surface and within the limits), and descent ends at or below it.
    EXPECT_NEAR(s.cost_history.front(), pregrasp, 1e-6 * pregrasp);
    EXPECT_LE(s.costs.total(), s.cost_history.front());
    EXPECT_LE(transportCosts(ctx, chomp, s.trajectory).total(), pregrasp * (1 + 1e-9));
    ++compared;
  }
  EXPECT_GE(compared, 24) << "of the 36 H2 cases";
}

TEST(BookDescent, AtAlphaZeroReconfigurationAndStartSetAreOneOptimiser) {
  // At alpha = 0 Reconfiguration CHOMP's start cost has weight 0: its problem is Start-Set
  // CHOMP's, and one optimiser must treat both alike (every rule depends on the problem's
  // structure only), so every case gives the same trajectory, cost, status and trace.
  RunnerOptions options;
  options.alpha = 0.0;
  options.algorithms = {"reconfiguration_chomp", "startset_chomp"};
  const Batch b = runBooks(options, Protocol::Single, {}, "alpha0");
  std::map<std::pair<std::string, int>, const RunRecord*> startset;
  for (const RunRecord& r : b.records)
    if (r.algorithm == "startset_chomp") startset[{r.scene, r.seed}] = &r;
  int compared = 0;
  for (const RunRecord& r : b.records) {
    if (r.algorithm != "reconfiguration_chomp") continue;
    SCOPED_TRACE(r.scene + " seed " + std::to_string(r.seed));
    const auto it = startset.find({r.scene, r.seed});
    ASSERT_NE(it, startset.end());
    const RunRecord& s = *it->second;
    EXPECT_EQ(r.status, s.status);
    EXPECT_EQ(r.message, s.message);
    EXPECT_EQ(r.iterations, s.iterations);
    EXPECT_EQ(r.cost.total, s.cost.total);
    EXPECT_EQ(r.cost.transport, s.cost.transport);
    EXPECT_EQ(r.cost.reconfiguration, s.cost.reconfiguration);
    ASSERT_EQ(r.trajectory.rows(), s.trajectory.rows());
    EXPECT_TRUE(r.trajectory == s.trajectory);
    ASSERT_EQ(r.optimizer.has_value(), s.optimizer.has_value());
    if (r.optimizer) {
      EXPECT_EQ(r.optimizer->recoveries, s.optimizer->recoveries);
      EXPECT_EQ(r.optimizer->restarts, s.optimizer->restarts);
      EXPECT_EQ(r.optimizer->backtracks, s.optimizer->backtracks);
    }
    ++compared;
  }
  EXPECT_EQ(compared, 9 * 14);
}

}  // namespace
}  // namespace pgb::bench
