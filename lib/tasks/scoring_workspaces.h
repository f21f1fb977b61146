// The workspaces transportCosts() scores trajectories on, kept per context for reuse: a
// ChompWorkspace holds megabytes of per-waypoint buffers, and building one for every score
// (every run of a batch is scored once) costs more than the evaluation itself
// (BM_ChompWorkspace/drill against BM_ChompEvaluate). Reuse does not change a score:
// ChompWorkspace::evaluate() writes every per-trajectory buffer before it reads it, and a kept
// workspace's weights and margins are its options' (tested against fresh workspaces bit for
// bit: Transport.ScoresOnKeptWorkspacesEqualScoresOnFreshOnes).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "chomp/chomp_workspace.h"

namespace pgb {

class ScoringWorkspaces {
 public:
  /// CHOMP's terms of xi under `options` (only what a score reads of them: scoringOptions()),
  /// on a kept workspace of equal scoring options, else on a new one, kept afterwards (at most
  /// kMaxKept). Every call on one context's keeper passes the same problem: the context's
  /// scoring problem (transportCosts()). Thread-safe; the evaluation runs outside the lock.
  ChompCosts evaluate(const ChompProblem& problem, const ChompOptions& options, const MatX& xi);
  /// Frees every kept workspace and keeps none from then on (their problem points into
  /// distance fields about to be freed).
  void close();
  /// Workspaces kept now.
  std::size_t kept() const;
  static constexpr std::size_t kMaxKept = 16;

  /// The options a score reads (ChompWorkspace's constructor and evaluate() with no start
  /// cost): n_points, smoothness, the margins and weights of the collision terms and the
  /// object's covering tolerance; every other field at its default.
  static ChompOptions scoringOptions(const ChompOptions& options);

 private:
  mutable std::mutex mutex_;
  bool closed_ = false;
  std::vector<std::unique_ptr<ChompWorkspace>> kept_;
};

}  // namespace pgb
