#include "experiment/scene_report.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "tasks/reconfiguration.h"
#include "tasks/surface_feasibility.h"

namespace pgb::bench {

namespace {

int medianOf(std::vector<int> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

void reportSurface(std::ostream& out, const TaskContext& ctx, const RunnerOptions& options,
                   bool stability) {
  // The lattice as the runs build it (bench::SceneSetup): restricted to the sides the arm can
  // push when the options say so.
  PushArmOptions arm = options.push_arm;
  arm.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Reconfiguration rec(ctx, options.push, options.arm_aware_push ? &arm : nullptr);
  const SurfaceFeasibility f =
      computeSurfaceFeasibility(ctx, rec, options.push_arm, options.master_seed);
  int graspable = 0, reachable = 0, feasible = 0, both = 0;
  std::vector<int> placements;
  int same_side = 0;
  for (const SurfaceCell& c : f.cells) {
    if (c.arm_feasible) placements.push_back(c.placements);
    same_side += c.same_side_placements;
    graspable += c.graspable;
    reachable += c.reachable;
    feasible += c.arm_feasible;
    both += c.graspable && c.arm_feasible;
  }
  out << "  surface: " << f.cells.size() << " cells at " << formatNumber(f.step_m)
      << " m; reachable by pushing " << reachable << ", by a push the arm follows " << feasible
      << " (the arm cannot follow at " << reachable - feasible << "); graspable " << graspable
      << " (" << formatNumber(f.graspable_length_m) << " m of edge), of those followed " << both
      << " (" << formatNumber(f.feasible_length_m)
      << " m); hand placements per followed push: median "
      << (placements.empty() ? 0 : medianOf(placements)) << ", max "
      << (placements.empty() ? 0 : *std::max_element(placements.begin(), placements.end())) << " ("
      << same_side << " in all where the side does not change); " << f.actions
      << " actions checked, " << f.searches << " searches after removals, "
      << formatNumber(f.time_s) << " s\n";
  if (!stability) return;
  const FeasibilityStability st = checkStability(ctx, rec, options.push_arm, options.master_seed);
  out << "  stability: cells the arm cannot follow " << st.infeasible_cells
      << ", followed with 10x the IK attempts " << st.cells_followed_with_effort
      << "; actions it cannot follow " << st.infeasible_actions
      << ", followed with 10x the IK attempts " << st.actions_followed_with_effort
      << ", with another seed " << st.actions_followed_with_other_seed << "\n";
}

namespace {

// Why sample s is not on the surface: the world bodies its IK solutions collide with (in the
// world's order), else the robot itself, else no IK solution within the limits.
std::string whyNot(const SideSample& s, const Scene& scene) {
  if (s.blocking.empty()) return "no IK solution within the joint limits (or beyond reach)";
  std::vector<bool> hit(scene.world.size(), false);
  bool self = false;
  for (const std::string& pair : s.blocking) {
    const auto bar = pair.find('|');
    const std::string a = pair.substr(0, bar),
                      b = bar == std::string::npos ? "" : pair.substr(bar + 1);
    bool world = false;
    for (size_t k = 0; k < scene.world.size(); ++k)
      if (scene.world[k].id == a || scene.world[k].id == b) hit[k] = world = true;
    self |= !world;
  }
  std::string bodies;
  for (size_t k = 0; k < scene.world.size(); ++k)
    if (hit[k]) bodies += (bodies.empty() ? "" : "+") + scene.world[k].id;
  if (bodies.empty()) return "the robot against itself";
  return "collision with " + bodies + (self ? " and the robot itself" : "");
}

}  // namespace

void reportGaps(std::ostream& out, const TaskContext& ctx) {
  const Scene& s = ctx.scene();
  const ComputedSurface& computed = ctx.computedSurface();
  if (!s.computed_surface) return;
  const auto mm = [](double v) { return formatNumber(std::round(v * 1000.0) / 1000.0); };
  // Runs of consecutive samples of a side that are off the surface for the same reason.
  struct Gap {
    int side;
    double lo, hi;
    std::string why;
  };
  std::vector<Gap> gaps;
  for (const SideSample& smp : computed.samples) {
    if (smp.on_surface) continue;
    const std::string why = whyNot(smp, s);
    if (!gaps.empty() && gaps.back().side == smp.side && gaps.back().why == why &&
        std::abs(smp.free - gaps.back().hi - computed.step_m) < 0.5 * computed.step_m) {
      gaps.back().hi = smp.free;
      continue;
    }
    gaps.push_back({smp.side, smp.free, smp.free, why});
  }
  out << "  off the surface: " << gaps.size() << " stretch(es)" << (gaps.empty() ? "" : ":");
  for (const Gap& g : gaps) {
    const ConstraintSurface& side = s.computed_surface->sides[static_cast<size_t>(g.side)];
    const Vec3 a = side.frame * Vec3(g.lo, 0, 0), b = side.frame * Vec3(g.hi, 0, 0);
    out << " " << side.name << " [" << mm(a.x()) << ", " << mm(a.y()) << "]-[" << mm(b.x()) << ", "
        << mm(b.y()) << "] " << mm(g.hi - g.lo + computed.step_m) << " m: " << g.why << ";";
  }
  out << "\n";
}

void reportPieces(std::ostream& out, const TaskContext& ctx) {
  const Scene& s = ctx.scene();
  const ComputedSurface& computed = ctx.computedSurface();
  const auto mm = [](double v) { return formatNumber(std::round(v * 1000.0) / 1000.0); };
  out << "  constraint: ";
  if (s.computed_surface) {
    out << "computed on " << s.computed_surface->sides.size() << " side(s) at "
        << formatNumber(s.computed_surface->step_m) << " m, " << toString(computed.kind) << " "
        << formatNumber(computed.length_m) << " m in " << s.constraint.size() << " piece(s) on "
        << computed.sides_used << " side(s):";
  } else {
    out << "hand-entered, " << s.constraint.size() << " piece(s):";
  }
  for (const ConstraintSurface& c : s.constraint) {
    out << " " << c.name;
    if (c.select[0] == c.select[1]) continue;  // a plane
    const Vec3 a = c.frame * Vec3(c.free_min.x(), 0, 0), b = c.frame * Vec3(c.free_max.x(), 0, 0);
    out << " [" << mm(a.x()) << ", " << mm(a.y()) << "]-[" << mm(b.x()) << ", " << mm(b.y()) << "] "
        << mm(c.free_max.x() - c.free_min.x()) << " m;";
  }
  out << "\n";
  reportGaps(out, ctx);
  if (computed.kind != SurfaceKind::Reachable) return;
  // The stretches of the reachable surface where the held object overlaps a body: on the
  // paper's surface, not graspable.
  const std::vector<OccupiedStretch> occupied = computed.occupied();
  double length = 0.0;
  for (const OccupiedStretch& o : occupied) length += o.free_max - o.free_min + computed.step_m;
  out << "  occupied: " << formatNumber(std::round(length * 1000.0) / 1000.0) << " m in "
      << occupied.size() << " stretch(es)" << (occupied.empty() ? "" : ":");
  for (const OccupiedStretch& o : occupied) {
    const ConstraintSurface& c = s.constraint[o.piece];
    const Vec3 a = c.frame * Vec3(o.free_min, 0, 0), b = c.frame * Vec3(o.free_max, 0, 0);
    std::string bodies;
    for (const std::string& id : o.bodies) bodies += (bodies.empty() ? "" : "+") + id;
    out << " " << c.name << " [" << mm(a.x()) << ", " << mm(a.y()) << "]-[" << mm(b.x()) << ", "
        << mm(b.y()) << "] by " << bodies << ";";
  }
  out << "\n";
}

}  // namespace pgb::bench
