#include "tasks/context.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "core/error.h"
#include "scene/yaml_reader.h"
#include "tasks/scoring_workspaces.h"

namespace pgb {

void ContextOptions::validate() const {
  spheres.validate();
  sdf.validate();
  ik.validate();
  validateFields(*this, fields(), "context");
}

const OptionTable<ContextOptions>& ContextOptions::fields() {
  using O = ContextOptions;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const OptionTable<O> table = {
      {"goal_seed", &O::goal_seed, "", 0, inf, false, false,
       "seed of the goal IK (the goal configuration is common to all seeds of a scene)"},
      {"goal_attempts", &O::goal_attempts, "", 1, inf, false, false,
       "IK solutions tried for a collision-free goal configuration"},
  };
  return table;
}

TaskContext::TaskContext(Scene scene, const ContextOptions& options)
    : scene_(std::move(scene)),
      options_(options),
      model_(RobotModel::fromUrdfFile(scene_.robot.urdf, scene_.robot.base_link,
                                      scene_.robot.tip_link)),
      scoring_(std::make_unique<ScoringWorkspaces>()) {
  options_.validate();
  model_.setBasePose(scene_.robot.base_pose);

  // The carried object: a box in its own frame, attached to the tip at T_g; the hand
  // (every link moving with the tip's frame) may touch it.
  attached_.name = scene_.object.name;
  attached_.link = model_.tipLink();
  attached_.offset = scene_.object.grasp;
  attached_.shapes = {Shape::box(scene_.object.size)};
  const int tip_frame = model_.link(model_.tipLink()).frame;
  for (int i = 0; i < static_cast<int>(model_.links().size()); ++i)
    if (model_.link(i).frame == tip_frame) attached_.touch_links.insert(i);

  robot_spheres_ = generateBodySpheres(model_, options_.spheres);
  // The distance fields are built on first use (fields()); a world too large for them is an
  // input error now.
  DistanceField::checkSize(scene_.world, options_.sdf);
  checker_ = std::make_unique<CollisionChecker>(model_, scene_.world, attached_,
                                                scene_.allowed_collisions);
  std::vector<std::string> push_tips = scene_.robot.push_tip_links;
  if (push_tips.empty()) push_tips.push_back(scene_.robot.tip_link);
  for (const std::string& tip : push_tips) {
    PushArm arm;
    arm.tip_link = tip;
    arm.model = RobotModel::fromUrdfFile(scene_.robot.urdf, scene_.robot.base_link, tip);
    arm.model.setBasePose(scene_.robot.base_pose);
    const int hand_frame = arm.model.link(arm.model.tipLink()).frame;
    auto allowed = scene_.allowed_collisions;
    for (int i = 0; i < static_cast<int>(arm.model.links().size()); ++i)
      if (arm.model.link(i).frame == hand_frame)
        allowed.emplace_back(arm.model.link(i).name, scene_.support.id);
    arm.checker =
        std::make_unique<CollisionChecker>(arm.model, scene_.world, std::nullopt, allowed);
    arm.home = tip == scene_.robot.tip_link && scene_.robot.home ? *scene_.robot.home
                                                                 : VecX::Zero(arm.model.dof());
    push_arms_.push_back(std::move(arm));
  }

  fixedLinkCollisions();
  KinematicsData data(model_);
  Rng rng(deriveSeed(options_.goal_seed, "goal/" + scene_.name));
  const VecX seed = scene_.robot.home ? *scene_.robot.home : VecX::Zero(model_.dof());
  if (scene_.goal.configuration) {
    goal_.q = *scene_.goal.configuration;
    const Iso3 o = objectPose(goal_.q, data);
    const double pos_err = (o.translation() - scene_.goal.transportPose().translation()).norm();
    const double rot_err =
        rotationLog(o.linear() * scene_.goal.transportPose().linear().transpose()).norm();
    const double err = pos_err + rot_err;
    const bool within = model_.withinLimits(goal_.q);
    goal_.reachable = within && err < 1e-3;
    // Collision-free is of a reachable goal only (GoalSolution).
    goal_.collision_free = goal_.reachable && !checker_->check(goal_.q, data).collision;
    if (!within) {
      goal_.message = "goal.configuration is outside the joint limits";
      for (int j = 0; j < model_.dof(); ++j)
        if (!(goal_.q[j] >= model_.lowerLimits()[j] && goal_.q[j] <= model_.upperLimits()[j])) {
          goal_.message += ": joint " + std::to_string(j + 1) + " (" +
                           model_.joints()[static_cast<size_t>(j)].name + ") at " +
                           formatNumber(goal_.q[j]) + " rad, limits [" +
                           formatNumber(model_.lowerLimits()[j]) + ", " +
                           formatNumber(model_.upperLimits()[j]) + "]";
          break;
        }
    } else if (!goal_.reachable) {
      goal_.message = "goal.configuration does not hold the object at the goal pose (it holds it " +
                      formatNumber(pos_err) + " m and " + formatNumber(rot_err) + " rad from it)";
    }
  } else {
    goal_ = solveGrasp(scene_.goal.transportPose(), seed, rng, data, options_.goal_attempts);
  }
  if (goal_.reachable && !goal_.collision_free && goal_.message.empty())
    goal_.message = "the goal configuration is in collision";
  planInsertion(data);
  if (scene_.computed_surface) {
    surface_kind_ = options_.surface ? *options_.surface : scene_.computed_surface->kind;
    if (*surface_kind_ == SurfaceKind::Reachable) {
      // The held object may overlap any world body; against the robot it is checked as before.
      auto allowed = scene_.allowed_collisions;
      for (const CollisionObject& o : scene_.world) allowed.emplace_back(attached_.name, o.id);
      reach_checker_ =
          std::make_unique<CollisionChecker>(model_, scene_.world, attached_, std::move(allowed));
    }
    computed_ = computeSurface(*this, *scene_.computed_surface, *surface_kind_, options_.goal_seed);
    if (computed_.pieces.empty()) throw WorldError(noGraspableSurface());
    scene_.constraint = computed_.pieces;
  }
}

std::string TaskContext::noGraspableSurface() const {
  // What blocks the samples: per body that collides, the samples where it does (a body of
  // the world, or the robot against itself), and the samples without an IK solution.
  std::map<std::string, int> by_body;
  int unreachable = 0;
  for (const SideSample& s : computed_.samples) {
    if (s.blocking.empty()) {
      ++unreachable;
      continue;
    }
    std::set<std::string> here;
    for (const std::string& pair : s.blocking) {
      const auto bar = pair.find('|');
      const std::string a = pair.substr(0, bar),
                        b = bar == std::string::npos ? "" : pair.substr(bar + 1);
      bool world = false;
      for (const CollisionObject& o : scene_.world)
        if (o.id == b || o.id == a) {
          here.insert(o.id);
          world = true;
        }
      if (!world) here.insert("the robot itself (" + pair + ")");
    }
    for (const std::string& h : here) ++by_body[h];
  }
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [body, n] : by_body) order.emplace_back(-n, body);
  std::sort(order.begin(), order.end());
  std::string what;
  for (const auto& [n, body] : order)
    what += (what.empty() ? "" : ", ") + body + " at " + std::to_string(-n);
  const size_t total = computed_.samples.size();
  const bool reachable = surface_kind_ == SurfaceKind::Reachable;
  std::string msg = scene_.file + ": constraint: no pose on the sides asked for is " +
                    (reachable ? "reachable" : "graspable") + " by " + scene_.robot.tip_link +
                    (reachable ? " (the robot collision-free, within the limits); of the "
                               : " (collision-free, within the limits); of the ") +
                    std::to_string(total) + " poses sampled every " +
                    formatNumber(computed_.step_m) + " m";
  if (!what.empty()) msg += ", the grasps found collide with " + what;
  if (unreachable > 0)
    msg += (what.empty() ? ", " : "; ") + std::to_string(unreachable) +
           " have no IK solution within the joint limits (or are beyond the arm's reach)";
  return msg;
}

