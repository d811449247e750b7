// The rough course (rough6-style plateaus up to 0.08 m in a 3 x 3 m patch around the start,
// tetrapod, no backbone control): with the SARN forward models' searching and elevation the robot
// leaves the patch in more trials than the control condition (no forward-model reflexes). Seeds 1-4
// of the behaviours experiment (seeded terrain and start pose); measured (`sarnwalk experiment
// behaviours`, seeds 1-10): SARN 9 of 10, mean 90 s; control 6 of 10, mean 104 s.
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(RoughTerrain, TheForwardModelsGetAcrossMoreOften) {
  const testing::Successes n = testing::CompareOverSeeds({.course = "rough"}, 4);
  EXPECT_GE(n.sarn, 3);  // measured: 3 of 4 (seeds 1, 3, 4)
  EXPECT_LE(n.none, 2);  // measured: 2 of 4 (seeds 3, 4)
  EXPECT_GT(n.sarn, n.none);
}

}  // namespace
}  // namespace sarnwalk::experiment
