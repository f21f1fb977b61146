#include "tasks/transport.h"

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

ChompCosts transportCosts(const TaskContext& ctx, const ChompOptions& options, const MatX& xi) {
  ChompOptions o = options;
  o.n_points = static_cast<int>(xi.rows());
  // The start's freedom changes only which rows have a gradient, not the value. Built each
  // time: it asks the context for its distance fields (an error once they are released).
  const ChompProblem problem = transportProblem(ctx, -1, nullptr);
  ChompCosts c = ctx.scoringWorkspaces().evaluate(problem, o, xi);
  c.start = 0.0;
  return c;
}

}  // namespace pgb
