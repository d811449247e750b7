// The forward models make the difference at a wide gap (Dasgupta et al. 2015 Fig. 7): at the
// 0.24 m gap of the authors' gap-crossing simulation (platforms 2.25 m apart there; the behaviours
// experiment's `gap-0.24` condition) the SARN controller crosses in most seeded trials, while the
// control condition (the same CPG network without forward-model reflexes) stays stuck at the edge.
// At the paper's 0.15 m both cross: the 0.43 m trunk alone bridges it (the control condition
// crosses up to 0.22 m, 9 of 10, and none at 0.23 m).
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(WideGap, OnlyTheForwardModelsCrossIt) {
  const testing::Successes n = testing::CompareOverSeeds(
      {.course = "gap", .course_params = {"width=0.24", "width2=0"}, .duration = 90.0}, 5);
  EXPECT_GE(n.sarn, 3);  // measured: 4 of 5 (33-64 s)
  EXPECT_EQ(n.none, 0);  // measured: 0 of 5, stuck at the edge
  EXPECT_EQ(n.sarn_falls, 0);
}

}  // namespace
}  // namespace sarnwalk::experiment
