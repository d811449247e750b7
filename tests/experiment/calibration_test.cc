// The calibration protocol: the step peaks of a listening walk's series, the thresholds at a
// quantile of them, and the checks of its input (experiment/calibration.h).
#include "sarnwalk/experiment/calibration.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/experiment/model_cache.h"
#include "support/robot.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

// a series of the six legs' swing, search, elevate (and rule_error_lp) columns, every leg in
// stance with zeros except R0, which gets `swing`, `search`, `elevate`, `error` tick by tick.
io::Table Series(const std::vector<double>& swing, const std::vector<double>& search,
                 const std::vector<double>& elevate, const std::vector<double>& error) {
  io::Table t;
  t.columns = {"time_s"};
  for (const char* name : {"swing_", "search_", "elevate_", "rule_error_lp_"}) {
    for (const auto leg : kLegNames) t.columns.push_back(name + std::string(leg));
  }
  for (std::size_t i = 0; i < swing.size(); ++i) {
    std::vector<double> row(t.columns.size(), 0.0);
    row[0] = 0.1 * static_cast<double>(i);
    row[1] = swing[i];  // swing_R0
    row[1 + kNumLegs] = search[i];
    row[1 + 2 * kNumLegs] = elevate[i];
    row[1 + 3 * kNumLegs] = error[i];
    t.rows.push_back(row);
  }
  return t;
}

// R0: a partial step, then swing onsets at ticks 2, 7 and 11: two complete steps, 2..6 and
// 7..10, their stances 4..6 and 9..10.
//   tick    0  1  2  3  4  5  6  7  8  9  10 11
//   swing   0  0  1  1  0  0  0  1  1  0  0  1
//   search  9  9  0  0  1  3  2  0  0  5  4  0    stance peaks 3, 5 (ticks 0-1: no onset before)
//   elevate 7  7  1  4  0  0  0  2  6  0  0  8    step peaks 4, 6
//   ebar    0  0  9  9 -.2 .1 .3  9  9 -.7 .2 0   stance peaks of |ebar| 0.3, 0.7
TEST(Calibration, PeaksOfCompleteStancesAndSteps) {
  const io::Table t = Series(
      {0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 1}, {9, 9, 0, 0, 1, 3, 2, 0, 0, 5, 4, 0},
      {7, 7, 1, 4, 0, 0, 0, 2, 6, 0, 0, 8}, {0, 0, 9, 9, -0.2, 0.1, 0.3, 9, 9, -0.7, 0.2, 0});
  const StepPeaks p = PeaksFromSeries(t, 0.0);
  EXPECT_EQ(p.search, (std::vector<double>{3, 5}));
  EXPECT_EQ(p.elevate, (std::vector<double>{4, 6}));
  EXPECT_EQ(p.error, (std::vector<double>{0.3, 0.7}));
  // leaving out the first 0.25 s (ticks 0-2): the onset at tick 2 is no onset any more
  const StepPeaks late = PeaksFromSeries(t, 0.25);
  EXPECT_EQ(late.search, (std::vector<double>{5}));
  EXPECT_EQ(late.elevate, (std::vector<double>{6}));
}

TEST(Calibration, SeriesWithoutTheNeededColumnsIsAnError) {
  io::Table t;
  t.columns = {"time_s"};
  EXPECT_THROW(PeaksFromSeries(t, 0.0), std::logic_error);
}

// Q_q by linear interpolation: search peaks 1..5 at q = 0.5 -> 3, at 0.9 -> 4.6; elevate {0, 10}
// at 0.5 -> 5.
TEST(Calibration, ThresholdsAreQuantilesOfThePeaksOfTheirRule) {
  StepPeaks p;
  p.search = {5, 1, 4, 2, 3};
  p.elevate = {0, 10};
  p.error = {0.2, 0.4};
  const TrialParams params;
  auto t = ThresholdsFromPeaks("dead-band", p, 0.5, params);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].key, "reflex.search_threshold");
  EXPECT_DOUBLE_EQ(t[0].value, 3.0);
  EXPECT_EQ(t[0].fixed, params.reflex.dead_band.search_threshold);
  EXPECT_EQ(t[0].samples, 5);
  EXPECT_EQ(t[1].key, "reflex.elevate_threshold");
  EXPECT_DOUBLE_EQ(t[1].value, 5.0);
  t = ThresholdsFromPeaks("manoonpong2013", p, 0.9, params);
  EXPECT_EQ(t[0].key, "reflex.an_search_threshold");
  EXPECT_DOUBLE_EQ(t[0].value, 4.6);
  t = ThresholdsFromPeaks("dasgupta2015", p, 0.5, params);
  EXPECT_EQ(t[0].key, "reflex.rc_search_threshold");
  EXPECT_DOUBLE_EQ(t[0].value, 0.3);
  EXPECT_EQ(t[1].key, "reflex.an_elevate_threshold");
  EXPECT_THROW(ThresholdsFromPeaks("auto", p, 0.5, params), std::logic_error);
  EXPECT_THROW(ThresholdsFromPeaks("dead-band", StepPeaks{}, 0.5, params), std::logic_error);
}

