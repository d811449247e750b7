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

}  // namespace
}  // namespace sarnwalk::experiment
