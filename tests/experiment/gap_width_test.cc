// The forward models make the difference at a wide gap (Dasgupta et al. 2015 Fig. 7): with a
// 0.25 m gap (58 % of the 0.43 m trunk) the SARN controller crosses, while the control condition
// (the same CPG network without forward-model reflexes) stays stuck at the edge. At the issue's
// 0.15 m both cross: the trunk alone bridges it.
#include <gtest/gtest.h>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/files.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

TrialResult WideGap(const std::string& forward_model) {
  const std::string& robot = testing::RobotXml();
  TrialParams p;
  p.course = "gap";
  p.course_params = {"width=0.25", "width2=0"};
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.duration = 90.0;
  p.stop_at_goal = true;
  // the course's own start, as the paper's fixed start position (the seeded starts of
  // `experiment behaviours` give the statistics)
  p.start_shift = 0.0;
  p.start_yaw_spread = 0.0;
  if (forward_model != "none") p.models = LoadOrTrainModels("sarn", "", robot);
  return RunTrial(p, robot);
}

TEST(WideGap, OnlyTheForwardModelsCrossIt) {
  const TrialResult sarn = WideGap("sarn");
  const TrialResult none = WideGap("none");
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
