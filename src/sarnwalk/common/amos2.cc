#include "sarnwalk/common/amos2.h"

#include <cmath>
#include <limits>
#include <string>

#include "sarnwalk/common/error.h"

namespace sarnwalk {
namespace {

template <size_t N, class Names>
void CheckRange(const std::array<double, N>& values, const char* what, const Names& names,
                double lo, double hi) {
  for (size_t i = 0; i < N; ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || v < lo || v > hi) {
      const std::string range = std::isfinite(lo) ? "in [" + FormatNumber(lo) + ", " +
                                                        FormatNumber(hi) + "]"
                                                  : std::string("finite");
      throw UserError(std::string("sensor ") + what + " " + std::string(names[i]) + " must be " +
                      range + ", got " + (std::isnan(v) ? std::string("nan") : FormatNumber(v)));
    }
  }
}

}  // namespace

void CheckSensorFrame(const SensorFrame& f) {
  static constexpr std::array<std::string_view, 2> kRangeNames = {"FR_us", "FL_us"};
  // joint angles may overshoot +-1 slightly at the soft joint limits: only finiteness is required
  const double inf = std::numeric_limits<double>::infinity();
  CheckRange(f.joint_angle, "joint_angle", kMotorNames, -inf, inf);
  CheckRange(f.foot_contact, "foot_contact", kLegNames, 0.0, 1.0);
  CheckRange(f.front_range, "front_range", kRangeNames, 0.0, 1.0);
  CheckRange(f.leg_ir, "leg_ir", kLegNames, 0.0, 1.0);
  CheckRange(f.trunk_contact, "trunk_contact", kTrunkNames, 0.0, 1.0);
}

}  // namespace sarnwalk
