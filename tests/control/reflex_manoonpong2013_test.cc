// The manoonpong2013 rule unit and the original controller's mapping and elevator, against
// hand-computed values.
#include "sarnwalk/control/reflex_manoonpong2013.h"

#include <gtest/gtest.h>

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;

// from a settled contact (f = -1), a = 0.2:
//   RF 1,   FC 0:   f = 0.2 - 0.8        = -0.6,    e = 2 - 1.6    =  0.4,    S = 0.4,    E = 0
//   RF 1,   FC 0:   f = 0.2 - 0.48       = -0.28,   e = 2 - 1.28   =  0.72,   S = 1.12,   E = 0
//   RF 0,   FC 1:   f = -0.2 - 0.224     = -0.424,  e = 0 - 1.424  = -1.424,  S = 2.544,  E = 1.424
//   RF 0.5, FC 0.5: f = 0 - 0.3392       = -0.3392, e = 1 - 1.3392 = -0.3392, S = 2.8832, E
//   = 1.7632
TEST(Manoonpong2013Rule, AccumulatesTheLowPassedFootSignalsError) {
  Manoonpong2013Rule rule{Manoonpong2013Params{}, {30.0, 40.0}};
  LegReflexState s;
  const double rf[] = {1.0, 1.0, 0.0, 0.5}, fc[] = {0.0, 0.0, 1.0, 0.5};
  const double f[] = {-0.6, -0.28, -0.424, -0.3392};
  const double search[] = {0.4, 1.12, 2.544, 2.8832}, elevate[] = {0.0, 0.0, 1.424, 1.7632};
  for (int t = 0; t < 4; ++t) {
    rule.Accumulate(kL1, rf[t], fc[t], s);
    EXPECT_NEAR(rule.leg(kL1).foot_signal, f[t], kEps) << t;
    EXPECT_NEAR(s.search, search[t], 1e-12) << t;
    EXPECT_NEAR(s.elevate, elevate[t], 1e-12) << t;
  }
  EXPECT_EQ(rule.leg(kL0).foot_signal, -1.0);  // the other legs keep their own filter
  // in swing S stays; from f = -0.3392 with RF 0, FC 1: f = -0.2 - 0.27136 = -0.47136,
  // e = -1.47136, E = 3.23456
  s.swing = true;
  rule.Accumulate(kL1, 0.0, 1.0, s);
  EXPECT_NEAR(s.search, 2.8832, 1e-12);
  EXPECT_NEAR(s.elevate, 3.23456, 1e-12);
}

// CTr = min(S 115/230, 30), FTi = min(S 110/230, 40), hind x 230/270; S = 2.8832.
TEST(Manoonpong2013Rule, SearchesWithTheOriginalMapping) {
  const Manoonpong2013Rule rule{Manoonpong2013Params{}, {30.0, 40.0}};
  LegReflexState s;
  s.search = 2.8832;
  neural::LegAdaptation out;
  rule.Search(kR0, s, out);
  rule.Search(kR2, s, out);
  EXPECT_NEAR(out.ctr_offset_deg[kR0], 1.4416, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kR0], 1.3789217391304347, kEps);  // 2.8832 x 11 / 23
  EXPECT_NEAR(out.ctr_offset_deg[kR2], 1.2280296296296296, kEps);  // 1.4416 x 23 / 27
  s.search = 100.0;  // capped by the limits it was given
  const Manoonpong2013Rule tight{Manoonpong2013Params{}, {10.0, 12.0}};
  tight.Search(kL0, s, out);
  EXPECT_EQ(out.ctr_offset_deg[kL0], 10.0);
  EXPECT_EQ(out.fti_offset_deg[kL0], 12.0);
}

// an_search_threshold (own addition): a = max(S - theta, 0); CTr = a 115/230, FTi = a 110/230.
TEST(Manoonpong2013Rule, SearchesOnlyAboveItsThreshold) {
  Manoonpong2013Params p;
  p.an_search_threshold = 2.0;
  const Manoonpong2013Rule rule{p, {30.0, 40.0}};
  LegReflexState s;
  neural::LegAdaptation out;
  s.search = 1.5;  // below: nothing
  rule.Search(kR0, s, out);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 0.0);
  s.search = 2.8832;  // 0.8832 above
  rule.Search(kR0, s, out);
  EXPECT_NEAR(out.ctr_offset_deg[kR0], 0.4416, kEps);
  EXPECT_NEAR(out.fti_offset_deg[kR0], 0.8832 * 11.0 / 23.0, kEps);
}

// the original elevator: while E > 0.7 the leg's commands are 1 / 0.8, its offsets 0.
TEST(Manoonpong2013Rule, TheOriginalElevatorActsAboveItsThresholdInEitherPhase) {
  const Manoonpong2013Rule rule{Manoonpong2013Params{}, {30.0, 40.0}};
  LegReflexState s;
  neural::LegAdaptation out;
  out.ctr_offset_deg[kR1] = out.fti_offset_deg[kR1] = 5.0;  // a searching offset of this tick
  out.elevator_ctr_cmd = out.elevator_fti_cmd = 0.0;
  s.elevate = 0.71;  // stance
  rule.Elevate(kR1, s, out);
  EXPECT_TRUE(s.elevating);
  EXPECT_TRUE(out.elevator[kR1]);
  EXPECT_EQ(out.ctr_offset_deg[kR1], 0.0);
  EXPECT_EQ(out.fti_offset_deg[kR1], 0.0);
  EXPECT_EQ(out.elevator_ctr_cmd, 1.0);
  EXPECT_EQ(out.elevator_fti_cmd, 0.8);
  s.elevate = 0.7;  // not above
  rule.Elevate(kR2, s, out);
  EXPECT_FALSE(s.elevating);
  EXPECT_FALSE(out.elevator[kR2]);
}

}  // namespace
}  // namespace sarnwalk::control
