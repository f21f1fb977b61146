// TaskContext: what every algorithm needs from a scene, built once per scene and
// shared between threads (read-only but for internally synchronised caches: the distance
// fields, built on first use, and the scoring workspaces): the robot model placed in the world, the
// grasp, the carried object, the body spheres, the distance field, the exact
// collision checker and the common goal configuration.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "core/option_table.h"
#include "robot/ik.h"
#include "robot/spheres.h"
#include "scene/scene.h"
#include "tasks/constraint_surface.h"
#include "world/collision_checker.h"
#include "world/distance_field.h"

namespace pgb {

class ScoringWorkspaces;

struct ContextOptions {
  SphereOptions spheres;
  SdfOptions sdf;
  IkOptions ik;
  /// Seed of the goal IK (the goal configuration is common to all seeds of a scene) and of
  /// the computed constraint surface's IK (tasks/constraint_surface.h).
  std::uint64_t goal_seed = 1;
  /// IK solutions tried for a collision-free goal configuration.
  int goal_attempts = 20;
  /// The kind of a computed constraint surface (context.surface: graspable | reachable); when
  /// unset, the scene's (constraint.surface, graspable when the scene does not say).
  std::optional<SurfaceKind> surface;
  /// goal_seed and goal_attempts, as the config's `context` map names them (beside its maps
  /// spheres, sdf and ik: each struct's own fields(); surface is read by name).
  static const OptionTable<ContextOptions>& fields();
  void validate() const;
};

/// The straight insertion at the end of the task (GoalSpec::approach): from the transport's
/// goal configuration to the object at goal.object_pose.
struct InsertionPlan {
  bool feasible = true;  ///< true, with no waypoints, when the scene has no approach
  MatX waypoints;        ///< configurations, the transport's goal first; rad
  std::string message;   ///< why it is infeasible
};

struct GoalSolution {
  bool reachable = false;       ///< an IK solution within limits exists
  bool collision_free = false;  ///< ... and is free of collision (robot and object)
  VecX q;
  std::string message;
  /// When not collision-free: the first colliding pair ("link|object") of each IK solution
  /// found, in order.
  std::vector<std::string> blocking;
};

class TaskContext {
 public:
  /// Builds everything from the scene; throws InputError for a bad URDF chain, or WorldError
  /// when the scene asks for a computed constraint surface and no side has a pose on it. A
  /// computed surface's pieces become scene().constraint.
  TaskContext(Scene scene, const ContextOptions& options);
  ~TaskContext();
  TaskContext(const TaskContext&) = delete;
  TaskContext& operator=(const TaskContext&) = delete;

  const Scene& scene() const { return scene_; }
  const RobotModel& model() const { return model_; }
  int tipLink() const { return model_.tipLink(); }
  /// T_g: the object's pose in the tip frame (eq. 13: o = FK(q) T_g).
  const Iso3& grasp() const { return scene_.object.grasp; }
  const AttachedObject& attached() const { return attached_; }
  const std::vector<BodySphere>& robotSpheres() const { return robot_spheres_; }
  /// The world's signed distance field (options.sdf). The three fields are built together on
  /// the first call of any of them (once, whichever thread asks; built or not, results are the
  /// same) and freed by releaseDistanceFields().
  const DistanceField& sdf() const { return fields().all; }
  /// The same field without the support: what the object's spheres see while it rests on it.
  const DistanceField& sdfWithoutSupport() const { return fields().without_support; }
  /// The support alone, on the same grid: what the object's spheres measure their resting
  /// clearance against (chomp/obstacle_cost.h).
  const DistanceField& sdfSupport() const { return fields().support; }
  /// Frees the distance fields (a batch, once the scene's last case has run), and the
  /// scoring workspaces that point into them; asking for one afterwards throws
  /// std::logic_error. Not to be called while another thread uses them.
  void releaseDistanceFields();
  /// The workspaces transportCosts() scores on, kept for reuse (tasks/scoring_workspaces.h).
  ScoringWorkspaces& scoringWorkspaces() const { return *scoring_; }
  /// Exact checker of the transport: robot, world and the object held by the hand.
  const CollisionChecker& checker() const { return *checker_; }
  /// The same but for the held object against the world's bodies (which it may overlap):
  /// what a reachable surface asks of a grasp. Built when the surface is reachable, else
  /// nullptr.
  const CollisionChecker* reachChecker() const { return reach_checker_.get(); }
  /// The kind of the computed constraint surface (options().surface, else the scene's);
  /// nullopt when the scene's surface is hand-entered.
  std::optional<SurfaceKind> surfaceKind() const { return surface_kind_; }
  /// An arm that may push the object (Scene::RobotSpec::push_tip_links): its chain, and
  /// the exact checker while pushing (robot and world, no held object; the hand may touch
  /// the support it pushes on).
  struct PushArm {
    std::string tip_link;
    RobotModel model;
    std::unique_ptr<CollisionChecker> checker;
    VecX home;  ///< first IK seed
  };
  const std::vector<PushArm>& pushArms() const { return push_arms_; }
  /// The transport's goal configuration: the hand holding the object at
  /// GoalSpec::transportPose() (the pre-insertion pose when the goal has an approach).
  const GoalSolution& goal() const { return goal_; }
  /// The insertion from goal() to goal.object_pose, planned once when the context is built:
  /// Cartesian steps of at most kInsertionStepM along the approach, IK seeded by the
  /// previous step (no restarts, so the arm moves continuously), each joint step at most
  /// kInsertionJointStepRad, and the whole path checked by the exact checker.
  const InsertionPlan& insertion() const { return insertion_; }
  static constexpr double kInsertionStepM = 0.005;
  static constexpr double kInsertionJointStepRad = 0.1;
  const ContextOptions& options() const { return options_; }
  /// The computed constraint surface with its samples (Scene::computed_surface); empty
  /// when the scene's surface is hand-entered.
  const ComputedSurface& computedSurface() const { return computed_; }

  /// Object pose in the world at configuration q (data is scratch space).
  Iso3 objectPose(const VecX& q, KinematicsData& data) const;
  /// Solves IK for the hand holding the object at `object_pose`, within limits and free
  /// of collision: IK seeded with q_seed, then up to attempts-1 more from random
  /// restarts drawn from rng, until a solution is collision-free: by `checker` when given
  /// (reachChecker()), else by checker().
  GoalSolution solveGrasp(const Iso3& object_pose, const VecX& q_seed, Rng& rng,
                          KinematicsData& data, int attempts,
                          const CollisionChecker* checker = nullptr) const;

 private:
  Scene scene_;
  ContextOptions options_;
  RobotModel model_;
  AttachedObject attached_;
  std::vector<BodySphere> robot_spheres_;
  struct DistanceFields {
    std::once_flag once;
    std::atomic<bool> released{false};
    DistanceField all, without_support, support;
  };
  std::unique_ptr<DistanceFields> fields_ = std::make_unique<DistanceFields>();
  std::unique_ptr<CollisionChecker> checker_;
  std::unique_ptr<CollisionChecker> reach_checker_;
  std::unique_ptr<ScoringWorkspaces> scoring_;
  std::optional<SurfaceKind> surface_kind_;
  std::vector<PushArm> push_arms_;
  GoalSolution goal_;
  InsertionPlan insertion_;
  ComputedSurface computed_;

  void planInsertion(KinematicsData& data);
  /// A WorldError when a world object intersects a link that no joint moves.
  void fixedLinkCollisions() const;
  /// The WorldError's message for a computed surface without a graspable pose: what blocks it.
  std::string noGraspableSurface() const;
  const DistanceFields& fields() const;
};

}  // namespace pgb
