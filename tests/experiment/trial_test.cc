// Trials: open-loop walking on flat ground in every gait, determinism, elasticity under the robot,
// bad input, and a smoke run of every course.
#include "sarnwalk/experiment/trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "sarnwalk/common/error.h"
#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/course.h"
#include "support/robot.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

using testing::RobotXml;

TrialResult RunOnce(const std::string& course, const std::string& gait, double duration,
                    std::vector<std::string> course_params = {}, bool series = false) {
  TrialParams p;
  p.course = course;
  p.gait = gait;
  p.duration = duration;
  p.course_params = std::move(course_params);
  p.record_series = series;
  return RunTrial(p, RobotXml());
}

// Walking thresholds on flat ground over 20 s, open loop (no feedback).
constexpr double kWalkSeconds = 20.0;
constexpr double kMinDistance = 0.3;       // m forward in 20 s, every gait (wave is the slowest)
constexpr double kMaxDriftRatio = 0.4;     // |lateral drift| / distance
constexpr double kMaxHeadingChange = 0.5;  // rad (29 deg)

class FlatWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(FlatWalk, WalksForwardAndStraightWithoutFalling) {
  const TrialResult r = RunOnce("flat", GetParam(), kWalkSeconds, {"length=100"});
  std::printf(
      "gait %-12s distance %.3f m  drift %+.3f m  heading %+.3f rad  speed %.4f m/s  "
      "max roll %.3f pitch %.3f  rtf %.0f\n",
      GetParam(), r.distance_m, r.lateral_drift_m, r.heading_change_rad, r.mean_speed_m_s,
      r.max_abs_roll_rad, r.max_abs_pitch_rad, r.realtime_factor);
  EXPECT_EQ(r.status, "ok") << r.reason;
  EXPECT_EQ(r.warnings, 0);
  EXPECT_FALSE(r.fell) << r.reason;
  EXPECT_GT(r.distance_m, kMinDistance);
  EXPECT_LT(std::abs(r.lateral_drift_m), kMaxDriftRatio * r.distance_m);
  EXPECT_LT(std::abs(r.heading_change_rad), kMaxHeadingChange);
  EXPECT_NEAR(r.sim_time_s, kWalkSeconds, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Gaits, FlatWalk,
                         ::testing::Values("wave", "tetrapod", "caterpillar", "tripod"));

TEST(Trial, SuccessAndTraverseTimeWhenTheGoalIsCrossed) {
  const TrialResult r = RunOnce("flat", "tripod", 20.0, {"length=0.3"});
  ASSERT_TRUE(r.success) << r.distance_m;
  EXPECT_GT(r.traverse_time_s, 0.0);
  EXPECT_LT(r.traverse_time_s, r.sim_time_s);
  EXPECT_DOUBLE_EQ(r.goal_x_m, 0.3);
  const TrialResult far = RunOnce("flat", "tripod", 2.0, {"length=50"});
  EXPECT_FALSE(far.success);
  EXPECT_TRUE(std::isnan(far.traverse_time_s));
}

// open loop against a 0.20 m face: the robot walks up to it in a few seconds and stands there; a
// 10 s stall time ends the trial long before its 60 s, neither a fall nor a success.
TEST(Trial, ARobotStuckAtAFaceEndsAtTheStallTime) {
  TrialParams p;
  p.course = "obstacle";
  p.course_params = {"height=0.2", "distance=0.3"};
  p.gait = "tripod";
  p.duration = 60.0;
  p.stall_time = 10.0;
  const TrialResult r = RunTrial(p, RobotXml());
  EXPECT_EQ(r.reason, "stalled: no progress of 0.02 m for 10 s");
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.sim_time_s, 10.0);
  EXPECT_LT(r.sim_time_s, 30.0);
  p.stall_time = 0.0;
  const TrialResult whole = RunTrial(p, RobotXml());
  EXPECT_EQ(whole.reason, "");
  EXPECT_NEAR(whole.sim_time_s, 60.0, 0.05);
  EXPECT_LT(whole.distance_m - r.distance_m, 0.02);  // no further in the 30 s more
}

// the mixed course: open loop into a 0.3 m gap right after the start, the front body ends in it;
// a course without sections names none.
TEST(Trial, TheEndSectionIsTheStretchUnderTheFrontBody) {
  TrialParams p;
  p.course = "mixed";
  p.course_params = {"order=gap,rough,obstacle,stairs", "approach=0.3", "gap_lo=0.3", "gap_hi=0.3"};
  p.gait = "tripod";
  p.duration = 30.0;
  const TrialResult r = RunTrial(p, RobotXml());
  EXPECT_TRUE(r.fell) << r.distance_m;
  EXPECT_EQ(r.end_section, "gap");
  p.duration = 0.5;
  EXPECT_EQ(RunTrial(p, RobotXml()).end_section, "flat");
  EXPECT_EQ(RunOnce("flat", "tripod", 0.5).end_section, "");
}

