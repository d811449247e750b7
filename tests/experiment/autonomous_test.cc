// The autonomous controller in the real simulation (control/autonomous_controller.h): on the mixed
// course it takes the climbing behaviour on the stairs and the obstacle and the gap behaviour at
// the gap, leaves the step state on flat ground after them, and crosses. Tuning seed 1000 with a
// fixed order of sections; the shares were 0.96, 0.30 and 0.25 when the test was written
// (docs/autonomous.md). Uses the cached SARN forward models (model_cache.h), as behaviour_test.cc
// does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

using testing::RobotXml;

TEST(Autonomous, OnTheMixedCourseEachSectionGetsItsBehaviourAndTheRobotCrosses) {
  TrialParams p = TrialDefaultsFor("mixed");
  p.controller = "autonomous";
  p.seed = 1000;
  p.course_params = {"order=stairs,gap,rough,obstacle"};
  p.duration = 900;
  p.stop_at_goal = true;
  p.record_series = true;
  p.models = LoadOrTrainModels("sarn", "", RobotXml());
  const TrialResult r = RunTrial(p, RobotXml());
  ASSERT_EQ(r.status, "ok") << r.reason;
  const auto& columns = r.series.columns;
  const auto column = [&](const std::string& name) {
    const auto found = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(found, columns.end()) << name;
    return static_cast<size_t>(found - columns.begin());
  };
  const size_t truth = column("terrain_truth"), state = column("terrain_state"),
               gait = column("gait_slot");
  // truth 0 flat, 2 stairs, 3 obstacle, 4 gap (sim/world.h kStretchKinds); state 1 step;
  // state 0 flat; gait slots 0 wave, 2 caterpillar
  long climbing = 0, climbing_as_step = 0, flat = 0, flat_left = 0, gap = 0, gap_caterpillar = 0;
  for (const auto& row : r.series.rows) {
    const int t = static_cast<int>(row[truth]);
    if (t == 2 || t == 3) {
      ++climbing;
      climbing_as_step += row[state] == 1 && row[gait] == 0;
    } else if (t == 0) {
      ++flat;
      flat_left += row[state] == 0;
    } else if (t == 4) {
      ++gap;
      gap_caterpillar += row[gait] == 2;
    }
  }
  ASSERT_GT(climbing, 0);
  ASSERT_GT(flat, 0);
  ASSERT_GT(gap, 0);
  const double step_share = static_cast<double>(climbing_as_step) / climbing;
  const double flat_share = static_cast<double>(flat_left) / flat;
  const double gap_share = static_cast<double>(gap_caterpillar) / gap;
  std::printf(
      "success %d at %.1f s; on stairs and obstacle step + wave %.2f, on flat the state flat "
      "%.2f, at the gap caterpillar %.2f\n",
      r.success, r.traverse_time_s, step_share, flat_share, gap_share);
  EXPECT_TRUE(r.success);
  EXPECT_GE(step_share, 0.85);
  EXPECT_GE(flat_share, 0.2);
  EXPECT_GE(gap_share, 0.15);
}

}  // namespace
}  // namespace sarnwalk::experiment
