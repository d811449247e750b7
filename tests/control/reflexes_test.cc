#include "sarnwalk/control/reflexes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <variant>

#include "control/reflex_harness.h"
#include "sarnwalk/common/error.h"

namespace sarnwalk::control {
namespace {

constexpr double kEps = 1e-12;

TEST(Reflexes, SearchingAccumulatesPositiveErrorInStanceAndResetsAtSwing) {
  Harness h;
  // R0 and R2 expect contact (RF 0.9) but feel none: Delta 0.9, 0.4 above the dead band 0.5
  Legs rf = All(0.9), fc = All(0.9);
  fc[kR0] = fc[kR2] = 0.0;
  for (int t = 0; t < 5; ++t) h.Tick(rf, fc, All(-1.0));
  EXPECT_NEAR(h.leg(kR0).search, 5 * 0.4, kEps);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);  // S = 2 is not above theta_s = 2 yet
  for (int t = 5; t < 10; ++t) h.Tick(rf, fc, All(-1.0));
  EXPECT_NEAR(h.leg(kR0).search, 10 * 0.4, kEps);
  EXPECT_NEAR(h.out.ctr_offset_deg[kR0], 4.0 - 2.0, kEps);  // 1 deg per unit above theta_s
  EXPECT_NEAR(h.out.fti_offset_deg[kR0], 4.0 - 2.0, kEps);
  EXPECT_NEAR(h.out.ctr_offset_deg[kR2], 0.7 * 2.0, kEps);  // a hind leg gets hind_gain of it
  EXPECT_EQ(h.out.ctr_offset_deg[kR1], 0.0);                // the others feel what they expect
  // a smaller error inside the dead band does not accumulate
  fc[kR0] = 0.45;
  h.Tick(rf, fc, All(-1.0));
  EXPECT_NEAR(h.leg(kR0).search, 10 * 0.4, kEps);
  fc[kR0] = 0.0;
  h.Tick(rf, fc, All(-1.0));
  // swing start: S back to 0, the stance's peak remembered
  Legs swing = All(-1.0);
  swing[kR0] = 0.5;
  h.Tick(rf, fc, swing);
  EXPECT_EQ(h.leg(kR0).search, 0.0);
  EXPECT_NEAR(h.leg(kR0).search_peak_prev, 11 * 0.4, kEps);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
}

TEST(Reflexes, SearchingOffsetsAreCapped) {
  Harness h;
  for (int t = 0; t < 200; ++t) h.Tick(All(1.0), All(0.0), All(-1.0));
  EXPECT_EQ(h.out.ctr_offset_deg[kL1], 30.0);
  EXPECT_EQ(h.out.fti_offset_deg[kL1], 40.0);
}

TEST(Reflexes, ElevationLiftsTheLegAfterAnEarlyContactInSwing) {
  Harness h;
  Legs swing = All(0.5);  // all legs lifted
  Legs rf = All(0.0), fc = All(0.0);
  fc[kL0] = 1.0;  // L0 hits something while it should be in the air: Delta = -1
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.leg(kL0).elevate, 0.5, kEps);  // |Delta| - d0
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.leg(kL0).elevate, 1.0, kEps);
  EXPECT_EQ(h.out.ctr_offset_deg[kL0], 0.0);  // not above the threshold 1 yet
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.leg(kL0).elevate, 1.5, kEps);
  EXPECT_EQ(h.out.ctr_offset_deg[kL0], -20.0);  // elevate_ctr
  EXPECT_EQ(h.out.fti_offset_deg[kL0], 60.0);   // elevate_fti
}

// listen_only: the same accumulators as a rule that acts, but no offset and no elevator.
TEST(Reflexes, ListenOnlyAccumulatesButActsOnNothing) {
  Harness acting, listening;
  listening.reflex.listen_only = true;
  Legs rf = All(0.9), fc = All(0.9);
  fc[kR0] = 0.0;
  for (int t = 0; t < 10; ++t) {
    acting.Tick(rf, fc, All(-1.0));
    listening.Tick(rf, fc, All(-1.0));
  }
  EXPECT_NEAR(acting.out.ctr_offset_deg[kR0], 2.0, kEps);  // S = 4, 2 above theta_s
  EXPECT_EQ(listening.leg(kR0).search, acting.leg(kR0).search);
  EXPECT_EQ(listening.out.ctr_offset_deg[kR0], 0.0);
  EXPECT_EQ(listening.out.fti_offset_deg[kR0], 0.0);
  EXPECT_EQ(listening.out.backbone, neural::kBackboneNormal);
}

