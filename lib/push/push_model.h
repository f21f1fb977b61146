// Quasi-static push model: the object is a bounded-curvature Dubins car that can move
// along its four body directions (paper §V, Fig. 3).
//
// Pushing side s moves the object in the direction s of its own frame; the hand is a box
// on the opposite face, moving rigidly with the object (sticking contact).
//
// Minimum turning radius. Object box with full extents (L_x, L_y); for side s let
// d = half extent along the push direction (centre of mass to pushed face) and
// a = half-length of the contact = min(half extent across the push, hand width / 2).
// A left turn rotates about a centre of rotation (COR) c = (0, R) in the frame
// (push direction = +x, pushed face at x = -d, contact |y| <= a). Two kinematic
// conditions in the spirit of Lynch & Mason (1996), "Stable pushing", each evaluated at
// the worst contact end point p = (-d, +-a):
//  1. Sticking: the velocity of every contact point, w x (p - c) = w (R - y, -d), lies
//     inside the friction cone about the face normal: d / (R - y) <= mu, i.e.
//     R >= a + d / mu (the COR lies beyond the line through the contact end that is
//     perpendicular to the friction-cone edge).
//  2. No rolling off the contact end: the COR must lie beyond the line through the
//     contact end perpendicular to the ray from the centre of mass, c.p >= |p|^2, so that
//     the end point does not move away from the centre (the object would start to pivot
//     about it): R >= (a^2 + d^2) / a.
// R_min = max(a + d / mu, (a^2 + d^2) / a). This is a sufficient-looking kinematic
// bound, not Lynch & Mason's full stability region (which needs the pressure
// distribution's bounds); PushOptions::turning_radius_m overrides it.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/geometry.h"
#include "push/push_options.h"

namespace pgb {

/// Direction (object frame) in which the object moves; the hand is on the opposite face.
enum class PushSide : int { PosX = 0, PosY = 1, NegX = 2, NegY = 3 };
constexpr int kNumPushSides = 4;

const char* toString(PushSide s);
/// Inverse of toString ("+x", "+y", "-x", "-y"); throws InputError otherwise.
PushSide pushSideFromString(const std::string& s);

/// Unit push direction in the object frame.
Eigen::Vector2d pushDirection(PushSide s);

/// Contact geometry of one side: d (centre of mass to pushed face) and a (contact
/// half-length), m.
struct PushContact {
  double depth_m = 0.0;
  double half_length_m = 0.0;
};
PushContact pushContact(const Vec3& object_size, PushSide s, double hand_width_m);

/// R_min = max(a + d / mu, (a^2 + d^2) / a) (see the header comment), m.
double minTurningRadius(const PushContact& c, double mu);

/// The radius the lattice uses for side s: the override if set, else minTurningRadius.
double turningRadius(const Vec3& object_size, PushSide s, const PushOptions& o);

/// Pose of the hand box centre for an object at `object` pushed on side s; the hand
/// frame's x axis is the push direction (box extents: hand_depth_m along x, hand_width_m
/// along y).
Pose2 handPose(const Pose2& object, const Vec3& object_size, PushSide s, double hand_depth_m);

}  // namespace pgb
