// Gap crossing on its own, against hand-computed values.
#include "sarnwalk/control/gap_crossing.h"

#include <gtest/gtest.h>

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;

// S_peak_prev R0 = 4, L0 = 6: G = 5 > 3. Tilt min(0.03 x 5, 0.6) = 0.15 for k <= 80, -0.1 for
// k <= 100, 0 for k <= 200, then k = 0; front legs TC + min(S, 20), FTi + min(1.5 S, 40).
TEST(GapCrossing, TiltsUpReachesAndTimesOut) {
  const GapParams p;
  std::array<LegReflexState, kNumLegs> legs{};
  legs[kR0].search_peak_prev = 4.0;
  legs[kL0].search_peak_prev = 6.0;
  legs[kR1].search_peak_prev = 100.0;  // not a front leg
  GapState s;
  neural::LegAdaptation out;
  EXPECT_NEAR(StepGapCrossing(p, legs, s, out), 0.15, kEps);
  EXPECT_EQ(s.counter, 1);
  EXPECT_NEAR(s.signal, 5.0, kEps);
  EXPECT_EQ(out.tc_offset_deg[kR0], 4.0);
  EXPECT_EQ(out.tc_offset_deg[kL0], 6.0);
  EXPECT_EQ(out.fti_offset_deg[kR0], 6.0);
  EXPECT_EQ(out.fti_offset_deg[kL0], 9.0);
  EXPECT_EQ(out.tc_offset_deg[kR1], 0.0);
  s.counter = 79;
  EXPECT_NEAR(StepGapCrossing(p, legs, s, out), 0.15, kEps);  // k = 80
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), -0.1);          // k = 81
  s.counter = 100;
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), 0.0);  // k = 101
  s.counter = 200;
  out = {};
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), 0.0);  // k = 201: back to 0
  EXPECT_EQ(s.counter, 0);
  EXPECT_EQ(out.tc_offset_deg[kR0], 4.0);  // the reach of that tick is still written
  // below the threshold and no crossing under way: nothing
  legs[kR0].search_peak_prev = legs[kL0].search_peak_prev = 3.0;
  out = {};
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), 0.0);
  EXPECT_EQ(s.counter, 0);
  EXPECT_EQ(out.tc_offset_deg[kR0], 0.0);
  // a large G is capped at bj_max: min(0.03 x 40, 0.6)
  legs[kR0].search_peak_prev = legs[kL0].search_peak_prev = 40.0;
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), 0.6);
  EXPECT_EQ(out.tc_offset_deg[kR0], 20.0);
  EXPECT_EQ(out.fti_offset_deg[kR0], 40.0);
}

// G above, below, above the threshold (3): k advances only in the ticks above it and holds in the
// others; the backbone follows the phase of k, and in the tilt-up phase the G of that tick.
// Tick t (from 1) of the sequence and what it should give, worked out by hand:
//   t   1..50   G = 5  k = t        tilt 0.03 x 5 = 0.15
//   t  51..80   G = 2  k = 50       tilt 0.03 x 2 = 0.06 (held in the up phase, follows G)
//   t  81..120  G = 5  k = t - 30   0.15 up to k = 80 (t = 110), then -0.1
//   t 121..130  G = 2  k = 90       -0.1 (held in the down phase)
//   t 131..240  G = 5  k = t - 40   -0.1 up to k = 100 (t = 140), then 0
//   t 241       G = 5  k = 201 -> 0 0
//   t 242       G = 5  k = 1        0.15 (the next crossing)
TEST(GapCrossing, CounterAdvancesOnlyAboveTheThreshold) {
  const GapParams p;
  std::array<LegReflexState, kNumLegs> legs{};
  GapState s;
  for (int t = 1; t <= 242; ++t) {
    const bool below = (t >= 51 && t <= 80) || (t >= 121 && t <= 130);
    const double g = below ? 2.0 : 5.0;
    int k = t;
    double bj = 0.15;
    if (t >= 51 && t <= 80) {
      k = 50;
      bj = 0.06;
    } else if (t >= 81 && t <= 120) {
      k = t - 30;
      bj = t <= 110 ? 0.15 : -0.1;
    } else if (t >= 121 && t <= 130) {
      k = 90;
      bj = -0.1;
    } else if (t >= 131 && t <= 240) {
      k = t - 40;
      bj = t <= 140 ? -0.1 : 0.0;
    } else if (t == 241) {
      k = 0;
      bj = 0.0;
    } else if (t == 242) {
      k = 1;
    }
    legs[kR0].search_peak_prev = legs[kL0].search_peak_prev = g;
    neural::LegAdaptation out;
    const double got = StepGapCrossing(p, legs, s, out);
    ASSERT_EQ(s.counter, k) << "tick " << t;
    ASSERT_NEAR(got, bj, kEps) << "tick " << t;
    ASSERT_EQ(out.tc_offset_deg[kR0], g) << "tick " << t;  // the reach: min(1 x S, 20)
  }
}

// timeout = every-tick: once started, k advances in every tick, below the threshold too.
TEST(GapCrossing, EveryTickTimeoutCountsBelowTheThreshold) {
  GapParams p;
  p.timeout = "every-tick";
  std::array<LegReflexState, kNumLegs> legs{};
  GapState s;
  neural::LegAdaptation out;
  legs[kR0].search_peak_prev = legs[kL0].search_peak_prev = 5.0;
  StepGapCrossing(p, legs, s, out);
  legs[kR0].search_peak_prev = legs[kL0].search_peak_prev = 2.0;
  for (int t = 2; t <= 80; ++t) {
    ASSERT_NEAR(StepGapCrossing(p, legs, s, out), 0.06, kEps) << "tick " << t;
    ASSERT_EQ(s.counter, t);
  }
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), -0.1);  // k = 81
  for (int t = 82; t <= 201; ++t) StepGapCrossing(p, legs, s, out);
  EXPECT_EQ(s.counter, 0);                           // k = 201: back to 0
  EXPECT_EQ(StepGapCrossing(p, legs, s, out), 0.0);  // G below: no new crossing
  EXPECT_EQ(s.counter, 0);
}

}  // namespace
}  // namespace sarnwalk::control