TEST(Reflexes, NoActivityWhenThePredictionIsRight) {
  Harness h;
  for (int t = 0; t < 500; ++t) {
    const bool swing = t % 50 < 8;
    Legs ctr = All(swing ? 0.5 : -1.0), contact = All(swing ? 0.0 : 1.0);
    Legs rf = contact;
    for (double& v : rf) v += 0.45;  // errors below d0 = 0.5 stay inside the dead band
    h.Tick(rf, contact, ctr);
    for (int l = 0; l < kNumLegs; ++l) {
      ASSERT_EQ(h.out.ctr_offset_deg[l], 0.0);
      ASSERT_EQ(h.out.fti_offset_deg[l], 0.0);
    }
    ASSERT_NEAR(h.out.backbone, neural::kBackboneNormal, kEps);
  }
}

// the manoonpong2013 rule (reflex_manoonpong2013.h) through Reflexes, against the closed form of
// its low-passed foot signal: a foot that expects contact (RF = 1) and feels none from a settled
// stance (f = -1) has f_n = 1 - 2 0.8^n, e_n = f_n + 1, so S_n = 2n - 8 (1 - 0.8^n).
TEST(Reflexes, Manoonpong2013SearchingAccumulatesTheFilteredErrorWithoutDeadBand) {
  Harness h;
  h.rule = ReflexRule::kManoonpong2013;
  Legs rf = All(1.0), fc = All(1.0);
  fc[kR0] = fc[kL2] = 0.0;
  for (int n = 1; n <= 12; ++n) {
    h.Tick(rf, fc, All(-1.0));
    const double s = 2.0 * n - 8.0 * (1.0 - std::pow(0.8, n));
    ASSERT_NEAR(h.leg(kR0).search, s, 1e-9) << n;
    ASSERT_NEAR(h.out.ctr_offset_deg[kR0], std::min(s * 115.0 / 230.0, 30.0), 1e-9) << n;
    ASSERT_NEAR(h.out.fti_offset_deg[kR0], std::min(s * 110.0 / 230.0, 40.0), 1e-9) << n;
    // hind leg: the original's max_c_offset + 40
    ASSERT_NEAR(h.out.ctr_offset_deg[kL2], std::min(s * 115.0 / 270.0, 30.0 * 230.0 / 270.0), 1e-9);
    ASSERT_EQ(h.out.ctr_offset_deg[kR1], 0.0);  // feels what it expects: no error at all
  }
  // the first ticks are inside the other rule's dead band and threshold: this rule acts at once
  Harness d;
  for (int n = 0; n < 2; ++n) d.Tick(rf, fc, All(-1.0));
  EXPECT_EQ(d.out.ctr_offset_deg[kR0], 0.0);
  // swing resets S
  Legs swing = All(-1.0);
  swing[kR0] = 0.5;
  h.Tick(rf, fc, swing);
  EXPECT_EQ(h.leg(kR0).search, 0.0);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
}

// elevation: a swinging foot that expects no contact (RF = 0) from a settled swing (f = 1) and
// touches (FC = 1): f_n = 2 0.8^n - 1, e_n = f_n - 1 = 2 0.8^n - 2 < 0, E_n = sum |e_k|; E_1 = 0.4
// stays below 0.7, E_2 = 0.4 + 0.72 lifts the leg; a positive e clears E.
TEST(Reflexes, Manoonpong2013ElevationAccumulatesNegativeErrorAndClearsOnPositive) {
  Harness h;
  h.rule = ReflexRule::kManoonpong2013;
  Legs swing = All(0.5), rf = All(0.0), fc = All(0.0);
  // from contact (f = -1) the lag of the filter alone is negative error: f_n = 1 - 2 0.8^n,
  // e_n = -2 0.8^n, E_n = 8 (1 - 0.8^n) (the original's elevation fired after every lift-off)
  for (int n = 1; n <= 200; ++n) h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.own<Manoonpong2013Rule>(kL1).foot_signal, 1.0, 1e-12);
  EXPECT_NEAR(h.leg(kL1).elevate, 8.0, 1e-9);
  h.Tick(All(1.0), fc, swing);  // one tick of positive error clears E
  EXPECT_EQ(h.leg(kL1).elevate, 0.0);
  fc[kL1] = 1.0;
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.leg(kL1).elevate, 0.4, 1e-9);
  EXPECT_EQ(h.out.ctr_offset_deg[kL1], 0.0);
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.leg(kL1).elevate, 0.4 + 0.72, 1e-9);
  EXPECT_TRUE(h.out.elevator[kL1]);  // the original elevator: commands set, TC frozen
  EXPECT_FALSE(h.out.elevator[kL0]);
  EXPECT_EQ(h.out.elevator_ctr_cmd, 1.0);
  EXPECT_EQ(h.out.elevator_fti_cmd, 0.8);
  EXPECT_EQ(h.out.ctr_offset_deg[kL1], 0.0);
  // now the model expects contact (RF = 1) while the foot is down-ish: e = 2 - (1 - f) > 0
  rf[kL1] = 1.0;
  h.Tick(rf, fc, swing);
  EXPECT_EQ(h.leg(kL1).elevate, 0.0);
  EXPECT_FALSE(h.out.elevator[kL1]);
}

