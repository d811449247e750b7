#pragma once
// The metrics of a trial, accumulated tick by tick. With the rear-body centre p =
// SensorFrame::body_position and its orientation SensorFrame::body_rpy (roll, pitch, yaw), "start"
// the first frame after the reset and "end" the frame of the last tick:
//   distance_m          p_x(end) - p_x(start): forward progress along the course (+x)
//   lateral_drift_m     p_y(end) - p_y(start)
//   heading_change_rad  yaw(end) - yaw(start), wrapped to [-pi, pi]
//   max_abs_roll_rad    the largest |roll| over the ticks; max_abs_pitch_rad the same for pitch
//   sim_time_s          the time of the end frame
//   mean_speed_m_s      distance_m / sim_time_s (0 if no time passed)
//   mean_foot_sink_m    the penetration depths of the foot-terrain contacts at the end of each tick
//                       (sim::Simulation::FootPenetrations): their mean over all ticks and contacts
//                       (0 if there were none); max_foot_sink_m: their largest
//   mean_foot_contact   SensorFrame::foot_contact summed over the ticks and the six feet, divided
//                       by 6 x the number of ticks (0 if there were none)
// The start frame is no tick: it adds to none of the sums and maxima.
#include <array>
#include <vector>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/experiment/trial_result.h"

namespace sarnwalk::experiment {

class TrialMetrics {
 public:
  explicit TrialMetrics(const SensorFrame& start);

  // one control tick: its end frame and the foot penetrations then (m, each >= 0).
  void AddTick(const SensorFrame& frame, const std::vector<double>& foot_sinks);
  // the metrics above, for a trial whose last frame is `end`, into `result` (its other fields are
  // left as they are).
  void WriteTo(const SensorFrame& end, TrialResult& result) const;

 private:
  std::array<double, 3> start_;
  double start_yaw_;
  long ticks_ = 0;
  double sink_sum_ = 0.0, max_sink_ = 0.0;
  long sink_count_ = 0;
  double contact_sum_ = 0.0;
  double max_roll_ = 0.0, max_pitch_ = 0.0;
};

}  // namespace sarnwalk::experiment
