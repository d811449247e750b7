// Climbing on its own, against hand-computed values: the backbone and the legs' additions.
#include "sarnwalk/control/climbing.h"

#include <gtest/gtest.h>

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;

// lp = 0.9: range max(0.2, 0.5): n0 = 0.05, tilt min(1.5 x 0.05, 0.5) = 0.075. Then no range and
// both front feet off the ground: n0 = 0.045 < 0.1, n1 = 1, n4 = -0.1, tilt 0.0675 - 0.04.
TEST(Climbing, TheBackboneFollowsTheRangeAndTheFrontFeet) {
  const ClimbParams p;
  ClimbState s;
  ReflexInput in;
  in.fc.fill(1.0);
  in.front_range = {0.2, 0.5};
  EXPECT_NEAR(StepClimbing(p, in, s), 0.075, kEps);
  EXPECT_NEAR(s.n0, 0.05, kEps);
  EXPECT_EQ(s.n4, 0.0);
  in.front_range = {0.0, 0.0};
  in.fc[kR0] = 0.4;
  in.fc[kL0] = 0.0;
  EXPECT_NEAR(StepClimbing(p, in, s), 0.0675 - 0.04, kEps);
  EXPECT_NEAR(s.n4, -0.1, kEps);
  in.fc[kL0] = 0.5;  // one front foot down: n1 = 0, n4 = -0.09
  StepClimbing(p, in, s);
  EXPECT_NEAR(s.n4, -0.09, kEps);
  in.front_range = {1.0, 1.0};
  for (int t = 0; t < 100; ++t) StepClimbing(p, in, s);
  const double tilt = StepClimbing(p, in, s);
  EXPECT_NEAR(tilt, 0.5 + 0.4 * s.n4, kEps);  // capped at up_max
}

TEST(Climbing, StanceLiftOnMiddleAndHindLegsSwingReachOnAll) {
  ClimbLegParams p;
  p.elevate_tc_middle = 0.5;
  LegReflexState s;
  neural::LegAdaptation out;
  out.ctr_offset_deg.fill(1.0);
  for (int i = 0; i < kNumLegs; ++i) AddStanceLift(p, static_cast<Leg>(i), s, out);
  for (int i = 0; i < kNumLegs; ++i) AddSwingReach(p, static_cast<Leg>(i), s, out);
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_EQ(out.ctr_offset_deg[i], 1.0);  // not elevating: nothing
    EXPECT_EQ(out.tc_offset_deg[i], 0.0);
  }
  s.elevating = true;
  for (int i = 0; i < kNumLegs; ++i) AddStanceLift(p, static_cast<Leg>(i), s, out);
  for (int i = 0; i < kNumLegs; ++i) AddSwingReach(p, static_cast<Leg>(i), s, out);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 1.0);
  EXPECT_EQ(out.ctr_offset_deg[kL1], 26.0);
  EXPECT_EQ(out.ctr_offset_deg[kR2], 26.0);
  EXPECT_EQ(out.tc_offset_deg[kL0], 40.0);
  EXPECT_EQ(out.tc_offset_deg[kR1], 20.0);
  EXPECT_EQ(out.tc_offset_deg[kL2], 40.0);
}

// level_gain 200 deg/rad from 0.05 rad, capped at 45 deg, FTi 1.3 per degree, middle legs x 0.5:
// at a pitch of 0.15 rad L = 200 x 0.10 = 20 deg (hind CTr + 20, FTi + 26; middle + 10, + 13); at
// 0.5 rad L = min(90, 45) = 45; nose down or level: nothing.
TEST(Climbing, LevelingPushesTheRearLegsByThePitch) {
  ClimbLegParams p;
  p.level_gain = 200.0;
  p.level_pitch = 0.05;
  p.level_max = 45.0;
  p.level_fti = 1.3;
  p.level_middle = 0.5;
  EXPECT_NEAR(LevelingPush(p, 0.15), 20.0, 1e-9);
  EXPECT_EQ(LevelingPush(p, 0.5), 45.0);
  EXPECT_EQ(LevelingPush(p, 0.05), 0.0);
  EXPECT_EQ(LevelingPush(p, -0.3), 0.0);
  neural::LegAdaptation out;
  out.ctr_offset_deg.fill(1.0);
  for (int i = 0; i < kNumLegs; ++i) AddLeveling(p, static_cast<Leg>(i), 0.15, out);
  EXPECT_EQ(out.ctr_offset_deg[kR0], 1.0);  // the front legs: nothing
  EXPECT_EQ(out.fti_offset_deg[kL0], 0.0);
  EXPECT_NEAR(out.ctr_offset_deg[kR1], 11.0, 1e-9);
  EXPECT_NEAR(out.fti_offset_deg[kL1], 13.0, 1e-9);
  EXPECT_NEAR(out.ctr_offset_deg[kL2], 21.0, 1e-9);
  EXPECT_NEAR(out.fti_offset_deg[kR2], 26.0, 1e-9);
}

}  // namespace
}  // namespace sarnwalk::control