TEST(Reflexes, ParsesTheRuleNamesAndRejectsOthers) {
  EXPECT_EQ(ParseReflexRule("auto"), ReflexRule::kAuto);
  EXPECT_EQ(ParseReflexRule("dead-band"), ReflexRule::kDeadBand);
  EXPECT_EQ(ParseReflexRule("manoonpong2013"), ReflexRule::kManoonpong2013);
  EXPECT_EQ(ParseReflexRule("dasgupta2015"), ReflexRule::kDasgupta2015);
  try {
    ParseReflexRule("pid");
    FAIL() << "no error for an unknown rule";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown reflex rule 'pid'; valid: auto, dead-band, manoonpong2013, dasgupta2015");
  }
}

// the dasgupta2015 rule (reflex_dasgupta2015.h) through Reflexes: a foot that expects contact
// (RF = 1) and feels none from a settled stance (f = p = -1) has f_n = 1 - 2 0.8^n, p_n = -1,
// e_n = 2 - 2 0.8^n and the low-passed ebar_n = sum_k 0.05 0.95^(n-k) e_k = 2 (1 - 0.95^n) - (0.08
// / 0.15) (0.95^n - 0.8^n).
double Dasgupta2015ErrorOfALostFoot(int n) {
  return 2.0 * (1.0 - std::pow(0.95, n)) - 0.08 / 0.15 * (std::pow(0.95, n) - std::pow(0.8, n));
}

TEST(Reflexes, Dasgupta2015SearchingIsAPidOfTheLowPassedErrorAboveItsThreshold) {
  Harness h;
  h.rule = ReflexRule::kDasgupta2015;
  h.mi = 0.06;  // tetrapod
  const double kp = 10.0 + std::exp(0.66), kid = 0.5 + std::exp(0.66);
  Legs rf = All(1.0), fc = All(1.0);
  fc[kR0] = fc[kL2] = 0.0;
  double sum = 0;
  int first_active = 0;
  for (int n = 1; n <= 30; ++n) {
    h.Tick(rf, fc, All(-1.0));
    const double ebar = Dasgupta2015ErrorOfALostFoot(n);
    ASSERT_NEAR(h.own<Dasgupta2015Rule>(kR0).error_lp, ebar, 1e-12) << n;
    double a = 0;
    if (ebar > 0.45) {
      if (first_active == 0) first_active = n;
      sum += ebar;
      a = kp * ebar + kid * sum + kid * (ebar - Dasgupta2015ErrorOfALostFoot(n - 1));
    }
    ASSERT_NEAR(h.leg(kR0).search, a, 1e-9) << n;
    // the offsets scale with the previous stance's last value, 0 in the first stance
    ASSERT_EQ(h.out.ctr_offset_deg[kR0], 0.0) << n;
    ASSERT_EQ(h.leg(kR1).search, 0.0);  // feels what it expects: no error at all
  }
  EXPECT_EQ(first_active, 9);  // ebar_8 = 0.409, ebar_9 = 0.475
  const double last = h.leg(kR0).search;
  // a swing keeps that value and resets A and I; the next stance's offsets are
  // (A_prev / 100) A 115/230 deg (hind legs 115/270), capped like the other rules
  Legs swing = All(-1.0);
  swing[kR0] = swing[kL2] = 0.5;
  h.Tick(rf, fc, swing);
  EXPECT_EQ(h.leg(kR0).search, 0.0);
  EXPECT_EQ(h.own<Dasgupta2015Rule>(kR0).search_prev, last);
  EXPECT_EQ(h.own<Dasgupta2015Rule>(kR0).error_sum, 0.0);
  h.Tick(rf, fc, All(-1.0));
  const double a = h.leg(kR0).search;
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(h.out.ctr_offset_deg[kR0], std::min(last / 100.0 * a * 115.0 / 230.0, 30.0), 1e-9);
  EXPECT_NEAR(h.out.fti_offset_deg[kR0], std::min(last / 100.0 * a * 110.0 / 230.0, 40.0), 1e-9);
  const double l2_prev = h.own<Dasgupta2015Rule>(kL2).search_prev;
  EXPECT_NEAR(h.out.ctr_offset_deg[kL2],
              std::min(l2_prev / 100.0 * h.leg(kL2).search * 115.0 / 270.0, 30.0 * 230.0 / 270.0),
              1e-9);
  // the value is capped at rc_search_max
  Harness capped;
  capped.rule = ReflexRule::kDasgupta2015;
  capped.reflex.dasgupta2015.rc_search_max = 5.0;
  for (int n = 1; n <= 9; ++n) capped.Tick(rf, fc, All(-1.0));
  EXPECT_EQ(capped.leg(kR0).search, 5.0);  // A_9 = kp 0.475 + ... > 5
}