TEST(Calibration, AppliedThresholdsAreSetAndChecked) {
  TrialParams params;
  ApplyThresholds({{"reflex.rc_search_threshold", 0.3, 0.45, 10}}, params);
  EXPECT_EQ(params.reflex.dasgupta2015.rc_search_threshold, 0.3);
  const std::string e = testing::ErrorOf([&] {
    ApplyThresholds({{"reflex.rc_search_threshold", 5.0, 0.45, 10}}, params);
  });
  EXPECT_NE(e.find("rc_search_threshold"), std::string::npos) << e;
}

TEST(Calibration, RefusesABadQuantileAndACalibratedKeySetByHand) {
  std::vector<SweepTrial> plan;
  std::string e = testing::ErrorOf([&] { CalibratePlan(plan, 1.0, {}, "", 1); });
  EXPECT_NE(e.find("(0, 1)"), std::string::npos) << e;
  e = testing::ErrorOf([&] { CalibratePlan(plan, 0.95, {"reflex.search_threshold=3"}, "", 1); });
  EXPECT_NE(e.find("reflex.search_threshold"), std::string::npos) << e;
  // no trial with forward models: nothing to calibrate, nothing run
  EXPECT_TRUE(CalibratePlan(plan, 0.95, {"reflex.dead_band=0.4"}, "", 1).empty());
}

// the real walks: a SARN arm with the dead-band rule and an adaptive-neuron arm with its own
// rule, calibrated at q = 0.95 on the tuning seeds; the thresholds do not depend on the number of
// threads, and on listening walks with another seed (2) the searching threshold is crossed in
// at most 10 % of the stances of either model (5 % on the calibration seeds). Acting, the rules
// change the walk they listen to; that share is printed (docs/reflexes.md has the measurement).
TEST(Calibration, CalibratedThresholdsHoldOnOtherSeeds) {
  std::vector<SweepTrial> plan;
  for (const char* kind : {"sarn", "adaptive-neuron"}) {
    SweepTrial t;
    t.id = kind;
    t.params = TrialDefaultsFor("flat");
    t.params.controller = "adaptive";
    t.params.forward_model = kind;
    t.params.gait = "tetrapod";
    t.params.models = LoadOrTrainModels(kind, "", testing::RobotXml());
    plan.push_back(t);
  }
  std::vector<SweepTrial> serial = {plan[1], plan[0]};  // one thread, the arms the other way round
  const auto arms = CalibratePlan(plan, 0.95, {}, testing::RobotXml(), 2);
  const auto one = CalibratePlan(serial, 0.95, {}, testing::RobotXml(), 1);
  EXPECT_EQ(one[0], arms[1]);
  EXPECT_EQ(one[1], arms[0]);
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0]["reflex_rule"], "dead-band");
  EXPECT_EQ(arms[1]["reflex_rule"], "manoonpong2013");
  const double theta[] = {arms[0]["thresholds"]["reflex.search_threshold"],
                          arms[1]["thresholds"]["reflex.an_search_threshold"]};
  EXPECT_EQ(plan[0].params.reflex.dead_band.search_threshold, theta[0]);
  EXPECT_EQ(plan[1].params.reflex.manoonpong2013.an_search_threshold, theta[1]);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    for (const bool listen : {true, false}) {
      int stances = 0, searching = 0;
      for (const std::uint64_t seed : {2u}) {
        TrialParams p = plan[k].params;
        p.seed = seed;
        p.duration = kCalibrationDuration;
        p.record_series = true;
        p.reflex.listen_only = listen;
        const TrialResult r = RunTrial(p, testing::RobotXml());
        ASSERT_EQ(r.status, "ok") << r.reason;
        for (const double peak : PeaksFromSeries(r.series, kCalibrationSkip).search) {
          ++stances;
          searching += peak > theta[k];
        }
      }
      std::printf("%s, %s: searching threshold %.3f crossed in %d of %d flat stances\n",
                  plan[k].id.c_str(), listen ? "listening" : "acting", theta[k], searching,
                  stances);
      EXPECT_GT(stances, 50);
      if (listen) {
        EXPECT_LE(searching, 0.10 * stances) << plan[k].id;
      }
    }
  }
}

}  // namespace
}  // namespace sarnwalk::experiment