TEST(Trial, CourseDefaultsAreDefaultsThatAConfigOverrides) {
  const TrialParams rough = TrialDefaultsFor("rough");
  EXPECT_EQ(rough.course, "rough");
  EXPECT_EQ(rough.reflex.dead_band.search_ctr_gain, 3.0);
  EXPECT_EQ(rough.reflex.dead_band.search_fti_max, 60.0);
  // the stairs course takes the rough course's gains but keeps the built-in limits
  const TrialParams stairs = TrialDefaultsFor("stairs");
  EXPECT_EQ(stairs.reflex.dead_band.search_ctr_gain, 3.0);
  EXPECT_EQ(stairs.reflex.dead_band.search_ctr_max,
            control::ReflexParams{}.dead_band.search_ctr_max);
  const TrialParams obstacle = TrialDefaultsFor("obstacle");
  EXPECT_EQ(obstacle.reflex.dead_band.search_ctr_gain,
            control::ReflexParams{}.dead_band.search_ctr_gain);
  TrialParams mine = TrialDefaultsFor("rough");
  io::Configure(mine, {}, {"reflex.search_ctr_gain=1.5"});
  EXPECT_EQ(mine.reflex.dead_band.search_ctr_gain, 1.5);
  EXPECT_EQ(mine.reflex.dead_band.search_fti_gain, 3.0);
}

TEST(Trial, EveryCourseDefaultIsAGaitTheModelsKnowAndABackboneMode) {
  for (const auto& c : sim::CourseRegistry()) {
    EXPECT_NO_THROW(control::GaitSlot(c.defaults.gait)) << c.name;
    EXPECT_NO_THROW(control::ParseBackboneMode(c.defaults.backbone)) << c.name;
    EXPECT_NO_THROW(TrialDefaultsFor(c.name)) << c.name;  // its sets name keys, in range
  }
  EXPECT_THAT(testing::ErrorOf([] { TrialDefaultsFor("moon"); }),
              ::testing::HasSubstr("unknown course 'moon'; valid: flat, gap"));
}

TEST(Trial, ResolvedTrialTakesTheCoursesGaitAndBackboneUnlessNamed) {
  TrialParams p = TrialDefaultsFor("gap");
  p.controller = "adaptive";
  p.forward_model = "none";
  p.course_params = {"width=0.2"};
  const ResolvedTrial gap = ResolveTrial(p);
  EXPECT_EQ(gap.gait(), "caterpillar");
  EXPECT_EQ(gap.backbone(), "gap");
  EXPECT_EQ(gap.params.gait, "");  // the parameters stay as given
  EXPECT_FALSE(gap.needs_models());
  EXPECT_EQ(io::ToJson(gap.course->Fields())["width"], 0.2);
  p.gait = "wave";
  p.backbone = "none";
  const ResolvedTrial named = ResolveTrial(p);
  EXPECT_EQ(named.gait(), "wave");
  EXPECT_EQ(named.backbone(), "none");
  const auto j = nlohmann::json::parse(SummaryJson(named, TrialResult{}));
  EXPECT_EQ(j["gait"], "wave");
  EXPECT_EQ(j["backbone"], "none");
  EXPECT_EQ(j["course_params"]["width"], 0.2);
  EXPECT_EQ(j["trial_params"]["gait"], "wave");
  const nlohmann::json result = ResultJson(TrialResult{});
  for (const auto& [key, value] : result.items()) {
    EXPECT_EQ(j.at(key), value) << key;
  }
  EXPECT_FALSE(j.contains("course_sections"));  // a single-kind course
  // the mixed course lists its sections as the seed drew them
  TrialParams mixed = TrialDefaultsFor("mixed");
  mixed.seed = 3;
  mixed.course_params = {"order=stairs,gap,rough,obstacle"};
  const auto m = nlohmann::json::parse(SummaryJson(ResolveTrial(mixed), TrialResult{}));
  ASSERT_EQ(m["course_sections"].size(), 9u);
  EXPECT_EQ(m["course_sections"][1]["kind"], "stairs");
  EXPECT_EQ(m["course_sections"][3]["kind"], "gap");
  EXPECT_DOUBLE_EQ(m["course_sections"][3]["x0"].get<double>(),
                   m["course_sections"][2]["x1"].get<double>());
}