// elevation: in swing E += |ebar| while ebar < 0.35 (signed), else E = 0; E = 0 in stance. A
// swinging foot that expects no contact (RF = 0, p = 1) from a settled swing (f = 1) touches down:
// ebar_n = -(the lost foot's ebar_n) by symmetry; E_n = sum_k |ebar_k| passes 0.7 at n = 6 (0.82).
TEST(Reflexes, Dasgupta2015ElevationAccumulatesTheLowPassedErrorInSwing) {
  Harness h;
  h.rule = ReflexRule::kDasgupta2015;
  Legs swing = All(0.5), rf = All(0.0), fc = All(0.0);
  for (int n = 1; n <= 300; ++n) h.Tick(rf, fc, swing);  // f and p go to +1 together: no error
  EXPECT_NEAR(h.own<Dasgupta2015Rule>(kL1).foot_signal, 1.0, 1e-12);
  EXPECT_NEAR(h.own<Dasgupta2015Rule>(kL1).error_lp, 0.0, 1e-12);
  EXPECT_NEAR(h.leg(kL1).elevate, 0.0, 1e-12);
  fc[kL1] = 1.0;
  double e = h.leg(kL1).elevate;
  for (int n = 1; n <= 12; ++n) {
    h.Tick(rf, fc, swing);
    e += Dasgupta2015ErrorOfALostFoot(n);
    ASSERT_NEAR(h.own<Dasgupta2015Rule>(kL1).error_lp, -Dasgupta2015ErrorOfALostFoot(n), 1e-9) << n;
    ASSERT_NEAR(h.leg(kL1).elevate, e, 1e-9) << n;
    ASSERT_EQ(h.out.elevator[kL1], n >= 6) << n;
  }
  EXPECT_TRUE(h.out.elevator[kL1]);  // the original elevator, as manoonpong2013
  EXPECT_FALSE(h.out.elevator[kL0]);
  EXPECT_EQ(h.out.ctr_offset_deg[kL1], 0.0);
  // a low-passed error of 0.35 or more (contact expected, none felt) clears E
  rf[kL1] = 1.0;
  fc[kL1] = 0.0;
  while (h.own<Dasgupta2015Rule>(kL1).error_lp < 0.35) h.Tick(rf, fc, swing);
  EXPECT_EQ(h.leg(kL1).elevate, 0.0);
  EXPECT_FALSE(h.out.elevator[kL1]);
  // and so does a stance
  rf[kL1] = 0.0;
  fc[kL1] = 1.0;
  for (int n = 0; n < 20; ++n) h.Tick(rf, fc, swing);
  EXPECT_GT(h.leg(kL1).elevate, 0.7);
  h.Tick(rf, fc, All(-1.0));
  EXPECT_EQ(h.leg(kL1).elevate, 0.0);
  EXPECT_FALSE(h.out.elevator[kL1]);
}

