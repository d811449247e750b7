// The belly lift (control/belly_lift.h): its neuron against the closed form of a low-pass with a
// constant input, the hind feet's factor, and in the adaptive controller the CTr push it adds to
// every leg, the same as a constant posture offset of that size.
#include "sarnwalk/control/belly_lift.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sarnwalk/control/adaptive_controller.h"

namespace sarnwalk::control {
namespace {

SensorFrame Frame(double trunk_rear, double trunk_front, double hind_right, double hind_left) {
  SensorFrame f;
  f.trunk_contact = {trunk_rear, trunk_front};
  f.foot_contact.fill(1.0);
  f.foot_contact[kR2] = hind_right;
  f.foot_contact[kL2] = hind_left;
  return f;
}

// c = max(T_rear, T_front) (C_R2 + C_L2) / 2; the other legs' contacts do not count.
TEST(BellyLift, BellyContactIsTheTrunkTimesTheHindFeet) {
  EXPECT_EQ(BellyContact(Frame(1.0, 0.0, 1.0, 0.5)), 0.75);
  EXPECT_EQ(BellyContact(Frame(0.0, 1.0, 0.25, 0.25)), 0.25);
  EXPECT_EQ(BellyContact(Frame(1.0, 1.0, 0.0, 0.0)), 0.0);  // the hind feet hang
  EXPECT_EQ(BellyContact(Frame(0.0, 0.0, 1.0, 1.0)), 0.0);  // the belly is free
  SensorFrame f = Frame(1.0, 0.0, 1.0, 1.0);
  f.foot_contact = {0.0, 0.0, 1.0, 0.0, 0.0, 1.0};  // only the hind feet stand
  EXPECT_EQ(BellyContact(f), 1.0);
}

// from b = 0 with a constant input c: b(n) = c (1 - lp^n); the offset is k_b b(n); then without
// the belly contact b decays as b(n) lp^m.
TEST(BellyLift, LowPassesToTheClosedForm) {
  BellyParams p;
  p.gain = 30.0;
  p.lowpass = 0.9;
  BellyState s;
  const double c = 0.5;
  const SensorFrame on = Frame(1.0, 0.0, 0.5, 0.5);
  for (int n = 1; n <= 50; ++n) {
    const double offset = StepBelly(p, on, s);
    const double b = c * (1.0 - std::pow(0.9, n));
    ASSERT_NEAR(s.lift, b, 1e-14) << "tick " << n;
    ASSERT_NEAR(offset, 30.0 * b, 1e-12) << "tick " << n;
  }
  const double peak = s.lift;
  const SensorFrame off = Frame(0.0, 0.0, 1.0, 1.0);
  for (int m = 1; m <= 20; ++m) {
    StepBelly(p, off, s);
    ASSERT_NEAR(s.lift, peak * std::pow(0.9, m), 1e-14) << "tick " << m;
  }
}

// in the control condition (no forward models, no leg reflexes): the lift pushes every leg's CTr
// down by k_b b(n), tick by tick the same commands as a constant stance_ctr of that size at that
// tick; TC, FTi and the backbone are untouched. With the lift off the commands are those of the
// controller without it, whatever the belly reads.
TEST(BellyLift, PushesEveryLegsCtrLikeAPostureOffset) {
  ControllerConfig config;
  config.gait = "tetrapod";
  config.belly.gain = 30.0;
  config.belly.lowpass = 0.8;
  AdaptiveController lifted(config);
  config.belly.gain = 0.0;
  AdaptiveController off(config);
  AdaptiveController plain(ControllerConfig{.gait = "tetrapod"});
  const SensorFrame belly = Frame(1.0, 1.0, 1.0, 1.0);
  bool pushed = false;
  for (int n = 1; n <= 30; ++n) {
    const MotorCommand with = lifted.Step(belly);
    const MotorCommand base = plain.Step(belly);
    ASSERT_EQ(off.Step(belly), base) << "tick " << n;
    // a controller with the same history and this tick's lift as a constant offset
    ControllerConfig posture{.gait = "tetrapod"};
    posture.reflex.stance_ctr = 30.0 * (1.0 - std::pow(0.8, n));
    AdaptiveController same(posture);
    MotorCommand expected{};
    for (int t = 1; t <= n; ++t) expected = same.Step(belly);
    for (int m = 0; m < kNumMotors; ++m) {
      ASSERT_NEAR(with[m], expected[m], 1e-12) << "tick " << n << " motor " << kMotorNames[m];
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Motor ctr = CtrMotor(static_cast<Leg>(leg));
      ASSERT_LE(with[ctr], base[ctr]) << "tick " << n;
      pushed = pushed || with[ctr] < base[ctr];
    }
  }
  EXPECT_TRUE(pushed);
}

}  // namespace
}  // namespace sarnwalk::control
