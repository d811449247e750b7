// The stairs (5 risers of 0.08 m, goal 0.5 m beyond the last): with the forward models' elevation
// reflex and the stance lift after an elevated swing (reflexes.h, own addition) the SARN controller
// reaches the goal, the control condition (no forward-model reflexes) stays at the first riser.
// A 0.10 m obstacle (the highest this controller climbs in most trials; 0.15 m in none): seeds 1-4
// of the seeded start, the SARN controller climbs onto it in most, the control condition in none.
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(Climb, OnlyTheForwardModelsClimbTheStairs) {
  const testing::AdaptiveRun stairs{.course = "stairs", .duration = 320.0, .fixed_start = true};
  const TrialResult sarn = testing::RunAdaptive(stairs, "sarn");
  const TrialResult none = testing::RunAdaptive(stairs, "none");
  ASSERT_EQ(sarn.status, "ok") << sarn.reason;
  ASSERT_EQ(none.status, "ok") << none.reason;
  EXPECT_TRUE(sarn.success) << "distance " << sarn.distance_m;
  EXPECT_FALSE(sarn.fell);
  EXPECT_LT(sarn.traverse_time_s, 300.0);  // measured: 249.5 s
  EXPECT_FALSE(none.success) << "distance " << none.distance_m;
  EXPECT_LT(none.distance_m, 0.6);  // stuck at the first riser (measured: 0.29 m)
}

TEST(Climb, OnlyTheForwardModelsClimbA10cmObstacle) {
  const testing::Successes n =
      testing::CompareOverSeeds({.course = "obstacle", .course_params = {"height=0.10"}}, 4);
  EXPECT_GE(n.sarn, 3);  // measured: 4 of 4 (128, 166, 174, 131 s)
  EXPECT_EQ(n.none, 0);  // measured: 0 of 4, stuck at the face
}

}  // namespace
}  // namespace sarnwalk::experiment
