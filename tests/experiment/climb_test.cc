// The stairs (5 risers of 0.08 m, goal 0.5 m beyond the last): with the forward models' elevation
// reflex and the stance lift after an elevated swing (reflexes.h, own addition) the SARN controller
// reaches the goal, the control condition (no forward-model reflexes) stays at the first riser.
#include <gtest/gtest.h>

#include "support/robot.h"

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"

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

}  // namespace
}  // namespace sarnwalk::experiment
