// The fall rule and the goal rule (trial_rules.h) on made-up frames.
#include "sarnwalk/experiment/trial_rules.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sarnwalk::experiment {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SensorFrame At(double x, double y, double z, double roll = 0.0, double pitch = 0.0) {
  SensorFrame f;
  f.body_position = {x, y, z};
  f.body_rpy = {roll, pitch, 0.0};
  return f;
}

TEST(FallRule, TiltBeyondTheLimitInRollOrPitchIsAFall) {
  const FallRule rule(60.0, 0.07, 0.04, 0.0);
  EXPECT_EQ(rule.Check(At(0, 0, 0.04, 59.9 * kDeg, -59.9 * kDeg)), "");
  EXPECT_EQ(rule.Check(At(0, 0, 0.04, -60.1 * kDeg)), "fell: body tilt beyond 60 deg");
  EXPECT_EQ(rule.Check(At(0, 0, 0.04, 0.0, 60.1 * kDeg)), "fell: body tilt beyond 60 deg");
}

TEST(FallRule, ADropBelowTheStartLessTheAllowanceIsAFall) {
  // start 0.10 m, fall_drop 0.07 m, the course's ground goes 0.02 m lower: the floor is 0.01 m
  const FallRule rule(60.0, 0.07, 0.10, 0.02);
  EXPECT_EQ(rule.Check(At(0, 0, 0.0101)), "");
  EXPECT_EQ(rule.Check(At(0, 0, 0.0099)),
            "fell: body dropped more than 0.07 m below its start height");
  EXPECT_EQ(FallRule(60.0, 0.07, 0.10, 0.0).Check(At(0, 0, 0.0299)),
            "fell: body dropped more than 0.07 m below its start height");
  // a tilt is named first
  EXPECT_EQ(rule.Check(At(0, 0, 0.0, 1.2)), "fell: body tilt beyond 60 deg");
}

TEST(GoalRule, TheGoalLineTheExitSquareAndTheHeight) {
  sim::CourseWorld w;
  w.goal_x = 2.0;
  EXPECT_FALSE(AtGoal(w, At(1.99, 0, 0)));
  EXPECT_TRUE(AtGoal(w, At(2.0, 0, 0)));
  w.exit_half_size = 1.5;  // rough: leaving the square on any side
  EXPECT_TRUE(AtGoal(w, At(0, -1.5, 0)));
  EXPECT_TRUE(AtGoal(w, At(-1.6, 0.2, 0)));
  EXPECT_FALSE(AtGoal(w, At(1.4, 1.4, 0)));
  w.goal_min_z = 0.2;  // on top of the obstacle or the stairs only
  EXPECT_FALSE(AtGoal(w, At(2.5, 0, 0.19)));
  EXPECT_TRUE(AtGoal(w, At(2.5, 0, 0.2)));
}

SensorFrame AtTime(double t, double x, double y, double z) {
  SensorFrame f = At(x, y, z);
  f.time = t;
  return f;
}

TEST(StallRule, ZeroTimeIsNeverAStall) {
  StallRule rule(0.0, 0.02, sim::CourseWorld{}, AtTime(0, 0, 0, 0.1));
  EXPECT_EQ(rule.Check(AtTime(1000, 0, 0, 0.1)), "");
}

// goal line: progress is a new best of p_x by 0.02 m, or of p_z; a gain of less, or going back,
// does not restart the clock.
TEST(StallRule, NoNewBestForTheStallTimeEndsTheTrial) {
  StallRule rule(10.0, 0.02, sim::CourseWorld{}, AtTime(0, 0, 0, 0.1));
  EXPECT_EQ(rule.Check(AtTime(5, 0.019, 0, 0.1)), "");  // less than 0.02 m: no progress
  EXPECT_EQ(rule.Check(AtTime(9.9, -0.5, 0, 0.1)), "");
  EXPECT_EQ(rule.Check(AtTime(10, 0.01, 0, 0.1)), "stalled: no progress of 0.02 m for 10 s");

  StallRule climb(10.0, 0.02, sim::CourseWorld{}, AtTime(0, 0, 0, 0.1));
  EXPECT_EQ(climb.Check(AtTime(6, 0.02, 0, 0.1)), "");    // x: new best at 6 s
  EXPECT_EQ(climb.Check(AtTime(12, 0.0, 0, 0.125)), "");  // z: new best at 12 s
  EXPECT_EQ(climb.Check(AtTime(21.9, 0.03, 0, 0.14)), "");
  EXPECT_NE(climb.Check(AtTime(22, 0.03, 0, 0.14)), "");
}

// exit square: the distance from the start along either axis, on any side.
TEST(StallRule, OnAnExitSquareAnySideIsProgress) {
  sim::CourseWorld w;
  w.start_x = 1.0;
  w.start_y = -1.0;
  w.exit_half_size = 1.5;
  StallRule rule(10.0, 0.02, w, AtTime(0, 1.0, -1.0, 0.1));
  EXPECT_EQ(rule.Check(AtTime(8, 1.0, -1.1, 0.1)), "");    // 0.1 m sideways: a new best
  EXPECT_EQ(rule.Check(AtTime(17, 0.95, -1.0, 0.1)), "");  // 0.05 m back: less than the best
  EXPECT_NE(rule.Check(AtTime(18, 0.95, -1.0, 0.1)), "");
}

}  // namespace
}  // namespace sarnwalk::experiment
