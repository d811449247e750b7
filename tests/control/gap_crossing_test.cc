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

}  // namespace
}  // namespace sarnwalk::control
