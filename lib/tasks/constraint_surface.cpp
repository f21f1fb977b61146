#include "tasks/constraint_surface.h"

#include <algorithm>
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
    std::vector<SideSample> row(static_cast<size_t>(count));
    std::vector<Iso3> poses(static_cast<size_t>(count), side.frame);
    std::vector<Rng> rngs;
    std::vector<char> in_reach(static_cast<size_t>(count), 0);
    std::vector<int> tried(static_cast<size_t>(count), 0);
    std::vector<char> solved(static_cast<size_t>(count), 0);  // some IK problem had a solution
    rngs.reserve(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
      const auto i = static_cast<size_t>(k);
      row[i].side = static_cast<int>(s);
      row[i].free = lo + k * spec.step_m;
      poses[i].translation() += row[i].free * side.frame.linear().col(0);
      rngs.emplace_back(
          deriveSeed(seed, "surface/" + scene.name + "/" + side.name + "/" + std::to_string(k)));
      in_reach[i] = ((poses[i] * grasp_inv).translation() - base).norm() <= reach + 1e-6;
    }
    // `attempts` IK problems for sample k, the first seeded with `from` (the others from its
    // own generator's restarts); what blocked them is kept for a sample still off the surface.
    const auto attempt = [&](int k, const VecX& from, int attempts) {
      const auto i = static_cast<size_t>(k);
      GoalSolution g = ctx.solveGrasp(poses[i], from, rngs[i], data, attempts, check);
      tried[i] += attempts;
      solved[i] |= g.reachable;
      if (!g.collision_free) {
        for (std::string& b : g.blocking)
          if (std::find(row[i].blocking.begin(), row[i].blocking.end(), b) == row[i].blocking.end())
            row[i].blocking.push_back(std::move(b));
        return false;
      }
      row[i].on_surface = true;
      row[i].q = g.q;
      row[i].blocking.clear();
      return true;
    };
    const auto kept = [&](int k) {
      return k >= 0 && k < count && row[static_cast<size_t>(k)].on_surface;
    };
    // Along the side: from the previous sample's solution when it was kept, then from home and
    // restarts.
    for (int k = 0; k < count; ++k) {
      if (!in_reach[static_cast<size_t>(k)]) continue;
      if (kept(k - 1) && attempt(k, row[static_cast<size_t>(k - 1)].q, 1)) continue;
      attempt(k, home, spec.ik_attempts);
    }
    // The gaps: a sample within reach next to a kept one is dropped only after continuation
    // from each kept neighbour and restarts up to spec.gap_ik_attempts IK problems in all;
    // each sample kept so makes its other neighbour the next one searched, so a gap is
    // searched from both of its ends inwards until it closes or its ends are dropped so.
    // The restarts are for samples whose IK problems found solutions, all in collision: where
    // ik_attempts problems found none within the limits (each problem is IkOptions::restarts + 1
    // descents, 248 in all by default), the hand cannot hold the object there.
    for (bool changed = spec.gap_ik_attempts > 0; changed;) {
      changed = false;
      for (bool grew = true; grew;) {
        grew = false;
        for (int k = 0; k < count; ++k) {
          if (!in_reach[static_cast<size_t>(k)] || kept(k)) continue;
          for (int n : {k - 1, k + 1})
            if (!kept(k) && kept(n) && attempt(k, row[static_cast<size_t>(n)].q, 1)) grew = true;
        }
        changed |= grew;
      }
      for (int k = 0; k < count; ++k) {
        const auto i = static_cast<size_t>(k);
        if (!in_reach[i] || kept(k) || tried[i] >= spec.gap_ik_attempts) continue;
        if ((!kept(k - 1) && !kept(k + 1)) || !solved[i]) continue;
        if (attempt(k, VecX(), spec.gap_ik_attempts - tried[i])) changed = true;
      }
    }
    int pieces_here = 0;
    for (int k = 0; k < count; ++k) {
      SideSample& sample = row[static_cast<size_t>(k)];
      if (sample.on_surface && check)
        sample.occupied_by = ctx.checker().attachedContacts(sample.q, data);
      if (sample.on_surface && !kept(k - 1)) {
        ConstraintSurface piece = side;
        piece.name = side.name + "_" + std::to_string(pieces_here++);
        piece.free_min.x() = piece.free_max.x() = sample.free;
        out.pieces.push_back(piece);
        out.piece_side.push_back(static_cast<int>(s));
      } else if (sample.on_surface) {
        out.pieces.back().free_max.x() = sample.free;
      }
    }
    for (SideSample& sample : row) out.samples.push_back(std::move(sample));
    out.sides_used += pieces_here > 0;
  }
  for (const ConstraintSurface& p : out.pieces) out.length_m += pieceLength(p, spec.step_m);
  return out;
}

}  // namespace pgb
