// The premotor source neurons and FTi gains (premotor.h), computed here independently from the
// network's PSN and VRN outputs with the numbers written out, not with the header's constants.
#include "sarnwalk/neural/premotor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sarnwalk/neural/delay_line.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::neural {
namespace {

constexpr double kTol = 1e-12;

// the first tick from the initial state: the PSN starts at zero, so y11 = tanh(-1.35) and the
// hind FTi source is tanh(-5 tanh(-1.35) - 0.5); walking forward (I4 = -1) R2's FTi premotor value
// is 1.5 times that, 1.4986960476212041 (computed by hand). The VRNs still output 0, so TC is
// tanh(0) = 0, and the CTr source falls from the empty line's 0: stance, -1.
TEST(Premotor, FirstTickByHand) {
  LocomotionNetwork net;
  net.Step();
  const LocomotionSignals& s = net.signals();
  EXPECT_NEAR(s.psn_11, -0.874053287886007, kTol);
  EXPECT_NEAR(s.fti_premotor[kR2], 1.4986960476212041, kTol);
  EXPECT_EQ(s.tc_premotor[kR2], 0.0);
  EXPECT_EQ(s.ctr_premotor[kR2], -1.0);
  EXPECT_EQ(s.fti_premotor[kR1], 0.0);  // its delay line is still empty
}

// every leg's TC, CTr and FTi premotor value over a walk, against the equations with the delays
// of the tables: TC tanh(-2.5 v(t - d)), CTr tanh(5 y11(t - d) - 0.5) (-1 while it falls), FTi
// -1.5 (-I) tanh(-5 y11 - 0.5) front, -1.2 tanh(5 y10 - 0.5) middle, 1.5 (-I) tanh(-5 y11 - 0.5)
// hind.
void CheckWalk(const char* direction) {
  LocomotionParams p;
  p.direction = direction;
  LocomotionNetwork net(p);
  const auto inputs = VrnInputs(ParseDirection(direction));  // I3 (left), I4 (right)
  std::vector<LocomotionSignals> s;
  for (int t = 0; t < 2000; ++t) {
    net.Step();
    s.push_back(net.signals());
  }
  for (int t = kMaxDelay + 1; t < static_cast<int>(s.size()); ++t) {
    for (int i = 0; i < kNumLegs; ++i) {
      const Leg leg = static_cast<Leg>(i);
      const bool left = IsLeft(leg);
      const double side = left ? inputs[0] : inputs[1];
      const auto& tc_src = s[t - kTcDelay[i]];
      const double v = left ? tc_src.vrn_left : tc_src.vrn_right;
      const std::string at =
          std::string(direction) + " " + std::string(kLegNames[i]) + " tick " + std::to_string(t);
      EXPECT_NEAR(s[t].tc_premotor[i], std::tanh(-2.5 * v), kTol) << at;
      const double c = std::tanh(5.0 * s[t - kCtrDelay[i]].psn_11 - 0.5);
      const double c_prev = std::tanh(5.0 * s[t - 1 - kCtrDelay[i]].psn_11 - 0.5);
      EXPECT_NEAR(s[t].ctr_premotor[i], c < c_prev ? -1.0 : c, kTol) << at;
      const auto& fti_src = s[t - kFtiDelay[i]];
      double fti = 0.0;
      switch (LegPosition(leg)) {
        case 0:
          fti = -1.5 * -side * std::tanh(-5.0 * fti_src.psn_11 - 0.5);
          break;
        case 1:
          fti = -1.2 * std::tanh(5.0 * fti_src.psn_10 - 0.5);
          break;
        default:
          fti = 1.5 * -side * std::tanh(-5.0 * fti_src.psn_11 - 0.5);
          break;
      }
      EXPECT_NEAR(s[t].fti_premotor[i], fti, kTol) << at;
    }
  }
}

TEST(Premotor, EveryLegFollowsTheEquationsForward) { CheckWalk("forward"); }
// turning left sets I3 = +1: the left front and hind FTi gains change sign
TEST(Premotor, EveryLegFollowsTheEquationsTurningLeft) { CheckWalk("left"); }

TEST(Premotor, ConstantsAreThePublishedWeights) {
  EXPECT_EQ(kTcSourceWeight, -2.5);
  EXPECT_EQ(kCtrSourceWeight, 5.0);
  EXPECT_EQ(kFtiSourceWeight, -5.0);
  EXPECT_EQ(kFtiMiddleSourceWeight, 5.0);
  EXPECT_EQ(kSourceBias, -0.5);
  EXPECT_EQ(kFtiFrontGain, -1.5);
  EXPECT_EQ(kFtiMiddleGain, -1.2);
  EXPECT_EQ(kFtiHindGain, 1.5);
}

}  // namespace
}  // namespace sarnwalk::neural