TEST(Reflexes, GapCrossingTiltsUpThenTimesOut) {
  Harness h;
  h.mode = BackboneMode::kGap;
  // one stance with front feet over the gap (Delta 0.9 for 10 ticks: S_prev = 4 > threshold 3)
  Legs rf = All(0.9), fc = All(0.9);
  fc[kR0] = fc[kL0] = 0.0;
  for (int t = 0; t < 10; ++t) h.Tick(rf, fc, All(-1.0));
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal, kEps);  // nothing during the first stance
  Legs swing = All(-1.0);
  swing[kR0] = swing[kL0] = 0.5;
  h.Tick(rf, fc, swing);  // swing: the stance's peak becomes S_prev and drives the backbone
  const double g = 10 * 0.4;
  EXPECT_NEAR(h.state().gap.signal, g, 1e-9);
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal + 0.03 * g, 1e-9);
  EXPECT_NEAR(h.out.tc_offset_deg[kR0], g, 1e-9);
  EXPECT_NEAR(h.out.fti_offset_deg[kL0], 1.5 * g, 1e-9);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);  // searching is off in gap mode
  // keep the front legs in swing (S_prev stays) and follow the time-outs
  for (int k = 2; k <= 80; ++k) h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal + 0.03 * g, 1e-9);  // k = 80: still up
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal - 0.1, 1e-9);  // k = 81: down
  for (int k = 82; k <= 101; ++k) h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal, 1e-9);  // k = 101: back to normal
  for (int k = 102; k <= 201; ++k) h.Tick(rf, fc, swing);
  EXPECT_EQ(h.state().gap.counter, 0);  // k > 200: counter restarts
}

TEST(Reflexes, ClimbingTiltsUpAtAnObstacleAndDownAfterFrontFootLoss) {
  Harness h;
  h.mode = BackboneMode::kClimb;
  for (int t = 0; t < 100; ++t) h.Tick(All(1.0), All(1.0), All(-1.0), {0.8, 0.3});
  // n0 -> 0.8 (low-pass 0.9 for 100 ticks), tilt = min(1.5 n0, 0.5)
  EXPECT_NEAR(h.state().climb.n0, 0.8 * (1 - std::pow(0.9, 100)), 1e-9);
  EXPECT_NEAR(h.out.backbone, neural::kBackboneNormal + 0.5, 1e-9);
  // obstacle gone, front feet off the ground: the front tilts down
  Legs fc = All(1.0);
  fc[kR0] = fc[kL0] = 0.0;
  for (int t = 0; t < 200; ++t) h.Tick(All(1.0), fc, All(-1.0), {0, 0});
  EXPECT_LT(h.out.backbone, neural::kBackboneNormal - 0.3);
}

// a swing whose elevation error crossed the threshold only at its end lifts the whole next swing.
TEST(Reflexes, ElevationMemoryLiftsTheNextSwing) {
  Harness h;
  Legs rf{}, fc{};
  const Legs swing = All(0.5), stance = All(-1.0);
  // swing 1: the foot hits a face in its last two ticks (Delta = -1 -> E = 2 x 0.5 = 1.0, not > 1)
  h.Tick(rf, fc, swing);
  fc[kR0] = 1.0;
  h.Tick(rf, fc, swing);
  h.Tick(rf, fc, swing);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
  h.Tick(rf, fc, swing);  // E = 1.5 > 1: lifted from now on in this swing
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], -h.reflex.dead_band.elevate_ctr);
  h.Tick(rf, fc, stance);  // stance: no elevation
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
  fc[kR0] = 0.0;  // swing 2: no early contact at all, yet lifted from its first tick
  h.Tick(rf, fc, swing);
  EXPECT_NEAR(h.own<DeadBandRule>(kR0).elevate_prev, 1.5, kEps);
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], -h.reflex.dead_band.elevate_ctr);
  EXPECT_EQ(h.out.fti_offset_deg[kR0], h.reflex.dead_band.elevate_fti);
  EXPECT_EQ(h.out.ctr_offset_deg[kR1], 0.0);  // the other legs did not hit anything
  h.Tick(rf, fc, stance);
  h.Tick(rf, fc, swing);  // swing 3: the previous swing was clean, no lift
  EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
  // switched off, the memory does nothing
  Harness off;
  off.reflex.dead_band.elevate_memory = false;
  fc[kR0] = 1.0;
  for (int t = 0; t < 4; ++t) off.Tick(rf, fc, swing);
  fc[kR0] = 0.0;
  off.Tick(rf, fc, stance);
  off.Tick(rf, fc, swing);
  EXPECT_EQ(off.out.ctr_offset_deg[kR0], 0.0);
}

