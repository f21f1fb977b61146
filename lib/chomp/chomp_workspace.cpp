#include "chomp/chomp_workspace.h"

#include <algorithm>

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
      fine_kin(model, 1, 0),
      scratch(model) {
  if (p.startFree())
    fixed_metric = std::make_unique<SmoothnessMetric>(o.n_points, false, o.smoothness);
  is_object.assign(spheres.size(), 0);
  std::vector<int> touch;
  std::vector<double> support_radius(spheres.size());
  for (size_t u = 0; u < spheres.size(); ++u) support_radius[u] = spheres[u].radius;
  if (p.object) {
    // The object's covering spheres, expressed in the holding link's frame; against the
    // support each reaches down to the object's resting face only (obstacle_cost.h).
    const int link = p.object->link >= 0 ? p.object->link : model.tipLink();
    const LinkInfo& L = model.link(link);
    for (const auto& [c, r] : coverShape(Shape::box(p.object->size), o.object_sphere_tolerance_m)) {
      spheres.push_back({link, L.frame, L.offset * (p.object->grasp * c), r});
      is_object.push_back(1);
      support_radius.push_back(std::min(r, std::max(0.0, c.z() + 0.5 * p.object->size.z())));
    }
    touch = p.object->touch_links;
    if (touch.empty())
      for (int i = 0; i < static_cast<int>(model.links().size()); ++i)
        if (model.link(i).frame == L.frame) touch.push_back(i);
    start_link = link;
    start_grasp = p.object->grasp;
    start_reach_m = 0.5 * p.object->size.head<2>().norm();
  }
  if (p.constraint) {
    start_link = p.constraint->tip_link;
    start_grasp = p.constraint->grasp;
  }
  if (start_link < 0) start_link = model.tipLink();
  if (p.start_cost && !p.constraint && !p.object)
    throw InputError("ChompProblem.start_cost: needs a constraint or an object (the grasp)");
  kin = TrajectoryKinematics(model, o.n_points, static_cast<int>(spheres.size()));
  fine_kin = TrajectoryKinematics(model, 0, static_cast<int>(spheres.size()));
  if (!(p.check_step_rad > 0.0))
    throw InputError("ChompProblem.check_step_rad: expected > 0, got " +
                     std::to_string(p.check_step_rad));
  collision_step_rad = 2.0 * p.check_step_rad;
  if (p.sdf) {
    ObstacleTermConfig cfg;
    cfg.sdf = p.sdf;
    cfg.sdf_without_support = p.sdf_without_support;
    cfg.sdf_support = p.sdf_support;
    cfg.is_object = is_object;
    cfg.support_radius = support_radius;
    cfg.epsilon_m = o.epsilon_m;
    cfg.weight = o.obstacle_weight;
    obstacle = std::make_unique<ObstacleCost>(model, spheres, cfg, o.n_points);
  }
  if (o.self_weight > 0.0) {
    const auto pairs = selfCollisionPairs(model, spheres, is_object, touch);
    self =
        std::make_unique<SelfCollisionCost>(model, spheres, pairs, o.self_epsilon_m, o.self_weight);
  }
  if (metric.startFree()) g0 = metric.inverseColumn(0);
  const int N = o.n_points, n = model.dof();
  grad.setZero(N, n);
  step.setZero(N, n);
  smooth_grad.setZero(N, n);
  column.setZero(N, 1);
  start_grad.setZero(n);
  trial.setZero(N, n);
  trial_grad.setZero(N, n);
  step_start.setZero(N, n);
  trial_start_grad.setZero(n);
  start_term.setZero(n);
  start_jacobian.setZero(6, n);
  cg_direction.setZero(N, n);
  cg_gradient.setZero(N, n);
}

void ChompWorkspace::setCollisionScales(double obstacle_scale, double self_scale) {
  obstacle_scale_ = obstacle_scale;
  self_scale_ = self_scale;
  if (obstacle) obstacle->setWeight(obstacle_scale * options.obstacle_weight);
  if (self) self->setWeight(self_scale * options.self_weight);
}

ChompCosts ChompWorkspace::evaluate(const MatX& xi, MatX* g, VecX* sg) {
  ChompCosts c;
  updateKinematics(model, xi, spheres, kin);
  const int f0 = metric.firstFree();
  c.smoothness = metric.value(xi);
  if (g) {
    metric.gradient(xi, smooth_grad);
    *g = smooth_grad;
  }
  // The collision terms, on the refinement of a trajectory with a segment longer than the
  // checker sees as one (lib/chomp/README.md "Long segments"), their gradient folded back.
  const bool refine = (obstacle || self) && refineTrajectory(xi, collision_step_rad, refined);
  const TrajectoryKinematics& ck = refine ? fine_kin : kin;
  MatX* cg = g;
  if (refine) {
    updateKinematics(model, refined.points, spheres, fine_kin);
    if (g) {
      fine_grad.setZero(refined.points.rows(), model.dof());
      cg = &fine_grad;
    }
  }
  if (obstacle) c.obstacle = obstacle->evaluate(ck, f0, cg);
  if (self) c.self = self->evaluate(ck, f0, cg);
  if (refine && g) foldRefinedGradient(refined, fine_grad, f0, static_cast<int>(xi.rows()) - 2, *g);
  if (sg) sg->setZero(model.dof());
  if (problem.start_cost && options.start_cost_weight > 0.0) {
    const double w = options.start_cost_weight;
    c.start = w * problem.start_cost->valueAtStart(model, kin.data[0], scratch, start_link,
                                                   start_grasp, g ? &start_term : nullptr);
    if (g) {
      start_term *= w;
      g->row(0).noalias() += start_term.transpose();
      if (sg) *sg = start_term;
    }
  }
  if (g) g->row(xi.rows() - 1).setZero();
  return c;
}

}  // namespace pgb