// what ResolveTrial accepts, every controller of the registry can be made with (ResolveTrial
// checks what the constructors check without making one)
TEST(Trial, WhatResolvesEveryControllerAccepts) {
  for (const auto& course : sim::CourseRegistry()) {
    for (const auto& controller : control::ControllerRegistry()) {
      TrialParams p = TrialDefaultsFor(course.name);
      p.controller = std::string(controller.name);
      p.forward_model = "none";
      const ResolvedTrial t = ResolveTrial(p);
      EXPECT_NO_THROW(control::MakeController(controller.name, t.controller))
          << course.name << " " << controller.name;
    }
  }
}

std::shared_ptr<const forward_model::LegModels> UntrainedAdaptiveNeurons() {
  auto models = std::make_shared<forward_model::LegModels>();
  for (auto& m : *models) m = std::make_unique<forward_model::AdaptiveNeuronModel>();
  return models;
}

TEST(Trial, ForwardModelsAreCheckedBeforeTheyAreThereAndWhenTheyCome) {
  TrialParams p;
  p.controller = "adaptive";
  p.forward_model = "sarn";
  p.duration = 0.5;
  ResolvedTrial later = ResolveTrial(p);  // the models may come later
  EXPECT_TRUE(later.needs_models());
  EXPECT_THAT(testing::ErrorOf([&] { RunTrial(later, RobotXml()); }),
              ::testing::HasSubstr("needs trained forward models"));
  EXPECT_THAT(testing::ErrorOf([&] { later.UseModels(UntrainedAdaptiveNeurons()); }),
              ::testing::HasSubstr("of kind 'adaptive-neuron', but --forward-model is 'sarn'"));
  p.gait = "tripod";
  EXPECT_THAT(testing::ErrorOf([&] { ResolveTrial(p); }),
              ::testing::HasSubstr("trained for wave, tetrapod, caterpillar, got gait 'tripod'"));
  p.gait = "";
  p.forward_model = "adaptive-neuron";
  ResolvedTrial t = ResolveTrial(p);
  t.UseModels(UntrainedAdaptiveNeurons());
  EXPECT_EQ(t.controller.forward_models, t.params.models.get());
  EXPECT_EQ(RunTrial(t, RobotXml()).status, "ok");
}

// the two trials ended the same, bit for bit, in every measure of the walk.
void ExpectSameEnd(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.lateral_drift_m, b.lateral_drift_m);
  EXPECT_EQ(a.heading_change_rad, b.heading_change_rad);
  EXPECT_EQ(a.max_foot_sink_m, b.max_foot_sink_m);
  EXPECT_EQ(a.max_abs_pitch_rad, b.max_abs_pitch_rad);
  EXPECT_EQ(a.max_abs_roll_rad, b.max_abs_roll_rad);
}

TEST(Trial, SameSeedGivesBitIdenticalResult) {
  const TrialResult a = RunOnce("rough", "tetrapod", 4.0, {}, true);
  const TrialResult b = RunOnce("rough", "tetrapod", 4.0, {}, true);
  ExpectSameEnd(a, b);
  ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
  EXPECT_EQ(a.series.rows, b.series.rows);
  EXPECT_EQ(a.series.columns.size(), a.series.rows.front().size());
}

// RunTrial casts the leg IR rays only for a trial someone watches (a series, a hook; trial.h): a
// bare run, as in an experiment, ends as a recorded one, bit for bit, where the rays see a face.
TEST(Trial, ABareRunEndsAsARecordedOne) {
  const TrialResult bare = RunOnce("obstacle", "tetrapod", 30.0);
  const TrialResult recorded = RunOnce("obstacle", "tetrapod", 30.0, {}, true);
  ExpectSameEnd(bare, recorded);
  double seen = 0.0;  // the recorded run cast the rays, and they saw the obstacle
  const auto& cols = recorded.series.columns;
  for (size_t c = 0; c < cols.size(); ++c) {
    if (cols[c].rfind("ir_", 0) != 0) continue;
    for (const auto& row : recorded.series.rows) seen = std::max(seen, row[c]);
  }
  EXPECT_GT(seen, 0.2);
}

