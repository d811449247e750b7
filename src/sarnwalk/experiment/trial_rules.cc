#include "sarnwalk/experiment/trial_rules.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sarnwalk/common/error.h"

namespace sarnwalk::experiment {

FallRule::FallRule(double fall_tilt_deg, double fall_drop, double start_z, double drop_allowance)
    : tilt_deg_(fall_tilt_deg),
      tilt_limit_(fall_tilt_deg * std::numbers::pi / 180.0),
      drop_(fall_drop),
      min_z_(start_z - fall_drop - drop_allowance) {}

std::string FallRule::Check(const SensorFrame& frame) const {
  if (std::abs(frame.body_rpy[0]) > tilt_limit_ || std::abs(frame.body_rpy[1]) > tilt_limit_) {
    return "fell: body tilt beyond " + FormatNumber(tilt_deg_) + " deg";
  }
  if (frame.body_position[2] < min_z_) {
    return "fell: body dropped more than " + FormatNumber(drop_) + " m below its start height";
  }
  return "";
}

StallRule::StallRule(double stall_time, double stall_progress, const sim::CourseWorld& world,
                     const SensorFrame& start)
    : time_(stall_time),
      progress_(stall_progress),
      start_x_(world.start_x),
      start_y_(world.start_y),
      square_(world.exit_half_size > 0.0),
      best_g_(GoalMeasure(start)),
      best_z_(start.body_position[2]),
      since_(start.time) {}

double StallRule::GoalMeasure(const SensorFrame& frame) const {
  const auto& p = frame.body_position;
  if (!square_) return p[0];
  return std::max(std::abs(p[0] - start_x_), std::abs(p[1] - start_y_));
}

std::string StallRule::Check(const SensorFrame& frame) {
  if (time_ <= 0.0) return "";
  if (const double g = GoalMeasure(frame); g >= best_g_ + progress_) {
    best_g_ = g;
    since_ = frame.time;
  }
  if (const double z = frame.body_position[2]; z >= best_z_ + progress_) {
    best_z_ = z;
    since_ = frame.time;
  }
  if (frame.time - since_ < time_) return "";
  return "stalled: no progress of " + FormatNumber(progress_) + " m for " + FormatNumber(time_) +
         " s";
}

}  // namespace sarnwalk::experiment
