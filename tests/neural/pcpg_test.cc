#include "sarnwalk/neural/pcpg.h"

#include <gtest/gtest.h>

#include "sarnwalk/neural/cpg.h"

namespace sarnwalk::neural {
namespace {

// A square input with known run lengths: 3 ticks above threshold, 7 below.
TEST(Pcpg, RampsFollowTheLastRunLengths) {
  PcpgParams p;
  PcpgState s;
  auto input = [](int t) { return (t % 10) < 3 ? 0.9 : 0.0; };
  // two full cycles to learn delta_up = 3 and delta_down = 7
  for (int t = 0; t < 20; ++t) Step(p, s, input(t));
  EXPECT_EQ(s.delta_up, 3);
  EXPECT_EQ(s.delta_down, 7);
  for (int t = 20; t < 30; ++t) {
    const double y = Step(p, s, input(t));
    const int k = t % 10;
    if (k < 3) {
      EXPECT_DOUBLE_EQ(y, 2.0 * (k + 1) / 3.0 - 1.0) << "rise tick " << k;
    } else {
      EXPECT_DOUBLE_EQ(y, 1.0 - 2.0 * (k - 2) / 7.0) << "fall tick " << k;
    }
  }
}

TEST(Pcpg, OutputIsClippedAtStartUp) {
  PcpgParams p;
  PcpgState s;
  // first rise with delta_up = 1 (initial): 2 up / 1 - 1 > 1 after the first tick, clipped
  for (int t = 0; t < 4; ++t) {
    const double y = Step(p, s, 0.9);
    EXPECT_LE(y, 1.0);
    EXPECT_GE(y, -1.0);
  }
}

// On the real CPG the rise lasts as long as o >= 0.85, about 16 % of the period.
TEST(Pcpg, RiseTimingOnTheCpg) {
  CpgParams cp;
  cp.mi = 0.06;  // period 60.2 ticks
  CpgState cs = InitialCpgState(cp);
  PcpgParams p;
  PcpgState s;
  int above = 0, rising_ticks = 0, total = 0;
  double prev = -1;
  for (int t = 0; t < 3000; ++t) {
    Step(cp, cs);
    const double y = Step(p, s, cs.o1);
    if (t > 1000) {
      ++total;
      if (cs.o1 >= 0.85) ++above;
      if (y > prev) ++rising_ticks;
      // at the end of a rise the output is exactly +1, at the end of a fall exactly -1
      if (s.sign == 1 && s.up == s.delta_up) {
        EXPECT_DOUBLE_EQ(y, 1.0);
      }
      if (s.sign == -1 && s.down == s.delta_down) {
        EXPECT_DOUBLE_EQ(y, -1.0);
      }
    }
    prev = y;
  }
  EXPECT_EQ(rising_ticks, above);  // the output rises exactly while the CPG is above threshold
  const double fraction = static_cast<double>(above) / total;
  EXPECT_NEAR(fraction, 0.16, 0.03);
  EXPECT_NEAR(s.delta_up + s.delta_down, 60.2, 1.0);  // one rise + one fall = one period
}

}  // namespace
}  // namespace sarnwalk::neural
