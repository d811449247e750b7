// The face escape (control/escape.h) in the real simulation: a robot that walks into a wall it
// cannot climb stands there without it, and turns away from it with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sarnwalk/common/names.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

using testing::RobotXml;

// a 0.40 m wall 0.3 m ahead, the control condition (no forward models, no leg reflexes), no
// backbone control and no heading hold: only the escape steers.
// With the default n_0 and lp, a strong escape (k_e = 20, a_max = 2: at n = 0.92, 3 cm from the
// wall, the side's input is +1 and that side walks backward) turned the robot by 0.92 rad in 60 s;
// k_e = 5, a_max = 1 (the input only reaches -0.4) by 0.05 rad, as without the escape.
TrialParams WallTrial(double escape_gain) {
  TrialParams p;
  p.course = "obstacle";
  p.course_params = {"height=0.4", "distance=0.3"};
  p.controller = "adaptive";
  p.forward_model = "none";
  p.gait = "tetrapod";
  p.backbone = "none";
  p.duration = 60.0;
  p.escape.gain = escape_gain;
  p.escape.max = 2.0;
  p.record_series = true;
  return p;
}

TEST(EscapeBehaviour, TurnsAwayFromAWallItCannotClimb) {
  const TrialResult without = RunTrial(WallTrial(0.0), RobotXml());
  const TrialResult with = RunTrial(WallTrial(20.0), RobotXml());
  ASSERT_EQ(without.status, "ok") << without.reason;
  ASSERT_EQ(with.status, "ok") << with.reason;
  EXPECT_FALSE(without.success);
  // without the escape the robot stands at the wall, its front sensors reading it near
  EXPECT_LT(std::abs(without.heading_change_rad), 0.3);
  const auto& columns = without.series.columns;  // the same columns in both trials
  const int range_r = IndexOfName(columns, "range_FR", "series column");
  const int range_l = IndexOfName(columns, "range_FL", "series column");
  const int turn = IndexOfName(columns, "escape_turn", "series column");
  const auto& last = without.series.rows.back();
  EXPECT_GT(std::max(last[range_r], last[range_l]), 0.8);
  // with it the robot turns away
  EXPECT_GT(std::abs(with.heading_change_rad), 0.6);
  bool escaped = false;
  for (const auto& row : with.series.rows) escaped = escaped || row[turn] != 0.0;
  EXPECT_TRUE(escaped);
}

}  // namespace
}  // namespace sarnwalk::experiment
