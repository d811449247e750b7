#include "sarnwalk/experiment/trial_rules.h"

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

}  // namespace sarnwalk::experiment
