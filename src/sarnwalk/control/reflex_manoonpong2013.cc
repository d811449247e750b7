#include "sarnwalk/control/reflex_manoonpong2013.h"

#include <algorithm>
#include <cmath>

#include "sarnwalk/forward_model/adaptive_neuron.h"

namespace sarnwalk::control {

void OriginalSearchOffsets(const Manoonpong2013Params& p, const SearchLimits& limits, Leg leg,
                           double a, neural::LegAdaptation& out) {
  SetSearchOffsets({p.an_ctr_gain, p.an_fti_gain, p.an_hind_factor}, limits, leg, a, out);
}

void OriginalElevator(const Manoonpong2013Params& p, Leg leg, LegReflexState& s,
                      neural::LegAdaptation& out) {
  s.elevating = s.elevate > p.an_elevate_threshold;
  if (s.elevating) {
    out.elevator[leg] = true;
    out.ctr_offset_deg[leg] = out.fti_offset_deg[leg] = 0.0;
  }
  out.elevator_ctr_cmd = p.an_elevator_ctr_cmd;
  out.elevator_fti_cmd = p.an_elevator_fti_cmd;
}

void Manoonpong2013Rule::Accumulate(Leg leg, double rf, double fc, LegReflexState& s) {
  double& f = legs_[leg].foot_signal;
  f = forward_model::LowPassFootSignal(f, fc, p_.an_foot_filter);
  const double e = 2.0 * rf - (1.0 - f);  // f - o_f
  if (!s.swing) s.search += std::fabs(e);
  if (e < 0) {
    s.elevate += -e;
  } else if (e > 0) {
    s.elevate = 0;
  }
}

}  // namespace sarnwalk::control