void TaskContext::fixedLinkCollisions() const {
  const CollisionReport c = checker_->checkFixedLinks();
  if (!c.collision) return;
  throw WorldError(scene_.file + ": world: " + c.pair.substr(c.pair.find('|') + 1) +
                   " intersects the robot's fixed link " + c.pair.substr(0, c.pair.find('|')) +
                   " (a link that no joint moves: in collision at every configuration)");
}

void TaskContext::planInsertion(KinematicsData& data) {
  if (!scene_.goal.approach) return;
  InsertionPlan& plan = insertion_;
  plan.feasible = false;
  if (!goal_.collision_free) {
    plan.message = "no insertion: the transport's goal is not reachable";
    return;
  }
  const ApproachSpec& a = *scene_.goal.approach;
  const int steps = std::max(1, static_cast<int>(std::ceil(a.distance_m / kInsertionStepM)));
  plan.waypoints.resize(steps + 1, goal_.q.size());
  plan.waypoints.row(0) = goal_.q.transpose();
  IkOptions ik = options_.ik;
  ik.restarts = 0;
  Rng unused(0);
  VecX q = goal_.q;
  for (int k = 1; k <= steps; ++k) {
    Iso3 pose = scene_.goal.object_pose;
    pose.translation() += (1.0 - static_cast<double>(k) / steps) * a.distance_m * a.direction;
    const IkResult r = solveIk(model_, data, model_.tipLink(), Iso3::Identity(),
                               pose * scene_.object.grasp.inverse(), q, ik, unused);
    const double jump = (r.q - q).cwiseAbs().maxCoeff();
    if (!r.success || jump > kInsertionJointStepRad) {
      plan.message = "insertion step " + std::to_string(k) + " of " + std::to_string(steps) +
                     (r.success ? ": the arm jumps " + formatNumber(jump) + " rad"
                                : ": no IK solution within the joint limits");
      return;
    }
    q = r.q;
    plan.waypoints.row(k) = q.transpose();
  }
  int segment = -1;
  const CollisionReport c = checker_->checkTrajectory(plan.waypoints, data, 0.04, &segment);
  if (c.collision) {
    plan.message = "insertion collides: " + c.pair + " on step " + std::to_string(segment);
    return;
  }
  plan.feasible = true;
}

