#include "sarnwalk/control/gap_crossing.h"

#include <algorithm>

namespace sarnwalk::control {
namespace {

// the tilt at counter value k (k >= 1; k is set back to 0 past t_reset).
double Tilt(const GapParams& p, GapState& s) {
  if (s.counter > p.t_reset) {
    s.counter = 0;
    return 0;
  }
  if (s.counter > p.t_down) return 0;
  if (s.counter > p.t_up) return -p.down_bj;
  return std::min(p.bj_gain * s.signal, p.bj_max);
}

}  // namespace

double StepGapCrossing(const GapParams& p, const std::array<LegReflexState, kNumLegs>& legs,
                       GapState& s, neural::LegAdaptation& out) {
  s.signal = 0.5 * (legs[kR0].search_peak_prev + legs[kL0].search_peak_prev);
  const bool above = s.signal > p.threshold;
  if (!above && s.counter == 0) return 0;  // no crossing under way
  if (above || p.timeout == "every-tick") ++s.counter;
  const double bj = Tilt(p, s);
  for (Leg leg : {kR0, kL0}) {
    const double e = legs[leg].search_peak_prev;
    out.tc_offset_deg[leg] = std::min(p.tc_gain * e, p.tc_max);
    out.fti_offset_deg[leg] = std::min(p.fti_gain * e, p.fti_max);
  }
  return bj;
}

}  // namespace sarnwalk::control
