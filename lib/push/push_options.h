// PushOptions: every setting of the reconfiguration planner (lattice, push model,
// validity checks, start-cost map). SI units, radians.
#pragma once

#include <array>

#include "core/option_table.h"

namespace pgb {

struct PushOptions {
  /// Lattice cell size in x and y, m (the paper: 1 cm).
  double resolution_m = 0.01;
  /// Number of lattice headings; a multiple of 8, >= 16. The headings are the directions of
  /// small integer vectors (see lattice.h), so they are only approximately uniform.
  int num_headings = 16;
  /// Coulomb friction coefficient between hand and object (enters R_min, push_model.h).
  double pusher_friction = 0.5;
  /// Turning radius of every pushed side, m. 0 derives it per side from the push model.
  double turning_radius_m = 0.0;
  /// Hand box behind the pushed face: extent along the push direction, m. 0 with
  /// hand_width_m 0 disables the hand check.
  double hand_depth_m = 0.04;
  /// Hand box extent across the push direction, m; also bounds the contact width.
  double hand_width_m = 0.08;
  /// The object's centre of mass stays at least this far inside the support's top face, m.
  double support_margin_m = 0.02;
  /// Obstacles are world objects meeting the layer [top_z, top_z + object height + this], m.
  double layer_margin_m = 0.01;
  /// Path sampling step used to precompute the swept cells of a primitive, m.
  double sample_spacing_m = 0.0025;
  /// Sides that may push, indexed by PushSide (+x, +y, -x, -y of the object frame).
  std::array<bool, 4> sides = {true, true, true, true};
  /// Start-cost slope outside the reachable set: cost per metre to the nearest reachable
  /// cell (and outside the lattice), added to the largest reachable cost.
  double unreachable_penalty_per_m = 10.0;

  /// The fields above, as the config's `push` map names them (core/option_table.h).
  static const OptionTable<PushOptions>& fields();
  /// Throws InputError ("push.<field>: ...") naming the first field that breaks its rule:
  /// the table's bounds, then num_headings a multiple of 8, turning_radius_m 0 or at least
  /// two cells, sample_spacing_m at most resolution_m, at least one side.
  void validate() const;
  bool handEnabled() const { return hand_depth_m > 0.0 && hand_width_m > 0.0; }
};

}  // namespace pgb