// own addition: in climb mode a middle or hind leg pushes down (+ elevate_stance_ctr) in the stance
// after an elevated swing; a front leg does not, and no other mode does it.
TEST(Reflexes, SwingReachAfterAnElevatedSwingInClimbMode) {
  for (BackboneMode mode : {BackboneMode::kClimb, BackboneMode::kNone}) {
    Harness h;
    h.mode = mode;
    h.reflex.climb_legs.elevate_tc_middle = 0.5;
    ASSERT_GT(h.reflex.climb_legs.elevate_tc, 0.0);  // on by default
    const Legs swing = All(0.5), stance = All(-1.0);
    Legs fc = All(0.0);
    fc[kR0] = fc[kL1] = fc[kR2] = 1.0;  // these feet hit something in swing: E = 0.5 per tick
    for (int t = 0; t < 2; ++t) h.Tick(All(0.0), fc, swing);
    for (const auto& o : h.out.tc_offset_deg) EXPECT_EQ(o, 0.0);  // E = 1 is not above theta_e
    h.Tick(All(0.0), fc, swing);
    const double reach = mode == BackboneMode::kClimb ? h.reflex.climb_legs.elevate_tc : 0.0;
    EXPECT_EQ(h.out.tc_offset_deg[kR0], reach);
    EXPECT_EQ(h.out.tc_offset_deg[kL1], 0.5 * reach);  // a middle leg: x elevate_tc_middle
    EXPECT_EQ(h.out.tc_offset_deg[kR2], reach);
    EXPECT_EQ(h.out.tc_offset_deg[kL0], 0.0);  // its swing met nothing
    h.Tick(All(1.0), All(1.0), stance);        // and in the stance after it
    EXPECT_EQ(h.out.tc_offset_deg[kR0], reach);
    EXPECT_EQ(h.out.tc_offset_deg[kL0], 0.0);
  }
}

TEST(Reflexes, StanceLiftAfterAnElevatedSwingInClimbMode) {
  for (BackboneMode mode : {BackboneMode::kClimb, BackboneMode::kNone}) {
    Harness h;
    h.mode = mode;
    const Legs swing = All(0.5), stance = All(-1.0);
    // every foot touches throughout the swing: E = 0.5 per tick
    for (int t = 0; t < 4; ++t) h.Tick(All(0.0), All(1.0), swing);
    EXPECT_EQ(h.out.ctr_offset_deg[kR1], -h.reflex.dead_band.elevate_ctr);
    h.Tick(All(1.0), All(1.0), stance);  // stance with the predicted contact: no searching
    const double lift = mode == BackboneMode::kClimb ? h.reflex.climb_legs.elevate_stance_ctr : 0.0;
    for (Leg leg : {kR1, kR2, kL1, kL2}) EXPECT_EQ(h.out.ctr_offset_deg[leg], lift);
    EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
    EXPECT_EQ(h.out.ctr_offset_deg[kL0], 0.0);
    EXPECT_EQ(h.out.fti_offset_deg[kR1], 0.0);
    // a clean swing (prediction = contact): lifted (memory), then the next stance is lifted again;
    // after a second clean swing the stance is normal
    h.Tick(All(0.0), All(0.0), swing);
    h.Tick(All(0.0), All(0.0), stance);
    h.Tick(All(0.0), All(0.0), swing);
    h.Tick(All(1.0), All(1.0), stance);
    EXPECT_EQ(h.out.ctr_offset_deg[kR1], 0.0);
  }
}

// own addition: in climb mode the middle and hind legs in stance push by the body pitch (climbing.h
// LevelingPush, checked there); not in swing, not in another mode, not when only listening.
TEST(Reflexes, LevelingInTheStanceOfTheRearLegsInClimbModeOnly) {
  for (BackboneMode mode : {BackboneMode::kClimb, BackboneMode::kNone, BackboneMode::kGap}) {
    for (bool listen : {false, true}) {
      Harness h;
      h.mode = mode;
      h.reflex.listen_only = listen;
      h.reflex.climb_legs.level_gain = 200.0;  // the obstacle and stairs courses' (off by default)
      h.pitch = 0.2;
      Legs ctr = All(-1.0);  // stance, except R2 in swing
      ctr[kR2] = 0.5;
      h.Tick(All(1.0), All(1.0), ctr);  // prediction = contact: no searching, no elevation
      const auto& p = h.reflex.climb_legs;
      const double push = mode == BackboneMode::kClimb && !listen ? LevelingPush(p, 0.2) : 0.0;
      ASSERT_GT(LevelingPush(p, 0.2), 0.0);
      EXPECT_EQ(h.out.ctr_offset_deg[kR0], 0.0);
      EXPECT_EQ(h.out.ctr_offset_deg[kL2], push);
      EXPECT_EQ(h.out.fti_offset_deg[kL2], p.level_fti * push);
      EXPECT_EQ(h.out.ctr_offset_deg[kR1], p.level_middle * push);
      EXPECT_EQ(h.out.ctr_offset_deg[kR2], 0.0);  // in swing
    }
  }
}

