#include "sarnwalk/neural/pcpg.h"

#include <algorithm>

namespace sarnwalk::neural {

double Step(const PcpgParams& p, PcpgState& s, double o) {
  const int sign = o >= p.threshold ? 1 : -1;
  if (sign == 1) {
    if (s.sign == -1 && s.down > 0) s.delta_down = s.down;  // rising edge
    ++s.up;
    s.down = 0;
  } else {
    if (s.sign == 1 && s.up > 0) s.delta_up = s.up;  // falling edge
    ++s.down;
    s.up = 0;
  }
  s.sign = sign;
  const double y = sign == 1 ? 2.0 * s.up / s.delta_up - 1.0 : 1.0 - 2.0 * s.down / s.delta_down;
  s.output = std::clamp(y, -1.0, 1.0);
  return s.output;
}

}  // namespace sarnwalk::neural
