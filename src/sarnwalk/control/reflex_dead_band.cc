#include "sarnwalk/control/reflex_dead_band.h"

#include <algorithm>

namespace sarnwalk::control {

void DeadBandRule::Accumulate(Leg /*leg*/, double /*rf*/, double /*fc*/, LegReflexState& s) {
  if (s.swing) {
    s.elevate += std::max(-s.delta - p_.d0, 0.0);
  } else {
    s.search += std::max(s.delta - p_.d0, 0.0);
  }
}

void DeadBandRule::Search(Leg leg, const LegReflexState& s, neural::LegAdaptation& out) const {
  const double a = std::max(s.search - p_.search_threshold, 0.0);
  SetSearchOffsets({p_.search_ctr_gain, p_.search_fti_gain, p_.hind_gain}, p_.limits(), leg, a,
                   out);
}

void DeadBandRule::Elevate(Leg leg, LegReflexState& s, neural::LegAdaptation& out) const {
  if (!s.swing) return;
  s.elevating = s.elevate > p_.elevate_threshold ||
                (p_.elevate_memory && legs_[leg].elevate_prev > p_.elevate_threshold);
  if (s.elevating) {
    out.ctr_offset_deg[leg] = -p_.elevate_ctr;
    out.fti_offset_deg[leg] = p_.elevate_fti;
  }
}

}  // namespace sarnwalk::control
