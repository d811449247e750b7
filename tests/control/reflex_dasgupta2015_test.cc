// The dasgupta2015 rule unit on its own, against hand-computed values (with l = 0.5 and a search
// threshold of 0.1, so that a few ticks suffice).
#include "sarnwalk/control/reflex_dasgupta2015.h"

#include <gtest/gtest.h>

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;
// MI 0.06: exp(0.66) = 1.9347923344020317
constexpr double kKp = 11.9347923344020317, kKid = 2.4347923344020317;

Dasgupta2015Rule FastRule() {
  Dasgupta2015Params p;
  p.rc_error_lowpass = 0.5;
  p.rc_search_threshold = 0.1;
  return Dasgupta2015Rule(p, Manoonpong2013Params{}, {30.0, 40.0}, 0.06);
}

// from f = p = -1, ebar = 0, a = 0.2, l = 0.5; stance, RF = 1 each tick:
//   FC 0: f = -0.6,   p = -1, e = 0.4,   ebar = 0.2,   I = 0.2,   A = 0.2 kp + 0.2 ki + 0.2 kd
//   FC 0: f = -0.28,  p = -1, e = 0.72,  ebar = 0.46,  I = 0.66,  A = 0.46 kp + 0.66 ki + 0.26 kd
//   FC 1: f = -0.424, p = -1, e = 0.576, ebar = 0.518, I = 1.178, A = 0.518 kp + 1.178 ki + 0.058
//   kd
// then a swing (A_prev = A, I = 0), RF 0:
//   FC 1: f = -0.5392,   p = -0.6,  e = 0.0608,  ebar = 0.2894,  E = 0.2894
//   FC 0: f = -0.23136,  p = -0.28, e = 0.04864, ebar = 0.16902, E = 0.45842
TEST(Dasgupta2015Rule, APidOfTheLowPassedErrorInStanceAndItsSumInSwing) {
  Dasgupta2015Rule rule = FastRule();
  LegReflexState s;
  const double fc[] = {0.0, 0.0, 1.0}, ebar[] = {0.2, 0.46, 0.518}, sum[] = {0.2, 0.66, 1.178};
  const double a[] = {0.2 * kKp + 0.4 * kKid, 0.46 * kKp + 0.92 * kKid, 0.518 * kKp + 1.236 * kKid};
  for (int t = 0; t < 3; ++t) {
    rule.Accumulate(kR0, 1.0, fc[t], s);
    EXPECT_NEAR(rule.leg(kR0).error_lp, ebar[t], kEps) << t;
    EXPECT_NEAR(rule.leg(kR0).error_sum, sum[t], kEps) << t;
    EXPECT_NEAR(s.search, a[t], 1e-10) << t;
    EXPECT_EQ(s.elevate, 0.0);
  }
  EXPECT_NEAR(s.search, 9.191625754541164, 1e-10);
  rule.StartSwing(kR0, s);
  StartSwing(s);
  s.swing = true;
  EXPECT_NEAR(rule.leg(kR0).search_prev, 9.191625754541164, 1e-10);
  EXPECT_EQ(rule.leg(kR0).error_sum, 0.0);
  rule.Accumulate(kR0, 0.0, 1.0, s);
  EXPECT_NEAR(rule.leg(kR0).error_lp, 0.2894, kEps);
  EXPECT_NEAR(s.elevate, 0.2894, kEps);
  rule.Accumulate(kR0, 0.0, 0.0, s);
  EXPECT_NEAR(s.elevate, 0.45842, kEps);
  EXPECT_EQ(s.search, 0.0);  // A is not touched in swing
  // ebar >= rc_elevate_below clears E
  Dasgupta2015Params high;
  high.rc_elevate_below = 0.1;
  high.rc_error_lowpass = 0.5;
  Dasgupta2015Rule clears(high, Manoonpong2013Params{}, {30.0, 40.0}, 0.06);
  LegReflexState t;
  t.swing = true;
  t.elevate = 3.0;
  clears.Accumulate(kR0, 1.0, 0.0, t);  // ebar = 0.2
  EXPECT_EQ(t.elevate, 0.0);
}

TEST(Dasgupta2015Rule, BelowItsThresholdAIsZeroAndISumKept) {
  Dasgupta2015Params p;  // l = 0.95, threshold 0.45
  Dasgupta2015Rule rule(p, Manoonpong2013Params{}, {30.0, 40.0}, 0.06);
  LegReflexState s;
  rule.Accumulate(kL2, 1.0, 0.0, s);  // ebar = 0.05 x 0.4 = 0.02
  EXPECT_NEAR(rule.leg(kL2).error_lp, 0.02, kEps);
  EXPECT_EQ(s.search, 0.0);
  EXPECT_EQ(rule.leg(kL2).error_sum, 0.0);
  EXPECT_EQ(rule.mi(), 0.06);
}

// offsets: a = (A_prev / 100) A, then the original mapping (115/230, 110/230, hind x 230/270).
TEST(Dasgupta2015Rule, SearchesWithThePreviousStepsValueAsScale) {
  Dasgupta2015Rule rule = FastRule();
  LegReflexState s;
  s.search = 50.0;
  rule.StartSwing(kR2, s);  // A_prev = 50
  rule.StartSwing(kR0, s);
  s.search = 0.8;  // a = 0.5 x 0.8 = 0.4
  neural::LegAdaptation out;
  rule.Search(kR0, s, out);
  rule.Search(kR2, s, out);
  rule.Search(kL0, s, out);  // no previous step: 0
  EXPECT_NEAR(out.ctr_offset_deg[kR0], 0.2, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kR0], 0.19130434782608696, kEps);  // 0.4 x 11 / 23
  EXPECT_NEAR(out.ctr_offset_deg[kR2], 0.17037037037037037, kEps);  // 0.2 x 23 / 27
  EXPECT_EQ(out.ctr_offset_deg[kL0], 0.0);
  // and the original elevator on E
  s.elevate = 0.8;
  rule.Elevate(kR0, s, out);
  EXPECT_TRUE(out.elevator[kR0]);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 0.0);
}

}  // namespace
}  // namespace sarnwalk::control
