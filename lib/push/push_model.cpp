#include "push/push_model.h"

#include <algorithm>
#include <cmath>

#include "core/enum_names.h"
#include "core/error.h"

namespace pgb {

namespace {
constexpr EnumName<PushSide> kSideNames[] = {
    {PushSide::PosX, "+x"}, {PushSide::PosY, "+y"}, {PushSide::NegX, "-x"}, {PushSide::NegY, "-y"}};
}  // namespace

const char* toString(PushSide s) { return nameIn(kSideNames, s); }

PushSide pushSideFromString(const std::string& s) {
  if (const auto side = valueIn(kSideNames, s)) return *side;
  throw InputError("push side: expected one of " + namesIn(kSideNames) + ", got '" + s + "'");
}

Eigen::Vector2d pushDirection(PushSide s) {
  // Exact axis vectors: the four sides are rotations of one another.
  static const Eigen::Vector2d dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return dirs[static_cast<int>(s)];
}

PushContact pushContact(const Vec3& size, PushSide s, double hand_width_m) {
  const bool along_x = (s == PushSide::PosX || s == PushSide::NegX);
  PushContact c;
  c.depth_m = 0.5 * (along_x ? size.x() : size.y());
  const double half_face = 0.5 * (along_x ? size.y() : size.x());
  // A hand narrower than the face touches only over its own width.
  c.half_length_m = hand_width_m > 0.0 ? std::min(half_face, 0.5 * hand_width_m) : half_face;
  return c;
}

double minTurningRadius(const PushContact& c, double mu) {
  const double a = c.half_length_m, d = c.depth_m;
  return std::max(a + d / mu, (a * a + d * d) / a);
}

double turningRadius(const Vec3& size, PushSide s, const PushOptions& o) {
  if (o.turning_radius_m > 0.0) return o.turning_radius_m;
  return minTurningRadius(pushContact(size, s, o.hand_width_m), o.pusher_friction);
}

Pose2 handPose(const Pose2& object, const Vec3& size, PushSide s, double hand_depth_m) {
  const bool along_x = (s == PushSide::PosX || s == PushSide::NegX);
  const double d = 0.5 * (along_x ? size.x() : size.y());
  const Eigen::Vector2d local = -(d + 0.5 * hand_depth_m) * pushDirection(s);
  const double c = std::cos(object.theta), sn = std::sin(object.theta);
  Pose2 h;
  h.x = object.x + c * local.x() - sn * local.y();
  h.y = object.y + sn * local.x() + c * local.y();
  h.theta = wrapAngle(object.theta + 0.5 * M_PI * static_cast<int>(s));
  return h;
}

}  // namespace pgb
