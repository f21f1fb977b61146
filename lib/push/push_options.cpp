#include "push/push_options.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace pgb {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream s;
  s << "push." << field << ": expected " << rule << ", got " << value;
  throw InputError(s.str());
}

}  // namespace

void PushOptions::validate() const {
  const auto finite = [](double v) { return std::isfinite(v); };
  require(finite(resolution_m) && resolution_m >= 1e-3 && resolution_m <= 0.1, "resolution_m",
          resolution_m, "a value in [0.001, 0.1]");
  require(num_headings >= 16 && num_headings % 8 == 0 && num_headings <= 64, "num_headings",
          num_headings, "a multiple of 8 in [16, 64]");
  require(finite(pusher_friction) && pusher_friction > 0.0, "pusher_friction", pusher_friction,
          "a positive number");
  require(finite(turning_radius_m) && turning_radius_m >= 0.0, "turning_radius_m", turning_radius_m,
          "0 (derive) or a positive radius");
  require(turning_radius_m == 0.0 || turning_radius_m >= 2.0 * resolution_m, "turning_radius_m",
          turning_radius_m, "at least two lattice cells");
  require(finite(hand_depth_m) && hand_depth_m >= 0.0, "hand_depth_m", hand_depth_m,
          "a non-negative number");
  require(finite(hand_width_m) && hand_width_m >= 0.0, "hand_width_m", hand_width_m,
          "a non-negative number");
  require(finite(support_margin_m) && support_margin_m >= 0.0, "support_margin_m", support_margin_m,
          "a non-negative number");
  require(finite(layer_margin_m) && layer_margin_m >= 0.0, "layer_margin_m", layer_margin_m,
          "a non-negative number");
  require(finite(sample_spacing_m) && sample_spacing_m > 0.0 && sample_spacing_m <= resolution_m,
          "sample_spacing_m", sample_spacing_m, "a value in (0, resolution_m]");
  require(sides[0] || sides[1] || sides[2] || sides[3], "sides", 0, "at least one enabled side");
  require(finite(unreachable_penalty_per_m) && unreachable_penalty_per_m > 0.0,
          "unreachable_penalty_per_m", unreachable_penalty_per_m, "a positive number");
}

}  // namespace pgb
