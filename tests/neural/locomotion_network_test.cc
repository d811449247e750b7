#include "sarnwalk/neural/locomotion_network.h"

#include <gtest/gtest.h>

#include "neural/neural_test_util.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::neural {
namespace {

using testing::PhaseDistance;
using testing::PhaseLag;
using testing::RecordSwingOnsets;

LocomotionNetwork MakeNetwork(double mi, const char* direction = "forward") {
  LocomotionParams p;
  p.mi = mi;
  p.direction = direction;
  return LocomotionNetwork(p);
}

TEST(LocomotionNetwork, EveryCommandStaysWithinRange) {
  for (const auto& gait : kGaits) {
    for (auto dir : kDirectionNames) {
      LocomotionNetwork net = MakeNetwork(gait.mi, std::string(dir).c_str());
      for (int t = 0; t < 3000; ++t) {
        const MotorCommand& c = net.Step();
        for (int m = 0; m < kNumMotors; ++m) {
          ASSERT_GE(c[m], -1.0) << gait.name << " " << dir << " " << kMotorNames[m];
          ASSERT_LE(c[m], 1.0) << gait.name << " " << dir << " " << kMotorNames[m];
          ASSERT_TRUE(std::isfinite(c[m]));
        }
      }
    }
  }
}

// Phase lags relative to R2 from the CTr commands. Tolerance: 0.03 of a period.
TEST(LocomotionNetwork, WaveIsMetachronal) {
  LocomotionNetwork net = MakeNetwork(GaitMi("wave"));
  const auto s = RecordSwingOnsets(net, 3000);
  const double period = testing::MeanPeriod(s.ticks[kR2]);
  EXPECT_NEAR(period, 106.6, 1.0);
  // R2 -> R1 -> R0 -> L2 -> L1 -> L0, each lag = CTr delay / period
  const Leg order[] = {kR1, kR0, kL2, kL1, kL0};
  double prev = 0.0;
  for (Leg leg : order) {
    const double lag = PhaseLag(s, kR2, leg);
    EXPECT_GT(lag, prev) << kLegNames[leg];
    EXPECT_LT(lag - prev, 0.25) << kLegNames[leg];
    EXPECT_NEAR(lag, kCtrDelay[leg] / period, 0.03) << kLegNames[leg];
    prev = lag;
  }
}

TEST(LocomotionNetwork, CaterpillarMovesPairsInPhase) {
  LocomotionNetwork net = MakeNetwork(GaitMi("caterpillar"));
  const auto s = RecordSwingOnsets(net, 3000);
  for (auto [r, l] : {std::pair{kR0, kL0}, std::pair{kR1, kL1}, std::pair{kR2, kL2}}) {
    EXPECT_LT(PhaseDistance(PhaseLag(s, kR2, r), PhaseLag(s, kR2, l)), 0.05)
        << kLegNames[r] << "/" << kLegNames[l];
  }
  // back to front: hind, then middle, then front pair
  EXPECT_NEAR(PhaseLag(s, kR2, kR1), 0.36, 0.05);
  EXPECT_NEAR(PhaseLag(s, kR2, kR0), 0.72, 0.05);
}

TEST(LocomotionNetwork, TripodAlternatesTwoGroupsInAntiphase) {
  LocomotionNetwork net = MakeNetwork(GaitMi("tripod"));
  const auto s = RecordSwingOnsets(net, 3000);
  const Leg a[] = {kR2, kR0, kL1}, b[] = {kR1, kL2, kL0};
  for (Leg x : a) {
    EXPECT_LT(PhaseDistance(PhaseLag(s, kR2, x), 0.0), 0.08) << kLegNames[x];
  }
  for (Leg x : b) {
    EXPECT_LT(PhaseDistance(PhaseLag(s, kR2, x), 0.5), 0.08) << kLegNames[x];
  }
}

// mean TC command change while the leg is lifted (CTr premotor above -1): > 0 = protraction in swing.
std::array<double, kNumLegs> SwingTcVelocity(const char* direction) {
  LocomotionNetwork net = MakeNetwork(0.06, direction);
  std::array<double, kNumLegs> sum{}, prev{};
  std::array<int, kNumLegs> n{};
  for (int t = 0; t < 3000; ++t) {
    const MotorCommand& c = net.Step();
    for (int l = 0; l < kNumLegs; ++l) {
      const double tc = c[TcMotor(static_cast<Leg>(l))];
      if (t > 300 && net.ctr_premotor(static_cast<Leg>(l)) > -1.0) {
        sum[l] += tc - prev[l];
        ++n[l];
      }
      prev[l] = tc;
    }
  }
  for (int l = 0; l < kNumLegs; ++l) sum[l] /= n[l];
  return sum;
}

TEST(LocomotionNetwork, BackwardReversesTheTcPhase) {
  const auto fwd = SwingTcVelocity("forward");
  const auto bwd = SwingTcVelocity("backward");
  for (int l = 0; l < kNumLegs; ++l) {
    EXPECT_GT(fwd[l], 0.005) << kLegNames[l];  // forward: the leg swings forward
    EXPECT_LT(bwd[l], -0.005) << kLegNames[l];  // backward: it swings back
  }
}

TEST(LocomotionNetwork, TurnsReverseOneSide) {
  const auto left = SwingTcVelocity("left");
  const auto right = SwingTcVelocity("right");
  for (int l = 0; l < kNumLegs; ++l) {
    const bool is_left = IsLeft(static_cast<Leg>(l));
    // turning left: the left legs step backward, the right legs forward; and mirrored
    if (is_left) {
      EXPECT_LT(left[l], -0.005) << kLegNames[l];
      EXPECT_GT(right[l], 0.005) << kLegNames[l];
    } else {
      EXPECT_GT(left[l], 0.005) << kLegNames[l];
      EXPECT_LT(right[l], -0.005) << kLegNames[l];
    }
  }
}

TEST(LocomotionNetwork, ResetAndDeterminism) {
  LocomotionNetwork a = MakeNetwork(0.09), b = MakeNetwork(0.09);
  for (int t = 0; t < 500; ++t) ASSERT_EQ(a.Step(), b.Step());
  const MotorCommand first = [] {
    LocomotionNetwork n = MakeNetwork(0.09);
    return n.Step();
  }();
  a.Reset();
  EXPECT_EQ(a.Step(), first);
}

TEST(LocomotionNetwork, BadInputNamesTheRange) {
  LocomotionParams p;
  p.mi = 0.9;
  try {
    LocomotionNetwork net(p);
    FAIL() << "no error for mi 0.9";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "mi must be in [0, 0.5], got 0.9");
  }
  p.mi = 0.06;
  p.direction = "up";
  EXPECT_THROW(LocomotionNetwork{p}, UserError);
  LocomotionNetwork net;
  EXPECT_THROW(net.SetMi(-0.1), UserError);
}

TEST(Gaits, TableAndLookup) {
  EXPECT_EQ(GaitMi("wave"), 0.02);
  EXPECT_EQ(GaitMi("tetrapod"), 0.06);
  EXPECT_EQ(GaitMi("caterpillar"), 0.09);
  EXPECT_EQ(GaitMi("tripod"), 0.16);
  try {
    GaitMi("gallop");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("wave, fast_wave, tetrapod"), std::string::npos);
  }
}

}  // namespace
}  // namespace sarnwalk::neural
