#include "sarnwalk/neural/cpg.h"

#include <cmath>

namespace sarnwalk::neural {

CpgState InitialCpgState(const CpgParams& p) { return {p.initial_output, p.initial_output}; }

void Step(const CpgParams& p, CpgState& s) {
  const double w12 = p.w_cross + p.mi;
  const double w21 = -(p.w_cross + p.mi);
  const double a1 = p.w_self * s.o1 + w12 * s.o2 + p.bias;
  const double a2 = p.w_self * s.o2 + w21 * s.o1 + p.bias;
  s.o1 = std::tanh(a1);
  s.o2 = std::tanh(a2);
}

}  // namespace sarnwalk::neural
