// The rough course (rough6-style plateaus up to 0.08 m in a 3 x 3 m patch around the start,
// tetrapod, no backbone control): with the SARN forward models' searching and elevation the robot
// leaves the patch in more trials than the control condition (no forward-model reflexes). Seeds 1-4
// of the behaviours experiment (seeded terrain and start pose); measured (`sarnwalk experiment
// behaviours`, seeds 1-10): SARN 9 of 10, mean 90 s; control 6 of 10, mean 104 s.
#include <gtest/gtest.h>

#include <cstdio>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

TrialResult Rough(const std::string& forward_model, int seed) {
  const std::string& robot = testing::RobotXml();
  TrialParams p = TrialDefaultsFor("rough");
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.seed = static_cast<std::uint64_t>(seed);
  p.duration = 300.0;
  p.stop_at_goal = true;
  if (forward_model != "none") p.models = LoadOrTrainModels("sarn", "", robot);
  return RunTrial(p, robot);
}

TEST(RoughTerrain, TheForwardModelsGetAcrossMoreOften) {
  int sarn_ok = 0, none_ok = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const TrialResult sarn = Rough("sarn", seed);
    const TrialResult none = Rough("none", seed);
    ASSERT_EQ(sarn.status, "ok") << sarn.reason;
    ASSERT_EQ(none.status, "ok") << none.reason;
    EXPECT_FALSE(sarn.fell) << "seed " << seed << ": " << sarn.reason;
    std::printf("seed %d  sarn %s %.1f s  none %s %.1f s\n", seed, sarn.success ? "ok" : "--",
                sarn.traverse_time_s, none.success ? "ok" : "--", none.traverse_time_s);
    sarn_ok += sarn.success;
    none_ok += none.success;
  }
  EXPECT_GE(sarn_ok, 3);  // measured: 3 of 4 (seeds 1, 3, 4)
  EXPECT_LE(none_ok, 2);  // measured: 2 of 4 (seeds 3, 4)
  EXPECT_GT(sarn_ok, none_ok);
}

}  // namespace
}  // namespace sarnwalk::experiment
