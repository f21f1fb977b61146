#include "chomp/chomp_workspace.h"

#include "core/error.h"

namespace pgb {

namespace {
const RobotModel& requireModel(const ChompProblem& p) {
  if (!p.model) throw InputError("ChompProblem.model: required");
  if (!p.spheres) throw InputError("ChompProblem.spheres: required");
  if (p.goal.size() != p.model->dof())
    throw InputError("ChompProblem.goal: expected " + std::to_string(p.model->dof()) +
                     " values, got " + std::to_string(p.goal.size()));
  return *p.model;
}
}  // namespace

ChompWorkspace::ChompWorkspace(const ChompProblem& p, const ChompOptions& o)
    : problem(p),
      options(o),
      model(requireModel(p)),
      metric(o.n_points, p.startFree(), o.smoothness),
      spheres(*p.spheres),
      kin(model, 1, 0),
      scratch(model) {
  is_object.assign(spheres.size(), 0);
  std::vector<int> touch;
  if (p.object) {
    // The object's covering spheres, expressed in the holding link's frame.
    const int link = p.object->link >= 0 ? p.object->link : model.tipLink();
    const LinkInfo& L = model.link(link);
    for (const auto& [c, r] : coverShape(Shape::box(p.object->size), o.object_sphere_tolerance_m)) {
      spheres.push_back({link, L.frame, L.offset * (p.object->grasp * c), r});
      is_object.push_back(1);
    }
    touch = p.object->touch_links;
    if (touch.empty())
      for (int i = 0; i < static_cast<int>(model.links().size()); ++i)
        if (model.link(i).frame == L.frame) touch.push_back(i);
    start_link = link;
    start_grasp = p.object->grasp;
  }
  if (p.constraint) {
    start_link = p.constraint->tip_link;
    start_grasp = p.constraint->grasp;
  }
  if (p.start_cost && !p.constraint && !p.object)
    throw InputError("ChompProblem.start_cost: needs a constraint or an object (the grasp)");
  kin = TrajectoryKinematics(model, o.n_points, static_cast<int>(spheres.size()));
  if (p.sdf) {
    ObstacleTermConfig cfg;
    cfg.sdf = p.sdf;
    cfg.sdf_without_support = p.sdf_without_support;
    cfg.is_object = is_object;
    cfg.support_release_waypoints = o.support_release_waypoints;
    cfg.epsilon_m = o.epsilon_m;
    cfg.weight = o.obstacle_weight;
    obstacle = std::make_unique<ObstacleCost>(model, spheres, cfg, o.n_points);
  }
  if (o.self_weight > 0.0)
    self = std::make_unique<SelfCollisionCost>(model, spheres,
                                               selfCollisionPairs(model, spheres, is_object, touch),
                                               o.self_epsilon_m, o.self_weight);
  if (metric.startFree()) g0 = metric.inverseColumn(0);
  const int N = o.n_points, n = model.dof();
  grad.setZero(N, n);
  step.setZero(N, n);
  smooth_grad.setZero(N, n);
  column.setZero(N, 1);
  start_grad.setZero(n);
}

ChompCosts ChompWorkspace::evaluate(const MatX& xi, MatX* g) {
  ChompCosts c;
  updateKinematics(model, xi, spheres, kin);
  const int f0 = metric.firstFree();
  c.smoothness = metric.value(xi);
  if (g) {
    metric.gradient(xi, smooth_grad);
    *g = smooth_grad;
  }
  if (obstacle) c.obstacle = obstacle->evaluate(kin, f0, g);
  if (self) c.self = self->evaluate(kin, f0, g);
  if (problem.start_cost && options.start_cost_weight > 0.0) {
    c.start = options.start_cost_weight *
              problem.start_cost->valueAtStart(model, kin.data[0], scratch, start_link, start_grasp,
                                               g ? &start_grad : nullptr);
    if (g) g->row(0).noalias() += options.start_cost_weight * start_grad.transpose();
  }
  if (g) g->row(xi.rows() - 1).setZero();
  return c;
}

}  // namespace pgb
