// Closed-loop behaviours of the adaptive controller in the real simulation (Dasgupta et al. 2015
// section 4.2): the forward-model reflexes stay silent on flat ground, and the robot crosses the
// gap course (0.15 m, then 0.11 m). Uses the cached SARN forward models of the default training run
// (model_cache.h; CTest points XDG_CACHE_HOME at build/test-cache), training them first (about
// 10 s) when there are none, as `sarnwalk run` does.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

using testing::RobotXml;

std::shared_ptr<const forward_model::LegModels> Models() {
  static const auto models = LoadOrTrainModels("sarn", "", RobotXml());
  return models;
}

TrialParams Adaptive(const std::string& course, const std::string& gait, double duration,
                     const std::string& forward_model) {
  TrialParams p;
  p.course = course;
  p.gait = gait;
  p.controller = "adaptive";
  p.duration = duration;
  p.forward_model = forward_model;
  if (forward_model != "none") p.models = Models();
  return p;
}

class FlatSilence : public ::testing::TestWithParam<const char*> {};

// on flat ground the reflexes never act: the commands with the SARN forward models are identical,
// tick for tick, to those of the control condition (no forward models, no reflexes).
TEST_P(FlatSilence, ReflexesStaySilentOnFlatGround) {
  constexpr double kSeconds = 40.0;  // ~1080 ticks, many gait cycles
  TrialParams with = Adaptive("flat", GetParam(), kSeconds, "sarn");
  TrialParams without = Adaptive("flat", GetParam(), kSeconds, "none");
  with.record_series = without.record_series = true;
  const TrialResult a = RunTrial(with, RobotXml());
  const TrialResult b = RunTrial(without, RobotXml());
  ASSERT_EQ(a.status, "ok") << a.reason;
  ASSERT_EQ(b.status, "ok") << b.reason;
  const auto& columns = a.series.columns;
  ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
  long differing = 0;
  for (size_t t = 0; t < a.series.rows.size(); ++t) {
    for (size_t c = 0; c < columns.size(); ++c) {
      if (columns[c].rfind("cmd_", 0) == 0 && a.series.rows[t][c] != b.series.rows[t][c]) {
        ++differing;
        break;
      }
    }
  }
  std::printf("gait %-12s ticks %zu  ticks with differing commands %ld  distance %.3f m\n",
              GetParam(), a.series.rows.size(), differing, a.distance_m);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(a.distance_m, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Gaits, FlatSilence, ::testing::Values("tetrapod", "caterpillar", "wave"));

// the gap course with its default gait (caterpillar) and backbone control (gap): both gaps crossed
// without a fall in 90 s.
TEST(GapCrossing, CrossesBothGapsWithTheSarnForwardModels) {
  TrialParams p = Adaptive("gap", "", 90.0, "sarn");
  p.stop_at_goal = true;
  const TrialResult r = RunTrial(p, RobotXml());
  std::printf("gap: success %d  time %.1f s  distance %.3f m  fell %d\n", r.success ? 1 : 0,
              r.traverse_time_s, r.distance_m, r.fell ? 1 : 0);
  EXPECT_EQ(r.status, "ok") << r.reason;
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.fell) << r.reason;
  EXPECT_LT(r.traverse_time_s, 70.0);
}

}  // namespace
}  // namespace sarnwalk::experiment
