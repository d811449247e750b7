#include "sarnwalk/neural/psn.h"

#include <cmath>

namespace sarnwalk::neural {

void Step(PsnState& s, double p1, double p2, double i2) {
  const auto& y = s.y;
  std::array<double, 12> a;
  a[0] = -i2 + 1.0;
  a[1] = i2;
  a[2] = 0.5 * p1 - 5.0 * y[0];
  a[3] = 0.5 * p2 - 5.0 * y[1];
  a[4] = 0.5 * p2 - 5.0 * y[0];
  a[5] = 0.5 * p1 - 5.0 * y[1];
  a[6] = 0.5 * y[2] + 0.5;
  a[7] = 0.5 * y[3] + 0.5;
  a[8] = 0.5 * y[4] + 0.5;
  a[9] = 0.5 * y[5] + 0.5;
  a[10] = 3.0 * y[6] + 3.0 * y[7] - 1.35;
  a[11] = 3.0 * y[8] + 3.0 * y[9] - 1.35;
  for (int i = 0; i < 12; ++i) s.y[i] = std::tanh(a[i]);
}

}  // namespace sarnwalk::neural
