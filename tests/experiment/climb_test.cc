// The stairs (5 risers of 0.08 m, goal 0.5 m beyond the last): with the forward models' elevation
// reflex and the stance lift after an elevated swing (reflexes.h, own addition) the SARN controller
// reaches the goal, the control condition (no forward-model reflexes) stays at the first riser.
// A 0.10 m obstacle (the highest this controller climbs in most trials; 0.15 m in none): seeds 1-4
// of the seeded start, the SARN controller climbs onto it in most, the control condition in none.
#include <gtest/gtest.h>

#include <cstdio>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

TrialResult Stairs(const std::string& forward_model) {
  const std::string& robot = testing::RobotXml();
  TrialParams p;
  p.course = "stairs";
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.duration = 320.0;
  p.stop_at_goal = true;
  // the course's own start, as the paper's fixed start position (the seeded starts of
  // `experiment behaviours` give the statistics)
  p.start_shift = 0.0;
  p.start_yaw_spread = 0.0;
  if (forward_model != "none") p.models = LoadOrTrainModels("sarn", "", robot);
  return RunTrial(p, robot);
}

TEST(Climb, OnlyTheForwardModelsClimbTheStairs) {
  const TrialResult sarn = Stairs("sarn");
  const TrialResult none = Stairs("none");
  ASSERT_EQ(sarn.status, "ok") << sarn.reason;
  ASSERT_EQ(none.status, "ok") << none.reason;
  EXPECT_TRUE(sarn.success) << "distance " << sarn.distance_m;
  EXPECT_FALSE(sarn.fell);
  EXPECT_LT(sarn.traverse_time_s, 300.0);  // measured: 249.5 s
  EXPECT_FALSE(none.success) << "distance " << none.distance_m;
  EXPECT_LT(none.distance_m, 0.6);  // stuck at the first riser (measured: 0.29 m)
}

TrialResult Obstacle(const std::string& forward_model, int seed) {
  const std::string& robot = testing::RobotXml();
  TrialParams p = TrialDefaultsFor("obstacle");
  p.course_params = {"height=0.10"};
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.seed = static_cast<std::uint64_t>(seed);
  p.duration = 300.0;
  p.stop_at_goal = true;
  if (forward_model != "none") p.models = LoadOrTrainModels("sarn", "", robot);
  return RunTrial(p, robot);
}

TEST(Climb, OnlyTheForwardModelsClimbA10cmObstacle) {
  int sarn_ok = 0, none_ok = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const TrialResult sarn = Obstacle("sarn", seed);
    const TrialResult none = Obstacle("none", seed);
    ASSERT_EQ(sarn.status, "ok") << sarn.reason;
    ASSERT_EQ(none.status, "ok") << none.reason;
    EXPECT_FALSE(sarn.fell) << "seed " << seed << ": " << sarn.reason;
    std::printf("seed %d  sarn %s %.1f s  none %s %.2f m\n", seed, sarn.success ? "ok" : "--",
                sarn.traverse_time_s, none.success ? "ok" : "--", none.distance_m);
    sarn_ok += sarn.success;
    none_ok += none.success;
  }
  EXPECT_GE(sarn_ok, 3);  // measured: 4 of 4 (128, 166, 174, 131 s)
  EXPECT_EQ(none_ok, 0);  // measured: 0 of 4, stuck at the face
}

}  // namespace
}  // namespace sarnwalk::experiment
