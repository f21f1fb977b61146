#include "push/push_options.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/geometry.h"

namespace pgb {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream s;
  s << "push." << field << ": expected " << rule << ", got " << value;
  throw InputError(s.str());
}

}  // namespace

const OptionTable<PushOptions>& PushOptions::fields() {
  using O = PushOptions;
  static const OptionTable<O> table = {
      {"resolution_m", &O::resolution_m, "m", 1e-3, 0.1, false, false,
       "lattice cell size in x and y (the paper: 1 cm)"},
      {"num_headings", &O::num_headings, "", 16, 64, false, false,
       "lattice headings, a multiple of 8 (directions of small integer vectors)"},
      {"pusher_friction", &O::pusher_friction, "", 0, kInf, true, false,
       "Coulomb friction between hand and object (enters R_min)"},
      {"turning_radius_m", &O::turning_radius_m, "m", 0, kInf, false, false,
       "turning radius of every pushed side; 0 derives it per side from the push model"},
      {"hand_depth_m", &O::hand_depth_m, "m", 0, kInf, false, false,
       "hand box behind the pushed face, along the push (0 with hand_width_m 0: no hand check)"},
      {"hand_width_m", &O::hand_width_m, "m", 0, kInf, false, false,
       "hand box across the push direction; also bounds the contact width"},
      {"support_margin_m", &O::support_margin_m, "m", 0, kInf, false, false,
       "the object's centre stays this far inside the support's top face"},
      {"layer_margin_m", &O::layer_margin_m, "m", 0, kInf, false, false,
       "obstacles: objects meeting [top_z, top_z + object height + this]"},
      {"sample_spacing_m", &O::sample_spacing_m, "m", 0, kInf, true, false,
       "path sampling step of a primitive's swept cells (at most resolution_m)"},
      {"sides", &O::sides, "", -kInf, kInf, false, false,
       "sides that may push: +x, +y, -x, -y of the object frame"},
      {"unreachable_penalty_per_m", &O::unreachable_penalty_per_m, "1/m", 0, kInf, true, false,
       "start-cost slope outside the reachable set, per metre to the nearest reachable cell"},
  };
  return table;
}

void PushOptions::validate() const {
  validateFields(*this, fields(), "push");
  require(num_headings % 8 == 0, "num_headings", num_headings, "a multiple of 8 in [16, 64]");
  require(turning_radius_m == 0.0 || turning_radius_m >= 2.0 * resolution_m, "turning_radius_m",
          turning_radius_m, "at least two lattice cells");
  require(sample_spacing_m <= resolution_m, "sample_spacing_m", sample_spacing_m,
          "a value in (0, resolution_m]");
  require(sides[0] || sides[1] || sides[2] || sides[3], "sides", 0, "at least one enabled side");
}

}  // namespace pgb
