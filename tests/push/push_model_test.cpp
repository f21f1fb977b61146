#include "push/push_model.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pgb {
namespace {

TEST(PushOptions, DefaultsValidate) { EXPECT_NO_THROW(PushOptions().validate()); }

TEST(PushOptions, ErrorNamesTheField) {
  PushOptions o;
  o.num_headings = 12;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("push.num_headings"), std::string::npos) << e.what();
  }
  o = PushOptions();
  o.pusher_friction = -1;
  EXPECT_THROW(o.validate(), InputError);
}

TEST(PushModel, RadiusFormula) {
  // Face wider than the hand: contact half-length = half the hand width.
  const Vec3 book(0.24, 0.18, 0.03);
  const PushContact cx = pushContact(book, PushSide::PosX, 0.08);
  EXPECT_DOUBLE_EQ(cx.depth_m, 0.12);
  EXPECT_DOUBLE_EQ(cx.half_length_m, 0.04);
  EXPECT_NEAR(minTurningRadius(cx, 0.5), std::max(0.04 + 0.24, (0.0016 + 0.0144) / 0.04), 1e-12);
  // Whole-face contact reproduces the design note's numbers (0.30 m and 0.33 m).
  EXPECT_NEAR(minTurningRadius(pushContact(book, PushSide::PosY, 0.0), 0.5), 0.30, 1e-12);
  EXPECT_NEAR(minTurningRadius(pushContact(book, PushSide::NegX, 0.0), 0.5), 0.33, 1e-12);
  // More friction never needs a larger radius.
  EXPECT_LE(minTurningRadius(cx, 1.0), minTurningRadius(cx, 0.5));
  PushOptions o;
  o.turning_radius_m = 0.5;
  EXPECT_EQ(turningRadius(book, PushSide::PosY, o), 0.5);
}

TEST(PushModel, HandBehindPushedFace) {
  const Vec3 book(0.24, 0.18, 0.03);
  const Pose2 obj{1.0, 2.0, 0.5 * M_PI};
  // Pushing +x of an object turned 90 degrees moves it along world +y: hand below it.
  const Pose2 h = handPose(obj, book, PushSide::PosX, 0.04);
  EXPECT_NEAR(h.x, 1.0, 1e-12);
  EXPECT_NEAR(h.y, 2.0 - 0.12 - 0.02, 1e-12);
  EXPECT_NEAR(h.theta, 0.5 * M_PI, 1e-12);
  EXPECT_EQ(pushSideFromString("-y"), PushSide::NegY);
  EXPECT_THROW(pushSideFromString("up"), InputError);
}

}  // namespace
}  // namespace pgb
