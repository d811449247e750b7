#include "sarnwalk/control/climbing.h"

#include <algorithm>

namespace sarnwalk::control {

double StepClimbing(const ClimbParams& p, const ReflexInput& in, ClimbState& s) {
  const double range = std::max(in.front_range[0], in.front_range[1]);
  s.n0 = p.lowpass * s.n0 + (1 - p.lowpass) * range;
  const bool front_lost = in.fc[kR0] < 0.5 && in.fc[kL0] < 0.5 && s.n0 < 0.1;  // n1
  s.n4 = p.lowpass * s.n4 - (1 - p.lowpass) * (front_lost ? 1.0 : 0.0);
  return std::min(p.up_gain * s.n0, p.up_max) + p.down_max * s.n4;
}

}  // namespace sarnwalk::control
