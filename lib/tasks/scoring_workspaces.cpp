#include "tasks/scoring_workspaces.h"

namespace pgb {

namespace {
bool sameScoring(const ChompOptions& a, const ChompOptions& b) {
  return a.n_points == b.n_points && a.smoothness == b.smoothness && a.epsilon_m == b.epsilon_m &&
         a.obstacle_weight == b.obstacle_weight && a.self_epsilon_m == b.self_epsilon_m &&
         a.self_weight == b.self_weight &&
         a.object_sphere_tolerance_m == b.object_sphere_tolerance_m;
}
}  // namespace

ChompOptions ScoringWorkspaces::scoringOptions(const ChompOptions& options) {
  ChompOptions o;
  o.n_points = options.n_points;
  o.smoothness = options.smoothness;
  o.epsilon_m = options.epsilon_m;
  o.obstacle_weight = options.obstacle_weight;
  o.self_epsilon_m = options.self_epsilon_m;
  o.self_weight = options.self_weight;
  o.object_sphere_tolerance_m = options.object_sphere_tolerance_m;
  return o;
}

ChompCosts ScoringWorkspaces::evaluate(const ChompProblem& problem, const ChompOptions& options,
                                       const MatX& xi) {
  const ChompOptions o = scoringOptions(options);
  std::unique_ptr<ChompWorkspace> ws;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (sameScoring((*it)->options, o)) {
        ws = std::move(*it);
        kept_.erase(it);
        break;
      }
  }
  if (!ws) ws = std::make_unique<ChompWorkspace>(problem, o);
  const ChompCosts c = ws->evaluate(xi, nullptr);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!closed_ && kept_.size() < kMaxKept) kept_.push_back(std::move(ws));
  return c;
}

void ScoringWorkspaces::close() {
  const std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  kept_.clear();
}

std::size_t ScoringWorkspaces::kept() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return kept_.size();
}

}  // namespace pgb
