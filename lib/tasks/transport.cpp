#include "tasks/transport.h"

#include <variant>

#include "chomp/chomp_workspace.h"
#include "tasks/scoring_workspaces.h"

namespace pgb {

StartConstraint startConstraint(const TaskContext& ctx, int surface) {
  const ConstraintSurface& c = ctx.scene().constraint.at(static_cast<size_t>(surface));
  StartConstraint sc;
  sc.frame = c.frame;
  sc.select = c.select;
  sc.grasp = ctx.grasp();
  sc.tip_link = ctx.tipLink();
  sc.free_min = c.free_min;
  sc.free_max = c.free_max;
  return sc;
}

StartConstraint objectPoseConstraint(const TaskContext& ctx, const Iso3& object_pose) {
  StartConstraint sc;
  sc.frame = object_pose;
  sc.select.fill(true);
  sc.grasp = ctx.grasp();
  sc.tip_link = ctx.tipLink();
  return sc;
}

ChompProblem transportProblem(const TaskContext& ctx, int surface, const StartCost* start_cost) {
  ChompProblem p;
  p.model = &ctx.model();
  p.spheres = &ctx.robotSpheres();
  p.sdf = &ctx.sdf();
  p.sdf_without_support = &ctx.sdfWithoutSupport();
  p.sdf_support = &ctx.sdfSupport();
  p.goal = ctx.goal().q;
  p.checker = &ctx.checker();
  CarriedObject obj;
  obj.size = ctx.scene().object.size;
  obj.grasp = ctx.grasp();
  obj.link = ctx.tipLink();
  p.object = obj;
  if (surface >= 0) {
    p.constraint = startConstraint(ctx, surface);
    p.start_cost = start_cost;
  }
  return p;
}

namespace {
// Every field of the options' table, and the smoothness.
bool sameOptions(const ChompOptions& a, const ChompOptions& b) {
  if (a.smoothness != b.smoothness) return false;
  for (const OptionField<ChompOptions>& f : ChompOptions::fields())
    if (!std::visit([&](auto member) { return a.*member == b.*member; }, f.member)) return false;
  return true;
}
}  // namespace

std::unique_ptr<ChompWorkspace> ScoringWorkspaces::take(const ChompProblem& problem,
                                                        const ChompOptions& options) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (sameOptions((*it)->options, options)) {
        std::unique_ptr<ChompWorkspace> ws = std::move(*it);
        kept_.erase(it);
        return ws;
      }
  }
  return std::make_unique<ChompWorkspace>(problem, options);
}

void ScoringWorkspaces::put(std::unique_ptr<ChompWorkspace> ws) {
  const std::lock_guard<std::mutex> lock(mutex_);
  kept_.push_back(std::move(ws));
}

void ScoringWorkspaces::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  kept_.clear();
}

ChompCosts transportCosts(const TaskContext& ctx, const ChompOptions& options, const MatX& xi) {
  ChompOptions o = options;
  o.n_points = static_cast<int>(xi.rows());
  // The start's freedom changes only which rows have a gradient, not the value. Built each
  // time: it asks the context for its distance fields (an error once they are released).
  const ChompProblem problem = transportProblem(ctx, -1, nullptr);
  std::unique_ptr<ChompWorkspace> ws = ctx.scoringWorkspaces().take(problem, o);
  ChompCosts c = ws->evaluate(xi, nullptr);
  ctx.scoringWorkspaces().put(std::move(ws));
  c.start = 0.0;
  return c;
}

}  // namespace pgb
