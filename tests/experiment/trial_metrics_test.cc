// The trial metrics (trial_metrics.h) on made-up frames, against values worked out by hand.
#include "sarnwalk/experiment/trial_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sarnwalk::experiment {
namespace {

SensorFrame Frame(double time, double x, double y, double yaw) {
  SensorFrame f;
  f.time = time;
  f.body_position = {x, y, 0.05};
  f.body_rpy = {0.0, 0.0, yaw};
  return f;
}

TEST(TrialMetrics, DistanceDriftHeadingAndSpeedFromTheStartAndTheEnd) {
  const TrialMetrics m(Frame(0.0, 1.0, 2.0, 3.0));
  TrialResult r;
  m.WriteTo(Frame(4.0, 2.5, 1.5, -3.0), r);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 4.0);
  EXPECT_DOUBLE_EQ(r.distance_m, 1.5);
  EXPECT_DOUBLE_EQ(r.lateral_drift_m, -0.5);
  // -3 - 3 = -6 rad is a turn of 2 pi - 6 = 0.2832 rad to the left
  EXPECT_NEAR(r.heading_change_rad, 2.0 * std::numbers::pi - 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.mean_speed_m_s, 1.5 / 4.0);
  // no tick: no sums, no maxima
  EXPECT_EQ(r.mean_foot_sink_m, 0.0);
  EXPECT_EQ(r.max_foot_sink_m, 0.0);
  EXPECT_EQ(r.mean_foot_contact, 0.0);
  TrialResult none;
  TrialMetrics(Frame(0.0, 1.0, 2.0, 3.0)).WriteTo(Frame(0.0, 1.0, 2.0, 3.0), none);
  EXPECT_EQ(none.mean_speed_m_s, 0.0);  // no time passed
}

TEST(TrialMetrics, FootSinkContactAndTiltOverTheTicks) {
  SensorFrame start = Frame(0.0, 0.0, 0.0, 0.0);
  start.body_rpy = {0.9, 0.9, 0.0};  // the start frame is no tick
  start.foot_contact.fill(1.0);
  TrialMetrics m(start);
  SensorFrame a = Frame(0.1, 0.1, 0.0, 0.0);
  a.body_rpy = {-0.3, 0.1, 0.0};
  a.foot_contact = {1.0, 0.5, 0.0, 0.0, 1.0, 0.5};  // sum 3
  m.AddTick(a, {0.001, 0.003});
  SensorFrame b = Frame(0.2, 0.2, 0.0, 0.0);
  b.body_rpy = {0.2, -0.4, 0.0};
  b.foot_contact.fill(0.25);  // sum 1.5
  m.AddTick(b, {});
  m.AddTick(b, {0.002});
  TrialResult r;
  m.WriteTo(b, r);
  EXPECT_NEAR(r.mean_foot_sink_m, 0.006 / 3.0, 1e-15);  // three contacts over three ticks
  EXPECT_DOUBLE_EQ(r.max_foot_sink_m, 0.003);
  EXPECT_NEAR(r.mean_foot_contact, (3.0 + 1.5 + 1.5) / 18.0, 1e-15);  // 3 ticks x 6 feet
  EXPECT_DOUBLE_EQ(r.max_abs_roll_rad, 0.3);
  EXPECT_DOUBLE_EQ(r.max_abs_pitch_rad, 0.4);
}

}  // namespace
}  // namespace sarnwalk::experiment
