#include "sarnwalk/control/reflex_dasgupta2015.h"

#include <cmath>

namespace sarnwalk::control {

Dasgupta2015Rule::Dasgupta2015Rule(const Dasgupta2015Params& p,
                                   const Manoonpong2013Params& original, const SearchLimits& limits,
                                   double mi)
    : p_(p),
      original_(original),
      limits_(limits),
      mi_(mi) {
  SetMi(mi);
}

void Dasgupta2015Rule::SetMi(double mi) {
  mi_ = mi;
  kp_ = 10.0 + std::exp(11.0 * mi);
  kid_ = 0.5 + std::exp(11.0 * mi);
}

}  // namespace sarnwalk::control
