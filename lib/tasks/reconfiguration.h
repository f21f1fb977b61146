// The reconfiguration side of a scene: the pushing lattice, the cost-to-come from o_s
// and the start-cost map u_R*(x, y, theta) (eq. 4), built once per scene and shared
// read-only.
#pragma once

#include <memory>
#include <optional>

#include "push/push_options.h"
#include "push/start_cost_map.h"
#include "tasks/context.h"
#include "tasks/push_arm.h"
#include "tasks/surface.h"

namespace pgb {

class Reconfiguration {
 public:
  /// With push_arm set, the lattice only uses sides the arm can push
  /// (restrictToArmReach); without, every side the hand fits at.
  Reconfiguration(const TaskContext& ctx, const PushOptions& options,
                  const PushArmOptions* push_arm = nullptr);

  const PushProblem& problem() const { return *problem_; }
  const CostToCome& costToCome() const { return ctc_; }
  const StartCostMap& costMap() const { return *map_; }
  /// Time to build the lattice, search it and build the map, s. Without the arm's reach
  /// map, which depends on the robot and the support only, is built once per process and
  /// shared by every scene that uses them: a precomputation like the robot model.
  double buildTime() const { return build_time_s_; }
  /// Time this construction spent obtaining the reach map (0 when built elsewhere), s.
  double reachMapTime() const { return reach_map_time_s_; }

  /// u_R* of an object pose (its planar projection), m.
  double cost(const Iso3& object_pose) const;
  bool reachable(const Iso3& object_pose) const;

  /// A pose of the surface with its cost and a grasp there (Pre-Grasp CHOMP's o_tau: the
  /// least-cost cell of the surface a followed push reaches, tasks/surface_feasibility.h).
  struct Best {
    SurfacePoint point;
    Iso3 pose = Iso3::Identity();
    double cost = 0.0;
    VecX q;  ///< a collision-free grasp configuration there
  };

 private:
  std::unique_ptr<PushProblem> problem_;
  CostToCome ctc_;
  std::unique_ptr<StartCostMap> map_;
  double build_time_s_ = 0.0;
  double reach_map_time_s_ = 0.0;
};

}  // namespace pgb