TEST(Reflexes, AutoIsTheForwardModelsOwnRuleAndNoModelsTheDeadBandRule) {
  ReflexParams p;
  EXPECT_EQ(ResolveReflexRule(p, "sarn"), ReflexRule::kDeadBand);
  EXPECT_EQ(ResolveReflexRule(p, "adaptive-neuron"), ReflexRule::kManoonpong2013);
  EXPECT_EQ(ResolveReflexRule(p, ""), ReflexRule::kDeadBand);
  p.rule_sarn = "dasgupta2015";
  EXPECT_EQ(ResolveReflexRule(p, "sarn"), ReflexRule::kDasgupta2015);
  p.rule = "manoonpong2013";
  EXPECT_EQ(ResolveReflexRule(p, "sarn"), ReflexRule::kManoonpong2013);
  EXPECT_EQ(ResolveReflexRule(p, "adaptive-neuron"), ReflexRule::kManoonpong2013);
  EXPECT_EQ(ResolveReflexRule(p, ""), ReflexRule::kDeadBand);
  p.rule = "pid";
  EXPECT_THROW(ResolveReflexRule(p, ""), UserError);
  EXPECT_THROW(MakeReflexRule(ReflexRule::kAuto, ReflexParams{}, 0.06), std::invalid_argument);
}

// per leg a 40-tick step (12 ticks of swing) with the phase shifted by 7 ticks from leg to leg; a
// model that predicts the contact of a plain step, and feet that lose the ground in every third
// stance and hit something late in every third swing.
ReflexInput VaryingInput(int t) {
  ReflexInput in;
  for (int i = 0; i < kNumLegs; ++i) {
    const int k = (t + 7 * i) % 40, step = (t + 7 * i) / 40;
    const bool swing = k < 12;
    in.ctr_premotor[i] = swing ? 0.5 : -1.0;
    in.rf[i] = swing ? 0.05 : 0.95;
    in.fc[i] = swing ? (step % 3 == 2 && k > 6 ? 1.0 : 0.0) : (step % 3 == 1 ? 0.1 : 0.9);
  }
  in.front_range = {(t % 60) / 60.0, (t % 45) / 90.0};
  return in;
}

void ExpectSameAdaptation(const neural::LegAdaptation& a, const neural::LegAdaptation& b) {
  ASSERT_EQ(a.tc_offset_deg, b.tc_offset_deg);
  ASSERT_EQ(a.ctr_offset_deg, b.ctr_offset_deg);
  ASSERT_EQ(a.fti_offset_deg, b.fti_offset_deg);
  ASSERT_EQ(a.backbone, b.backbone);
  ASSERT_EQ(a.elevator, b.elevator);
  ASSERT_EQ(a.elevator_ctr_cmd, b.elevator_ctr_cmd);
  ASSERT_EQ(a.elevator_fti_cmd, b.elevator_fti_cmd);
}

// the rule MakeReflexRule selects from `p`, run through Reflexes, against `direct` run through
// StepReflexes; returns the number of ticks with a searching offset at its cap.
template <class Rule>
int ExpectSelectedIsDirect(const ReflexSetup& setup, ReflexRule rule, Rule direct,
                           const ReflexParams& p, double mi) {
  Reflexes selected(setup, MakeReflexRule(rule, p, mi));
  EXPECT_TRUE(std::holds_alternative<Rule>(selected.rule()));
  ReflexState state;
  int capped = 0;
  for (int t = 0; t < 800; ++t) {
    neural::LegAdaptation a, b;
    const ReflexInput in = VaryingInput(t);
    selected.Step(in, a);
    StepReflexes(setup, in, direct, state, b);
    ExpectSameAdaptation(a, b);
    for (int i = 0; i < kNumLegs; ++i) {
      const auto& x = selected.state().legs[i];
      const auto& y = state.legs[i];
      EXPECT_EQ(x.search, y.search);
      EXPECT_EQ(x.elevate, y.elevate);
      EXPECT_EQ(x.search_peak_prev, y.search_peak_prev);
      EXPECT_EQ(x.elevating, y.elevating);
      capped += a.ctr_offset_deg[i] == p.dead_band.search_ctr_max;
    }
    EXPECT_EQ(selected.state().backbone_offset, state.backbone_offset);
  }
  return capped;
}

