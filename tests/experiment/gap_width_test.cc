// The forward models make the difference at a wide gap (Dasgupta et al. 2015 Fig. 7). The gap is
// 0.40 m deep, so a robot that does not bridge it falls in. At 0.22 m the SARN controller crosses
// in every seeded trial, while the control condition (the same CPG network without forward-model
// reflexes) mostly falls into the gap; up to 0.20 m both cross, the 0.43 m trunk alone bridges it
// (`sarnwalk experiment gap-width`, README). Measured here, seeds 1-5, with the gap course's
// heading hold: SARN 5 of 5, the control condition 1 of 5 (4 falls).
#include <gtest/gtest.h>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(WideGap, OnlyTheForwardModelsCrossIt) {
  const testing::Successes n = testing::CompareOverSeeds(
      {.course = "gap", .course_params = {"width=0.22", "width2=0"}, .duration = 90.0}, 5);
  EXPECT_GE(n.sarn, 4);        // measured: 5 of 5
  EXPECT_LE(n.none, 1);        // measured: 1 of 5
  EXPECT_GE(n.none_falls, 4);  // measured: 4 of 5 fell into the gap
  EXPECT_EQ(n.sarn_falls, 0);
}

}  // namespace
}  // namespace sarnwalk::experiment