Iso3 TaskContext::objectPose(const VecX& q, KinematicsData& data) const {
  forwardKinematics(model_, data, q);
  return linkPose(model_, data, model_.tipLink()) * scene_.object.grasp;
}

GoalSolution TaskContext::solveGrasp(const Iso3& object_pose, const VecX& q_seed, Rng& rng,
                                     KinematicsData& data, int attempts,
                                     const CollisionChecker* checker) const {
  if (!checker) checker = checker_.get();
  // The tip pose that puts the object at object_pose: tip = o T_g^-1.
  const Iso3 target = object_pose * scene_.object.grasp.inverse();
  GoalSolution out;
  for (int a = 0; a < attempts; ++a) {
    const IkResult r = solveIk(model_, data, model_.tipLink(), Iso3::Identity(), target,
                               a == 0 ? q_seed : VecX(), options_.ik, rng);
    if (!r.success) continue;
    out.reachable = true;
    out.q = r.q;
    CollisionReport c = checker->check(r.q, data);
    if (!c.collision) {
      out.collision_free = true;
      out.blocking.clear();
      return out;
    }
    out.blocking.push_back(std::move(c.pair));
  }
  out.message = out.reachable ? "every IK solution found for the object pose is in collision"
                              : "no IK solution within the joint limits for the object pose";
  return out;
}

const TaskContext::DistanceFields& TaskContext::fields() const {
  if (fields_->released)
    throw std::logic_error("TaskContext: the distance fields of scene " + scene_.name +
                           " were released");
  std::call_once(fields_->once, [&] {
    DistanceFields& f = *fields_;
    std::vector<CollisionObject> others, support;
    for (const CollisionObject& o : scene_.world)
      (o.id == scene_.support.id ? support : others).push_back(o);
    // The three on the grid of the whole world; the whole world's is the smaller of the
    // other two voxel by voxel (what building it would give), so the world is sampled once.
    SdfOptions same_grid = options_.sdf;
    same_grid.bounds = DistanceField::gridBounds(scene_.world, options_.sdf);
    f.without_support = DistanceField::build(others, same_grid);
    f.support = DistanceField::build(support, same_grid);
    f.all = DistanceField::minimum(f.without_support, f.support);
  });
  return *fields_;
}

TaskContext::~TaskContext() = default;

void TaskContext::releaseDistanceFields() {
  fields_->released = true;
  scoring_->close();
  fields_->all = DistanceField{};
  fields_->without_support = DistanceField{};
  fields_->support = DistanceField{};
}

}  // namespace pgb
