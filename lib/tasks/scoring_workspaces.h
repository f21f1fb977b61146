// The workspaces transportCosts() scores trajectories on, kept per context for reuse: a
// ChompWorkspace holds megabytes of per-waypoint buffers, and building one for every score
// (every run of a batch is scored once, some twice) cost more than the evaluation itself.
// Reuse does not change a score: ChompWorkspace::evaluate() writes every buffer it reads.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "chomp/chomp_workspace.h"

namespace pgb {

class ScoringWorkspaces {
 public:
  /// A workspace of `problem` and `options`, taken from those kept when one was built with
  /// equal options (every field), else built; give it back with put(). Thread-safe. Every
  /// call of one context's keeper passes the same problem (transportCosts(): the context's
  /// transport problem with a fixed start).
  std::unique_ptr<ChompWorkspace> take(const ChompProblem& problem, const ChompOptions& options);
  void put(std::unique_ptr<ChompWorkspace> ws);
  /// Frees every kept workspace (their problem points into fields about to be freed).
  void clear();

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<ChompWorkspace>> kept_;
};

}  // namespace pgb
