#include "tasks/constraint_surface.h"

#include <cmath>
#include <stdexcept>

#include "core/rng.h"
#include "tasks/context.h"
#include "tasks/push_arm.h"

namespace pgb {

double pieceLength(const ConstraintSurface& piece, double step_m) {
  return std::round((piece.free_max.x() - piece.free_min.x()) / step_m) * step_m + step_m;
}

const SideSample* ComputedSurface::sampleAt(size_t piece, double free) const {
  if (piece >= piece_side.size()) return nullptr;
  for (const SideSample& s : samples)
    if (s.side == piece_side[piece] && std::abs(s.free - free) <= 0.5 * step_m) return &s;
  return nullptr;
}

std::vector<OccupiedStretch> ComputedSurface::occupied() const {
  std::vector<OccupiedStretch> out;
  for (size_t p = 0; p < pieces.size(); ++p) {
    const ConstraintSurface& piece = pieces[p];
    for (const SideSample& s : samples) {
      if (s.side != piece_side[p] || !s.on_surface || s.occupied_by.empty()) continue;
      if (s.free < piece.free_min.x() - 0.5 * step_m || s.free > piece.free_max.x() + 0.5 * step_m)
        continue;
      if (!out.empty() && out.back().piece == p && out.back().bodies == s.occupied_by &&
          std::abs(s.free - out.back().free_max - step_m) < 0.5 * step_m) {
        out.back().free_max = s.free;
        continue;
      }
      out.push_back({p, s.free, s.free, s.occupied_by});
    }
  }
  return out;
}

ComputedSurface computeSurface(const TaskContext& ctx, const ComputedSurfaceSpec& spec,
                               SurfaceKind kind, std::uint64_t seed) {
  const CollisionChecker* check = nullptr;  // solveGrasp's default: the whole robot and object
  if (kind == SurfaceKind::Reachable) {
    check = ctx.reachChecker();
    if (!check) throw std::logic_error("computeSurface: a reachable surface needs reachChecker()");
  }
  const Scene& scene = ctx.scene();
  const VecX home = scene.robot.home ? *scene.robot.home : VecX::Zero(ctx.model().dof());
  KinematicsData data(ctx.model());
  // IK is not asked for tip poses beyond the arm's reach (armReachBound).
  forwardKinematics(ctx.model(), data, home);
  const Vec3 base = data.origins_world[0];
  const double reach = armReachBound(ctx.model(), home);
  const Iso3 grasp_inv = scene.object.grasp.inverse();
  ComputedSurface out;
  out.step_m = spec.step_m;
  out.kind = kind;
  for (size_t s = 0; s < spec.sides.size(); ++s) {
    const ConstraintSurface& side = spec.sides[s];
    const double lo = side.free_min.x(), hi = side.free_max.x();
    const int count = static_cast<int>(std::floor((hi - lo) / spec.step_m + 1e-9)) + 1;
    bool previous_ok = false;  // the previous sample of this side is on the surface
    VecX previous_q;
    int pieces_here = 0;
    for (int k = 0; k < count; ++k) {
      SideSample sample;
      sample.side = static_cast<int>(s);
      sample.free = lo + k * spec.step_m;
      Iso3 pose = side.frame;
      pose.translation() += sample.free * side.frame.linear().col(0);
      Rng rng(
          deriveSeed(seed, "surface/" + scene.name + "/" + side.name + "/" + std::to_string(k)));
      GoalSolution g;
      if (((pose * grasp_inv).translation() - base).norm() > reach + 1e-6) {
        previous_ok = false;
        out.samples.push_back(std::move(sample));
        continue;
      }
      if (previous_ok) g = ctx.solveGrasp(pose, previous_q, rng, data, 1, check);
      if (!g.collision_free) g = ctx.solveGrasp(pose, home, rng, data, spec.ik_attempts, check);
      sample.on_surface = g.collision_free;
      if (sample.on_surface) sample.q = g.q;
      if (!sample.on_surface) sample.blocking = std::move(g.blocking);
      if (sample.on_surface && check)
        sample.occupied_by = ctx.checker().attachedContacts(sample.q, data);
      if (sample.on_surface && !previous_ok) {
        ConstraintSurface piece = side;
        piece.name = side.name + "_" + std::to_string(pieces_here++);
        piece.free_min.x() = piece.free_max.x() = sample.free;
        out.pieces.push_back(piece);
        out.piece_side.push_back(static_cast<int>(s));
      } else if (sample.on_surface) {
        out.pieces.back().free_max.x() = sample.free;
      }
      previous_ok = sample.on_surface;
      if (previous_ok) previous_q = sample.q;
      out.samples.push_back(std::move(sample));
    }
    out.sides_used += pieces_here > 0;
  }
  for (const ConstraintSurface& p : out.pieces) out.length_m += pieceLength(p, spec.step_m);
  return out;
}

}  // namespace pgb
