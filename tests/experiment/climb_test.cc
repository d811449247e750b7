// The stairs (5 risers of 0.08 m, goal 0.5 m beyond the last) and the paper's 0.15 m obstacle
// (Fig. 8), seeds 1..n of the seeded start: with the forward models' elevation reflex, the stance
// lift and the swing reach after an elevated swing (climbing.h, own additions) the SARN controller
// gets on top in most trials, the control condition (no forward-model reflexes) in none.
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(Climb, OnlyTheForwardModelsClimbTheStairs) {
  const testing::Successes n = testing::CompareOverSeeds({.course = "stairs", .duration = 400}, 5);
  EXPECT_GE(n.sarn, 3);  // measured: 4 of 5 (seed 3 fails)
  EXPECT_EQ(n.none, 0);  // measured: 0 of 5, stuck at the first riser
  // measured: 1 of 5 on MuJoCo 4.0.1 (seed 4 turns about 90 degrees on a tread and topples off its
  // side at 249 s); none on MuJoCo 2.2.2
  EXPECT_LE(n.sarn_falls, 1);
}

TEST(Climb, OnlyTheForwardModelsClimbA15cmObstacle) {
  const testing::Successes n = testing::CompareOverSeeds({.course = "obstacle"}, 4);
  EXPECT_GE(n.sarn, 3);  // measured: 4 of 4
  EXPECT_EQ(n.none, 0);  // measured: 0 of 4, stuck at the face
  EXPECT_EQ(n.sarn_falls, 0);
}

}  // namespace
}  // namespace sarnwalk::experiment
