#include "sarnwalk/neural/delay_line.h"

#include <gtest/gtest.h>

#include <vector>

#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::neural {
namespace {

TEST(DelayLine, ReturnsThePastValues) {
  DelayLine line(5);
  for (int t = 1; t <= 20; ++t) {
    line.Push(t);
    for (int d = 0; d <= 5; ++d) EXPECT_EQ(line.At(d), t - d > 0 ? t - d : 0.0) << t << " " << d;
  }
}

TEST(DelayLine, TablesFollowTheFormulas) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int i = leg % 3;                       // 0 front, 1 middle, 2 hind
    const int left = leg >= kL0 ? kTauL : 0;
    EXPECT_EQ(kTcDelay[leg], (2 - i) * kTau + left);
    EXPECT_EQ(kCtrDelay[leg], (2 - i) * (kTau + 1) + left);
    EXPECT_EQ(kFtiDelay[leg], (i == 1 ? kTau - 1 : (2 - i) * kTau) + left);
  }
  EXPECT_EQ(kTcDelay, (std::array<int, kNumLegs>{32, 16, 0, 80, 64, 48}));
  EXPECT_EQ(kCtrDelay, (std::array<int, kNumLegs>{34, 17, 0, 82, 65, 48}));
  EXPECT_EQ(kFtiDelay, (std::array<int, kNumLegs>{32, 15, 0, 80, 63, 48}));
}

// Every joint signal of the network is exactly its source signal, delayed as tabled. With the
// forward direction both VRNs see the same inputs, so right hind (delay 0) is the source of all.
TEST(DelayLine, EveryNetworkDelayIsExactlyAsTabled) {
  LocomotionParams p;
  p.mi = 0.06;
  LocomotionNetwork net(p);
  std::vector<LocomotionSignals> trace;
  for (int t = 0; t < 600; ++t) {
    net.Step();
    trace.push_back(net.signals());
  }
  for (int t = 200; t < 600; ++t) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto& now = trace[t];
      EXPECT_EQ(now.tc_premotor[leg], trace[t - kTcDelay[leg]].tc_premotor[kR2]) << "TC leg " << leg;
      EXPECT_EQ(now.ctr_premotor[leg], trace[t - kCtrDelay[leg]].ctr_premotor[kR2])
          << "CTr leg " << leg;
      // FTi: front = -hind source; middle has its own source (R1 at delay 15, L1 at 63)
      const int pos = leg % 3;
      if (pos == 1) {
        EXPECT_EQ(now.fti_premotor[leg],
                  trace[t - (kFtiDelay[leg] - kFtiDelay[kR1])].fti_premotor[kR1]);
      } else {
        const double sign = pos == 0 ? -1.0 : 1.0;
        EXPECT_EQ(now.fti_premotor[leg], sign * trace[t - kFtiDelay[leg]].fti_premotor[kR2])
            << "FTi leg " << leg;
      }
    }
  }
}

}  // namespace
}  // namespace sarnwalk::neural
