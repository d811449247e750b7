#include "sarnwalk/experiment/trial_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sarnwalk::experiment {

TrialMetrics::TrialMetrics(const SensorFrame& start)
    : start_(start.body_position), start_yaw_(start.body_rpy[2]) {}

void TrialMetrics::AddTick(const SensorFrame& frame, const std::vector<double>& foot_sinks) {
  ++ticks_;
  for (double sink : foot_sinks) {
    sink_sum_ += sink;
    ++sink_count_;
    max_sink_ = std::max(max_sink_, sink);
  }
  for (double fc : frame.foot_contact) contact_sum_ += fc;
  max_roll_ = std::max(max_roll_, std::abs(frame.body_rpy[0]));
  max_pitch_ = std::max(max_pitch_, std::abs(frame.body_rpy[1]));
}

void TrialMetrics::WriteTo(const SensorFrame& end, TrialResult& r) const {
  r.sim_time_s = end.time;
  r.distance_m = end.body_position[0] - start_[0];
  r.lateral_drift_m = end.body_position[1] - start_[1];
  r.heading_change_rad = std::remainder(end.body_rpy[2] - start_yaw_, 2.0 * std::numbers::pi);
  r.max_abs_roll_rad = max_roll_;
  r.max_abs_pitch_rad = max_pitch_;
  r.mean_speed_m_s = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  r.mean_foot_sink_m = sink_count_ > 0 ? sink_sum_ / static_cast<double>(sink_count_) : 0.0;
  r.max_foot_sink_m = max_sink_;
  r.mean_foot_contact = ticks_ > 0 ? contact_sum_ / static_cast<double>(ticks_ * kNumLegs) : 0.0;
}

}  // namespace sarnwalk::experiment
