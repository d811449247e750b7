#include "sarnwalk/neural/vrn.h"

#include <cmath>

namespace sarnwalk::neural {

void Step(VrnState& s, double y11, double direction) {
  const double x = s.x, u = s.u;
  const double h1 = s.h1, h2 = s.h2, h3 = s.h3, h4 = s.h4;
  s.v = std::tanh(0.5 * (h1 + h2 - h3 - h4));
  s.h1 = std::tanh(kVrnWeight * (x + u) + kVrnBias);
  s.h2 = std::tanh(-kVrnWeight * (x + u) + kVrnBias);
  s.h3 = std::tanh(kVrnWeight * (x - u) + kVrnBias);
  s.h4 = std::tanh(kVrnWeight * (-x + u) + kVrnBias);
  s.x = std::tanh(1.75 * y11);
  s.u = std::tanh(5.0 * direction);
}

}  // namespace sarnwalk::neural
