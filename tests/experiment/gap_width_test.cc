// The forward models make the difference at a wide gap (Dasgupta et al. 2015 Fig. 7): with a
// 0.25 m gap (58 % of the 0.43 m trunk) the SARN controller crosses, while the control condition
// (the same CPG network without forward-model reflexes) stays stuck at the edge. At the issue's
// 0.15 m both cross: the trunk alone bridges it. From the course's own start; over the seeded starts
// of `experiment behaviours` (heading +-5 deg) the SARN controller crosses in 4 of 10, control 0.
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(WideGap, OnlyTheForwardModelsCrossIt) {
  const testing::AdaptiveRun gap{.course = "gap",
                                 .course_params = {"width=0.25", "width2=0"},
                                 .duration = 90.0,
                                 .fixed_start = true};
  const TrialResult sarn = testing::RunAdaptive(gap, "sarn");
  const TrialResult none = testing::RunAdaptive(gap, "none");
  ASSERT_EQ(sarn.status, "ok") << sarn.reason;
  ASSERT_EQ(none.status, "ok") << none.reason;
  EXPECT_TRUE(sarn.success) << "distance " << sarn.distance_m;
  EXPECT_FALSE(sarn.fell);
  EXPECT_LT(sarn.traverse_time_s, 60.0);  // measured: 45.1 s
  EXPECT_FALSE(none.success) << "distance " << none.distance_m;
  EXPECT_LT(none.distance_m, 0.6);  // stuck at the edge (measured: 0.46 m)
}

}  // namespace
}  // namespace sarnwalk::experiment
