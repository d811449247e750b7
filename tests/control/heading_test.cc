// The heading hold (control/heading.h): the error, its clamp and the VRN inputs, against values
// computed by hand; and that its VRN inputs shrink one side's TC swing in the network.
#include "sarnwalk/control/heading.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::control {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Heading, WrapsIntoMinusPiToPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.3), 0.3);
  EXPECT_NEAR(WrapAngle(2 * kPi + 0.3), 0.3, 1e-12);
  EXPECT_NEAR(WrapAngle(-2 * kPi - 0.3), -0.3, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);  // -pi is pi: the interval is (-pi, pi]
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
}

// psi_0 = 0.5 (the first call). k = 4, a_max = 0.6:
//   psi = 0.4: e = 0.1, a = 0.4 -> I3 = -0.6, I4 = -1 (turned right: the left side slows)
//   psi = 0.7: e = -0.2, a = -0.8 -> clamp -0.6 -> I3 = -1, I4 = -0.4
//   psi across the wrap: psi_0 = 3.1, psi = -3.1: e = wrap(6.2) = 6.2 - 2 pi = -0.0832 -> a =
//   -0.3327
TEST(Heading, InputsFollowTheClampedError) {
  HeadingParams p;
  p.gain = 4.0;
  p.max = 0.6;
  HeadingState s;
  auto in = StepHeading(p, 0.5, s);
  EXPECT_TRUE(s.started);
  EXPECT_DOUBLE_EQ(s.reference, 0.5);
  EXPECT_DOUBLE_EQ(in[0], -1.0);
  EXPECT_DOUBLE_EQ(in[1], -1.0);
  in = StepHeading(p, 0.4, s);
  EXPECT_NEAR(in[0], -0.6, 1e-12);
  EXPECT_DOUBLE_EQ(in[1], -1.0);
  in = StepHeading(p, 0.7, s);
  EXPECT_DOUBLE_EQ(in[0], -1.0);
  EXPECT_NEAR(in[1], -0.4, 1e-12);
  HeadingState w;
  StepHeading(p, 3.1, w);
  in = StepHeading(p, -3.1, w);
  EXPECT_DOUBLE_EQ(in[0], -1.0);
  EXPECT_NEAR(in[1], -1.0 + 4.0 * (2 * kPi - 6.2), 1e-12);
}

// with I3 raised to 0 the left VRN's output (the left TC swing) stops, the right one keeps its
// amplitude: the robot turns left.
TEST(Heading, ARaisedInputShrinksThatSidesSwing) {
  neural::LocomotionNetwork net;
  for (int t = 0; t < 300; ++t) net.Step();
  net.SetVrnInputs(0.0, -1.0);
  for (int t = 0; t < 3; ++t) net.Step();  // the VRN's three layers take the new input
  double left = 0, right = 0;
  for (int t = 0; t < 300; ++t) {
    net.Step();
    left = std::max(left, std::abs(net.signals().vrn_left));
    right = std::max(right, std::abs(net.signals().vrn_right));
  }
  EXPECT_LT(left, 0.05);
  EXPECT_GT(right, 0.5);
}

}  // namespace
}  // namespace sarnwalk::control
