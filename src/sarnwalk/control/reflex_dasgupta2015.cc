#include "sarnwalk/control/reflex_dasgupta2015.h"

#include <algorithm>
#include <cmath>

#include "sarnwalk/forward_model/adaptive_neuron.h"

namespace sarnwalk::control {

Dasgupta2015Rule::Dasgupta2015Rule(const Dasgupta2015Params& p,
                                   const Manoonpong2013Params& original, const SearchLimits& limits,
                                   double mi)
    : p_(p),
      original_(original),
      limits_(limits),
      mi_(mi),
      kp_(10.0 + std::exp(11.0 * mi)),
      kid_(0.5 + std::exp(11.0 * mi)) {}

void Dasgupta2015Rule::Accumulate(Leg leg, double rf, double fc, LegReflexState& s) {
  LegState& own = legs_[leg];
  const double a = original_.an_foot_filter;
  own.foot_signal = forward_model::LowPassFootSignal(own.foot_signal, fc, a);
  own.predicted_signal = forward_model::LowPassFootSignal(own.predicted_signal, rf, a);
  const double e = own.foot_signal - own.predicted_signal;
  const double before = own.error_lp;
  own.error_lp = p_.rc_error_lowpass * before + (1.0 - p_.rc_error_lowpass) * e;
  if (s.swing) {
    s.elevate = own.error_lp < p_.rc_elevate_below ? s.elevate + std::fabs(own.error_lp) : 0.0;
  } else {
    s.elevate = 0;
    Pid(own, before, s);
  }
}

void Dasgupta2015Rule::Pid(LegState& own, double before, LegReflexState& s) const {
  const double magnitude = std::fabs(own.error_lp);
  if (magnitude > p_.rc_search_threshold) {
    own.error_sum += magnitude;
    s.search = std::min(kp_ * magnitude + kid_ * own.error_sum + kid_ * (own.error_lp - before),
                        p_.rc_search_max);
  } else {
    s.search = 0;
  }
}

}  // namespace sarnwalk::control
