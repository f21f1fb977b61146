// The steps the book algorithms' runs share (experiment/algorithms.cpp: the CHOMP variants;
// experiment/baseline_runs.cpp: the OMPL baselines). Internal to lib/experiment.
#pragma once

#include <optional>
#include <string>

#include "chomp/optimizer.h"
#include "experiment/scene_setup.h"
#include "records/record.h"

namespace pgb::bench {

/// Fills cost, grasp pose, push path and status of an optimised trajectory whose start lies on
/// piece `surface`: the one scoring function, then the checks of experiment/run_checks.h, the
/// insertion, pushing reachability of o_tau and the push arm (the first failure found sets
/// the status).
void validateBookRun(SceneSetup& setup, const ChompResult& res, int surface,
                     const RunnerOptions& options, RunRecord& r);

struct InformedStart {
  MatX q;  ///< 1 x dof
  const Reconfiguration::Best* best = nullptr;
};

/// The start of Pre-Grasp CHOMP, and of every algorithm in the alpha_sweep protocol (paper
/// §VI-A2, H2: the cases whose seed starts at the optimal reconfiguration pose): the hand
/// holding the object at o* = argmin u_R* on the surface, by IK seeded with the seed's start
/// (then restarts from Rng(deriveSeed(master_seed, "informed_start/<start_key>")), with
/// start_key "<scene>/<seed>" for a case's first run, so all algorithms of a case get the same
/// configuration), put on the constraint piece by Newton steps. On failure fills r and returns
/// nullopt; prepare_s accumulates the time spent.
std::optional<InformedStart> informedStart(SceneSetup& setup, const std::string& start_key,
                                           const Seed& seed, const RunnerOptions& options,
                                           const ChompOptions& chomp, RunRecord& r,
                                           double& prepare_s);

/// One run of an OMPL baseline (experiment/baseline_runs.cpp).
void runBaseline(SceneSetup& setup, const Seed& seed, const std::string& start_key,
                 const std::string& algorithm, Protocol protocol, const RunnerOptions& options,
                 bool charge_cost_map, RunRecord& r);

}  // namespace pgb::bench
