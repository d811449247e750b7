// The dead-band rule unit on its own, against hand-computed accumulations and offsets.
#include "sarnwalk/control/reflex_dead_band.h"

#include <gtest/gtest.h>

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;

// S += max(Delta - 0.5, 0) in stance, E += max(-Delta - 0.5, 0) in swing.
TEST(DeadBandRule, AccumulatesTheErrorBeyondTheDeadBand) {
  DeadBandRule rule{DeadBandParams{}};
  LegReflexState s;
  const double stance_delta[] = {0.9, 0.3, 1.0, -0.8};  // S: 0.4, 0.4, 0.9, 0.9
  const double stance_s[] = {0.4, 0.4, 0.9, 0.9};
  for (int t = 0; t < 4; ++t) {
    s.delta = stance_delta[t];
    rule.Accumulate(kR0, 0.0, 0.0, s);
    EXPECT_NEAR(s.search, stance_s[t], kEps) << t;
    EXPECT_EQ(s.elevate, 0.0);
  }
  s.swing = true;
  const double swing_delta[] = {-0.8, -1.0, 0.7};  // E: 0.3, 0.8, 0.8
  const double swing_e[] = {0.3, 0.8, 0.8};
  for (int t = 0; t < 3; ++t) {
    s.delta = swing_delta[t];
    rule.Accumulate(kR0, 0.0, 0.0, s);
    EXPECT_NEAR(s.elevate, swing_e[t], kEps) << t;
    EXPECT_NEAR(s.search, 0.9, kEps);  // S is not touched in swing
  }
}

// a = max(S - 2, 0); CTr = min(a, 30), FTi = min(a, 40); hind legs x 0.7.
TEST(DeadBandRule, SearchesAboveItsThresholdWithCappedOffsets) {
  const DeadBandRule rule{DeadBandParams{}};
  LegReflexState s;
  neural::LegAdaptation out;
  s.search = 4.5;  // a = 2.5
  rule.Search(kL0, s, out);
  rule.Search(kL2, s, out);
  EXPECT_NEAR(out.ctr_offset_deg[kL0], 2.5, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kL0], 2.5, kEps);
  EXPECT_NEAR(out.ctr_offset_deg[kL2], 1.75, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kL2], 1.75, kEps);
  s.search = 50.0;  // a = 48: both capped
  rule.Search(kR1, s, out);
  rule.Search(kR2, s, out);
  EXPECT_EQ(out.ctr_offset_deg[kR1], 30.0);
  EXPECT_EQ(out.fti_offset_deg[kR1], 40.0);
  EXPECT_NEAR(out.ctr_offset_deg[kR2], 21.0, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kR2], 28.0, kEps);
  s.search = 2.0;  // at the threshold: nothing
  rule.Search(kR0, s, out);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 0.0);
}

// in swing: E > 1 or the previous swing's E > 1 lifts the leg (CTr -20, FTi +60).
TEST(DeadBandRule, ElevatesOnItsOwnSwingOrTheRememberedOne) {
  DeadBandRule rule{DeadBandParams{}};
  LegReflexState s;
  neural::LegAdaptation out;
  s.elevate = 1.2;
  rule.Elevate(kR0, s, out);  // stance: no elevation
  EXPECT_FALSE(s.elevating);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 0.0);
  s.swing = true;
  rule.Elevate(kR0, s, out);
  EXPECT_TRUE(s.elevating);
  EXPECT_EQ(out.ctr_offset_deg[kR0], -20.0);
  EXPECT_EQ(out.fti_offset_deg[kR0], 60.0);
  rule.StartSwing(kR1, s);  // E_prev = 1.2
  EXPECT_EQ(rule.leg(kR1).elevate_prev, 1.2);
  s.elevate = 0.0;
  rule.Elevate(kR1, s, out);
  EXPECT_TRUE(s.elevating);
  EXPECT_EQ(out.ctr_offset_deg[kR1], -20.0);
  rule.Elevate(kR2, s, out);  // R2 remembers nothing
  EXPECT_FALSE(s.elevating);
  EXPECT_FALSE(out.elevator[kR0]);  // never the original elevator
  DeadBandParams no_memory;
  no_memory.elevate_memory = false;
  DeadBandRule forgetful{no_memory};
  s.elevate = 1.2;
  forgetful.StartSwing(kR1, s);
  s.elevate = 0.0;
  forgetful.Elevate(kR1, s, out);
  EXPECT_FALSE(s.elevating);
}

}  // namespace
}  // namespace sarnwalk::control
