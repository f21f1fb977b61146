// Which poses of the constraint surface a push can deliver the object to (paper §V, last
// paragraph, run to exhaustion): for every surface cell (surfaceGrid at 1 cm and the
// lattice's headings), whether the transport hand can grasp the object there, whether the
// lattice reaches it, and the length of the least-cost push that the push arm(s) can follow,
// found by following the lattice's path with the arm and, where it fails, removing what it
// could not push and searching again, until a path is followed or none is left.
//
// Each cell is planned as the runs plan the push to their pose (planPushArm, with no limit on
// the re-plans), with its own generators: deriveSeed(seed, "surface_grasp/<scene>/<n>") for
// the grasp, deriveSeed(seed, "surface/<scene>/<n>") for the push, n the cell's index in
// surfaceGrid's order. The edges removed are not shared between cells: what the arm cannot
// push depends on the configuration it arrives with and on its IK restarts, and a removal
// near the start of an edge takes that side at the neighbouring states too, so removals
// made for one cell can take pushes another cell needs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
  std::string message;              ///< why not, when not feasible
};

struct SurfaceFeasibility {
  std::vector<SurfaceCell> cells;
  double step_m = 0.01;
  int searches = 0;  ///< lattice searches after the first (each after a removal)
  double time_s = 0.0;
  /// Length of the graspable surface: step_m per graspable cell of an edge piece (one of x
  /// and y free), m.
  double graspable_length_m = 0.0;
  /// ... of the graspable cells some followed push reaches, m.
  double feasible_length_m = 0.0;
};

SurfaceFeasibility computeSurfaceFeasibility(const TaskContext& ctx, const Reconfiguration& rec,
                                             const PushArmOptions& options, std::uint64_t seed,
                                             double step_m = 0.01);

}  // namespace pgb