// the seeded start pose (trial.h): moved back by [0, start_shift], turned by +-start_yaw_spread;
// the first row of the series is the pose after the standing settle (simulation.h), a few mm off.
TEST(Trial, SeedsDrawTheStartPoseWithinTheStatedSpreads) {
  auto start = [](std::uint64_t seed, double shift, double yaw_spread) {
    TrialParams p;
    p.duration = 0.04;
    p.record_series = true;
    p.seed = seed;
    p.start_shift = shift;
    p.start_yaw_spread = yaw_spread;
    const TrialResult r = RunTrial(p, RobotXml());
    const auto& row = r.series.rows.front();
    return std::array<double, 3>{row[1], row[2], row[6]};  // x, y, yaw
  };
  constexpr double kPos = 0.005, kYaw = 0.01;  // m, rad: the settle's drift
  double min_x = 1, max_x = -1, min_yaw = 1, max_yaw = -1;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto s = start(seed, 0.1, 5.0);
    EXPECT_GE(s[0], -0.1 - kPos);
    EXPECT_LE(s[0], kPos);
    EXPECT_LE(std::abs(s[2]), 5.0 * std::numbers::pi / 180.0 + kYaw);
    min_x = std::min(min_x, s[0]), max_x = std::max(max_x, s[0]);
    min_yaw = std::min(min_yaw, s[2]), max_yaw = std::max(max_yaw, s[2]);
  }
  EXPECT_GT(max_x - min_x, 0.05);  // the seeds spread over the range, not one pose
  EXPECT_GT(max_yaw - min_yaw, 0.08);
  EXPECT_EQ(start(3, 0.1, 5.0), start(3, 0.1, 5.0));
  const auto fixed = start(3, 0.0, 0.0);  // no spread: the course's start
  EXPECT_NEAR(fixed[0], 0.0, kPos);
  EXPECT_NEAR(fixed[1], 0.0, kPos);
  EXPECT_NEAR(fixed[2], 0.0, kYaw);
}

TEST(Trial, SeriesHasOneRowPerTickWithSensorsAndCommands) {
  const TrialResult r = RunOnce("flat", "tetrapod", 1.0, {}, true);
  EXPECT_EQ(static_cast<long>(r.series.rows.size()), r.ticks + 1);
  const auto& cols = r.series.columns;
  EXPECT_THAT(cols, ::testing::Contains("cmd_BJ"));
  EXPECT_THAT(cols, ::testing::Contains("contact_L2"));
  EXPECT_THAT(cols, ::testing::Contains("angle_TR0"));
}

TEST(Trial, ElasticGroundDeepensFootSink) {
  std::map<int, TrialResult> r;
  for (int e : {1, 5, 10})
    r[e] = RunOnce("flat", "tetrapod", 8.0, {"elasticity=" + std::to_string(e)});
  for (auto& [e, t] : r) {
    std::printf("elasticity %2d  mean foot sink %.2f mm  max %.2f mm  distance %.3f m\n", e,
                1e3 * t.mean_foot_sink_m, 1e3 * t.max_foot_sink_m, t.distance_m);
    EXPECT_EQ(t.status, "ok") << t.reason;
    EXPECT_FALSE(t.fell);
  }
  EXPECT_GT(r[5].mean_foot_sink_m, 1.5 * r[1].mean_foot_sink_m);
  EXPECT_GT(r[10].mean_foot_sink_m, 1.5 * r[5].mean_foot_sink_m);
  EXPECT_GT(r[10].max_foot_sink_m, 2.0 * r[1].max_foot_sink_m);
}

TEST(Trial, BadInputNamesTheValidValues) {
  TrialParams p;
  p.course = "moon";
  EXPECT_THAT([&] { ValidateTrial(p); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("flat, gap")));
  p.course = "gap";
  p.course_params = {"width=2"};
  EXPECT_THAT([&] { ValidateTrial(p); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("[0, 0.5] m, got 2")));
  p.course_params = {};
  p.gait = "gallop";
  EXPECT_THAT([&] { ValidateTrial(p); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("tetrapod")));
  p.gait = "tripod";
  p.controller = "magic";
  EXPECT_THAT([&] { ValidateTrial(p); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("open-loop")));
}

TEST(Trial, EveryCourseRunsBrieflyWithoutWarnings) {
  for (const auto& c : sim::CourseRegistry()) {
    const TrialResult r = RunOnce(std::string(c.name), "tetrapod", 6.0);
    EXPECT_EQ(r.status, "ok") << c.name << ": " << r.reason;
    EXPECT_EQ(r.warnings, 0) << c.name;
    EXPECT_FALSE(r.fell) << c.name;
    EXPECT_GT(r.distance_m, 0.05) << c.name;  // the CPG starts from rest: ~0.1 m in 6 s
  }
}

}  // namespace
}  // namespace sarnwalk::experiment