TEST(Reflexes, TheSelectedRuleIsTheRuleUnitUsedDirectly) {
  ReflexParams p;  // other values than the defaults, so that a parameter lost on the way shows
  p.dead_band.d0 = 0.3;
  p.dead_band.search_threshold = 0.5;
  p.dead_band.search_ctr_max = 1.5;
  p.manoonpong2013.an_ctr_gain = 0.9;
  p.manoonpong2013.an_foot_filter = 0.3;
  p.manoonpong2013.an_elevate_threshold = 1.5;
  p.dasgupta2015.rc_search_threshold = 0.2;
  p.dasgupta2015.rc_prev_scale = 1.0;
  p.climb_legs.elevate_tc = 30.0;
  const double mi = 0.18;
  const SearchLimits limits{p.dead_band.search_ctr_max, p.dead_band.search_fti_max};
  for (BackboneMode mode : {BackboneMode::kNone, BackboneMode::kGap, BackboneMode::kClimb}) {
    const ReflexSetup setup{mode, p.climb_legs, GapParams{}, ClimbParams{}};
    const bool legs_act = mode != BackboneMode::kGap;
    EXPECT_EQ(
        ExpectSelectedIsDirect(setup, ReflexRule::kDeadBand, DeadBandRule(p.dead_band), p, mi) > 0,
        legs_act);
    EXPECT_EQ(ExpectSelectedIsDirect(setup, ReflexRule::kManoonpong2013,
                                     Manoonpong2013Rule(p.manoonpong2013, limits), p, mi) > 0,
              legs_act);
    EXPECT_EQ(ExpectSelectedIsDirect(setup, ReflexRule::kDasgupta2015,
                                     Dasgupta2015Rule(p.dasgupta2015, p.manoonpong2013, limits, mi),
                                     p, mi) > 0,
              legs_act);
  }
}

}  // namespace
}  // namespace sarnwalk::control

namespace sarnwalk::control {
namespace {

// a gait switch (the autonomous controller): the dasgupta2015 rule with its MI set afterwards
// searches exactly as one made with that MI.
TEST(Reflexes, ASwitchedMiGivesTheDasgupta2015RuleTheGainsOfTheNewGait) {
  const ReflexParams p;
  const SearchLimits limits = p.dead_band.limits();
  Reflexes made(ReflexSetup{}, Dasgupta2015Rule(p.dasgupta2015, p.manoonpong2013, limits, 0.09));
  Reflexes switched(ReflexSetup{},
                    Dasgupta2015Rule(p.dasgupta2015, p.manoonpong2013, limits, 0.02));
  switched.SetMi(0.09);
  EXPECT_EQ(std::get<Dasgupta2015Rule>(switched.rule()).mi(), 0.09);
  neural::LegAdaptation a, b;
  for (int k = 0; k < 60; ++k) {  // stance, the prediction says contact, none felt
    const ReflexInput in{All(1.0), All(0.0), All(-1.0), {0, 0}};
    made.Step(in, a);
    switched.Step(in, b);
    ASSERT_EQ(made.state().legs[kR0].search, switched.state().legs[kR0].search) << k;
  }
  EXPECT_GT(made.state().legs[kR0].search, 0.0);
}

// a backbone-mode switch starts the new mode's unit from rest and keeps the legs' accumulators.
TEST(Reflexes, AModeSwitchRestartsTheBackboneUnitsAndKeepsTheAccumulators) {
  const ReflexParams p;
  Reflexes r(ReflexSetup{.mode = BackboneMode::kClimb}, DeadBandRule(p.dead_band));
  neural::LegAdaptation out;
  for (int k = 0; k < 30; ++k) r.Step({All(1.0), All(0.0), All(-1.0), {0.8, 0.8}}, out);
  ASSERT_GT(r.state().climb.n0, 0.0);
  const double search = r.state().legs[kL1].search;
  ASSERT_GT(search, 0.0);
  r.SetMode(BackboneMode::kClimb);  // the same mode: nothing changes
  EXPECT_GT(r.state().climb.n0, 0.0);
  r.SetMode(BackboneMode::kGap);
  EXPECT_EQ(r.setup().mode, BackboneMode::kGap);
  EXPECT_EQ(r.state().climb.n0, 0.0);
  EXPECT_EQ(r.state().climb.n4, 0.0);
  EXPECT_EQ(r.state().gap.counter, 0);
  EXPECT_EQ(r.state().legs[kL1].search, search);
}

}  // namespace
}  // namespace sarnwalk::control
