// The terrain-state estimator: its three signals against their closed forms, the evidence with
// its confirmation time, the hold times and the priority of the situations, tick for tick.
#include "sarnwalk/control/terrain_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/params.h"

namespace sarnwalk::control {
namespace {

constexpr double kDt = 0.05;

// every leg's prediction and contact as given; the range sensors at `range`.
ReflexInput Input(double rf, double fc, double range = 0.0) {
  ReflexInput in;
  in.rf.fill(rf);
  in.fc.fill(fc);
  in.front_range = {range, 0.0};
  return in;
}

TEST(TerrainEstimator, TheRangeEnvelopeHoldsAPeakAndDecaysWithItsTimeConstant) {
  TerrainParams p;
  p.range_tau = 1.5;
  TerrainEstimator est(p, kDt);
  ReflexInput in = Input(0, 0);
  in.front_range = {0.2, 0.8};  // the larger of the two sensors
  est.Step(in);
  EXPECT_DOUBLE_EQ(est.range_envelope(), 0.8);
  in.front_range = {0.0, 0.0};
  for (int k = 1; k <= 40; ++k) {
    est.Step(in);
    EXPECT_NEAR(est.range_envelope(), 0.8 * std::exp(-k * kDt / 1.5), 1e-12) << k;
  }
  in.front_range = {0.5, 0.0};  // above the decayed peak: taken as it is
  est.Step(in);
  EXPECT_DOUBLE_EQ(est.range_envelope(), 0.5);
}

TEST(TerrainEstimator, TheErrorLevelAndTheFrontLossAreLowPassesOfTheirMeans) {
  TerrainParams p;
  p.error_tau = 2.0;
  p.loss_tau = 0.5;
  TerrainEstimator est(p, kDt);
  const double a_e = std::exp(-kDt / 2.0), a_l = std::exp(-kDt / 0.5);
  // the front legs: RF 1, FC 0.4 (Delta = 0.6); the others predict right: e's input 0.2, l's 0.6
  ReflexInput in = Input(0.0, 0.0);
  in.rf[kR0] = in.rf[kL0] = 1.0;
  in.fc[kR0] = in.fc[kL0] = 0.4;
  for (int k = 1; k <= 30; ++k) {
    est.Step(in);
    EXPECT_NEAR(est.error_level(), 0.2 * (1 - std::pow(a_e, k)), 1e-12) << k;
    EXPECT_NEAR(est.front_loss(), 0.6 * (1 - std::pow(a_l, k)), 1e-12) << k;
  }
  double loss = est.front_loss(), error = est.error_level();
  // contact felt where none was expected (Delta = -0.6): an error, not a loss
  in.rf[kR0] = in.rf[kL0] = 0.4;
  in.fc[kR0] = in.fc[kL0] = 1.0;
  est.Step(in);
  EXPECT_NEAR(est.front_loss(), a_l * loss, 1e-12);
  EXPECT_NEAR(est.error_level(), a_e * error + (1 - a_e) * 0.2, 1e-12);
  // the other legs' errors count against the loss: a hind leg losing ground (Delta = 1) lowers it
  est.Reset();
  in = Input(0, 0);
  in.rf[kR2] = 1.0;
  est.Step(in);
  EXPECT_NEAR(est.front_loss(), -(1 - a_l) / 4.0, 1e-12);
  EXPECT_NEAR(est.error_level(), (1 - a_e) / 6.0, 1e-12);
}

TEST(TerrainEstimator, EvidenceCountsAfterTheConfirmationTimeAndTheStateIsHeldAfterIt) {
  TerrainParams p;
  p.step_on = 0.5;
  p.range_tau = 1e-6;  // the envelope is the reading itself
  p.confirm = 0.2;     // 4 ticks
  p.hold_step = 1.0;   // 20 ticks
  TerrainEstimator est(p, kDt);
  const ReflexInput near = Input(0, 0, 0.9), none = Input(0, 0, 0.0);
  // a spike of 3 ticks does not count
  for (int k = 0; k < 3; ++k) EXPECT_EQ(est.Step(near), Terrain::kFlat) << k;
  EXPECT_EQ(est.Step(none), Terrain::kFlat);
  // 4 ticks in a row do, from the 4th on
  for (int k = 0; k < 3; ++k) EXPECT_EQ(est.Step(near), Terrain::kFlat) << k;
  EXPECT_EQ(est.Step(near), Terrain::kStep);
  EXPECT_TRUE(est.evidence(Terrain::kStep));
  // held for 20 ticks after the last tick the evidence counted, flat from the 21st
  for (int k = 1; k <= 20; ++k) {
    EXPECT_EQ(est.Step(none), Terrain::kStep) << k;
    EXPECT_FALSE(est.evidence(Terrain::kStep));
  }
  EXPECT_EQ(est.Step(none), Terrain::kFlat);
  est.Reset();
  EXPECT_EQ(est.state(), Terrain::kFlat);
  EXPECT_EQ(est.range_envelope(), 0.0);
}

TEST(TerrainEstimator, AStepAheadComesBeforeAGapAndAGapBeforeRoughGround) {
  TerrainParams p;
  p.range_tau = p.error_tau = p.loss_tau = 1e-6;  // the signals are the readings themselves
  p.step_on = 0.5;
  p.gap_on = 0.5;
  p.rough_on = 0.2;
  p.confirm = 0.0;
  p.hold_step = p.hold_gap = p.hold_rough = 0.0;
  TerrainEstimator est(p, kDt);
  ReflexInput rough = Input(0.3, 0.0);  // e = 0.3, l = 0.3 - 0.3 = 0
  ReflexInput gap = rough;              // the front legs lose ground: l = 1 - 0.3, e = 0.53
  gap.rf[kR0] = gap.rf[kL0] = 1.0;
  ReflexInput face = gap;  // and a face ahead
  face.front_range = {0.9, 0.0};
  EXPECT_EQ(est.Step(rough), Terrain::kRough);
  EXPECT_EQ(est.Step(gap), Terrain::kGap);
  EXPECT_EQ(est.Step(face), Terrain::kStep);
  EXPECT_EQ(est.Step(Input(0.1, 0.0, 0.0)), Terrain::kFlat);  // nothing left
  ReflexInput pitched = Input(0.0, 0.0, 0.0);
  pitched.pitch = 0.2;
  EXPECT_EQ(est.Step(pitched), Terrain::kStep);  // pitched nose-up: climbing
  EXPECT_TRUE(!est.evidence(Terrain::kFlat));
}

TEST(TerrainEstimator, AValueOutOfRangeIsNamedWithItsRange) {
  TerrainParams p;
  p.step_on = 1.5;
  try {
    Validate(p, "terrain");
    FAIL() << "no error for step_on 1.5";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("step_on"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sarnwalk::control
