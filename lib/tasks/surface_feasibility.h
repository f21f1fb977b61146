// Which poses of the constraint surface a push can deliver the object to (paper §V, last
// paragraph, run to exhaustion): for every surface cell (surfaceGrid at 1 cm and the
// lattice's headings), whether the transport hand can grasp the object there, whether the
// lattice reaches it, and the length of the least-cost push that the push arm(s) can follow,
// found by following the lattice's path with the arm and, where it fails, removing what it
// could not push and searching again, until a path is followed or none is left.
//
// The cells are planned together by one ArmPushPlanner (arm_push_planner.h), whose verdicts
// belong to the lattice's actions, so that what it removes for one cell is right for all.
// On a computed surface (tasks/constraint_surface.h) a cell's grasp is the one that made it
// part of the surface; on a hand-entered one, the grasp at cell n is tried with its own
// generator, deriveSeed(seed, "surface_grasp/<scene>/<n>"), n the cell's index in
// surfaceGrid's order.
//
// ArmFeasibleStartCost is the start cost of Reconfiguration CHOMP on such a surface, and what
// every algorithm's reconfiguration cost is scored with: along each edge piece, the followed
// push's length at the feasible cells; at a cell no followed push reaches, the largest
// feasible length plus unreachable_penalty_per_m times the distance along the piece (same
// yaw) to the nearest feasible cell, so that the gradient leads back to feasibility.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chomp/start_cost.h"
#include "tasks/arm_push_planner.h"
#include "tasks/push_arm.h"
#include "tasks/reconfiguration.h"

namespace pgb {

struct SurfaceCell {
  SurfacePoint point;
  Pose2 pose;                       ///< the object's planar pose there
  bool graspable = false;           ///< a collision-free grasp by the transport hand
  bool reachable = false;           ///< the lattice reaches it (u_R* finite)
  bool arm_feasible = false;        ///< some push there is followed by the arm
  double lattice_cost_m = 0.0;      ///< u_R* at the cell's lattice state (+inf: unreachable)
  double feasible_cost_m = 0.0;     ///< the followed push's length (+inf: none)
  PushPath path;                    ///< that push (empty when none)
  std::vector<PathSample> samples;  ///< where the arm was solved along it
  std::vector<VecX> arm;            ///< the arm's configuration there
  std::vector<int> arm_index;       ///< which of TaskContext::pushArms() pushes there
  int placements = 0;               ///< hand placements along it (PushArmResult)
  int same_side_placements = 0;     ///< ... where the side does not change
  VecX grasp;                       ///< the grasp configuration found (when graspable)
  std::string message;              ///< why not, when not feasible
};

struct SurfaceFeasibility {
  std::vector<SurfaceCell> cells;  ///< the edge pieces' cells, in surfaceGrid's order
  double step_m = 0.01;
  int searches = 0;  ///< lattice searches after the first (each after removals)
  int actions = 0;   ///< lattice actions the arm was asked to follow
  double time_s = 0.0;
  /// Length of the graspable surface: step_m per graspable cell of an edge piece (one of x
  /// and y free), m.
  double graspable_length_m = 0.0;
  /// ... of the graspable cells some followed push reaches, m.
  double feasible_length_m = 0.0;
};

/// Every cell of the surface, with the pushes planned by `planner` (made for rec's problem
/// and search); its removals are kept for later questions.
SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             ArmPushPlanner& planner, std::uint64_t seed,
                                             double step_m = 0.01);
/// The same with a planner of its own, seeded deriveSeed(seed, "push_arm/<scene>") as the runs'.
SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             const PushArmOptions& options, std::uint64_t seed,
                                             double step_m = 0.01);

/// How much the verdicts owe to IK's luck: the surface and every action the arm could not
/// follow, asked again of planners with effort_factor times options.ik_attempts (same seed)
/// and with another seed (same effort).
struct FeasibilityStability {
  int infeasible_cells = 0;            ///< reachable by pushing, not followed
  int cells_followed_with_effort = 0;  ///< ... of them followed with more effort
  int infeasible_actions = 0;
  int actions_followed_with_effort = 0;
  int actions_followed_with_other_seed = 0;
};
FeasibilityStability checkStability(const TaskContext& ctx, const Reconfiguration& rec,
                                    const PushArmOptions& options, std::uint64_t seed,
                                    int effort_factor = 10);

/// The least-cost feasible cell at which the transport hand grasps the object (Pre-Grasp
/// CHOMP's o*); nullptr when there is none. Ties go to the first in grid order.
const SurfaceCell* leastCostFeasibleCell(const SurfaceFeasibility& f);

/// u on the edge pieces of the surface, interpolated linearly along each piece and in yaw
/// between the grid's cells, constant across the piece (the start is held on it); a pose is
/// read on the piece nearest to it, and beyond a piece's ends the cost grows by
/// unreachable_penalty_per_m per metre. The gradient is that interpolant's.
class ArmFeasibleStartCost : public StartCost {
 public:
  /// `lattice`: the values used where no cell of the surface has a feasible push at all, and
  /// everywhere when the surface has no edge piece. It must outlive this object.
  ArmFeasibleStartCost(const Scene& scene, const SurfaceFeasibility& f, const StartCostMap& lattice,
                       double penalty_per_m);
  double value(const Pose2& o, Eigen::Vector3d* grad) const override;
  /// The value stored at cell i of f (the interpolant there).
  double cellValue(size_t i) const { return cell_value_[i]; }

 private:
  struct Piece {
    Eigen::Vector2d origin, along;  ///< world position of the first cell; unit direction
    double theta0 = 0.0;            ///< world heading at yaw 0
    double yaw_sign = 1.0;          ///< d(world heading) / d(yaw)
    std::vector<double> s;          ///< cell positions along the piece, m
    std::vector<double> yaw;        ///< yaw samples (one when yaw is fixed), rad
    std::vector<double> u;          ///< per (s, yaw), yaw fastest
  };
  std::vector<Piece> pieces_;
  std::vector<double> cell_value_;
  const StartCostMap& lattice_;
  double penalty_;
};

}  // namespace pgb
