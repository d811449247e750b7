#pragma once
// The manoonpong2013 rule (`reflex.rule = manoonpong2013`, what `auto` gives the adaptive-neuron
// models): the error path of the controller those models come from (Manoonpong et al. 2013, its
// reduced-reflex path), in that controller's units e = f - o_f in [-2, 2]. Shared pieces:
// reflex_leg.h.
//
//   f(t) = a (1 - 2 FC(t)) + (1 - a) f(t-1)   the low-passed foot signal, -1 = contact; a =
//                                             an_foot_filter, the model's own preprocessing
//                                             (forward_model::LowPassFootSignal)
//   e(t) = 2 RF(t) - (1 - f(t))               (= f - o_f with RF = (1 - o_f) / 2)
//   S(t) = S(t-1) + |e(t)|                    in stance (no dead band, no threshold)
//   E(t) = E(t-1) + |e(t)| while e < 0,  E = 0 while e > 0   (in either phase)
//   S and E are reset at the start of every swing (reflex_leg.h).
//
// The original controller's mapping and elevator, written once here and shared with dasgupta2015:
//   offsets (stance) for drive a (here a = max(S - an_search_threshold, 0); the threshold is an
//     own addition, 0 by default, which gives the original a = S; the calibration protocol sets
//     it, experiment/calibration.h):  CTr = h min(g_ctr a, max_ctr),
//     FTi = h min(g_fti a, max_fti),  g_ctr = an_ctr_gain = 115/230 deg, g_fti = an_fti_gain =
//     110/230 deg, h = an_hind_factor = 230/270 (the original's max_c_offset + 40 on the hind
//     legs); max_ctr, max_fti are the dead-band rule's caps (the original had only the joint
//     range).
//   elevator (either phase): while E > an_elevate_threshold = 0.7 (the original's simulation value)
//     the leg gets CTr command an_elevator_ctr_cmd = 1 (fully up) and FTi command
//     an_elevator_fti_cmd = 0.8, its TC motor keeps its previous command
//     (neural::LegAdaptation::elevator) and its offsets are 0; no elevation memory.
// With the filter's lag E passes 0.7 after nearly every lift-off (the foot signal still says
// "contact" once the model says "swing"), so this elevator acts in most swings on flat ground.
#include <algorithm>
#include <array>
#include <cmath>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/control/signals.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

// the original controller's constants (also read by dasgupta2015).
struct Manoonpong2013Params {
  double an_foot_filter = 0.2;            // a, weight of the new contact in f
  double an_ctr_gain = 115.0 / 230.0;     // g_ctr, deg CTr per unit of a
  double an_fti_gain = 110.0 / 230.0;     // g_fti, deg FTi per unit of a
  double an_hind_factor = 230.0 / 270.0;  // h
  double an_elevate_threshold = 0.7;      // E above it starts the elevator
  double an_search_threshold = 0.0;       // S above it drives the searching (own addition)
  double an_elevator_ctr_cmd = 1.0;       // normalized CTr command of the elevator
  double an_elevator_fti_cmd = 0.8;       // normalized FTi command of the elevator

  template <class V>
  void Visit(V& v) {
    v("an_foot_filter", an_foot_filter,
      {.lo = 0.0,
       .hi = 1.0,
       .lo_open = true,
       .doc = "manoonpong2013: low-pass weight of the new contact"});
    v("an_ctr_gain", an_ctr_gain,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 100.0,
       .doc = "manoonpong2013: CTr offset per unit accumulated |e|"});
    v("an_fti_gain", an_fti_gain,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 100.0,
       .doc = "manoonpong2013: FTi offset per unit accumulated |e|"});
    v("an_hind_factor", an_hind_factor,
      {.lo = 0.0, .hi = 2.0, .doc = "manoonpong2013: factor on the hind legs' offsets"});
    v("an_elevate_threshold", an_elevate_threshold,
      {.lo = 0.0,
       .hi = 1000.0,
       .doc = "manoonpong2013: accumulated |e| of early contact that lifts the leg"});
    v("an_search_threshold", an_search_threshold,
      {.lo = 0.0,
       .hi = 1000.0,
       .doc = "manoonpong2013: accumulated stance |e| that starts searching (own addition, 0 = "
              "the original)"});
    v("an_elevator_ctr_cmd", an_elevator_ctr_cmd,
      {.lo = -1.0, .hi = 1.0, .doc = "manoonpong2013: CTr command of the elevator (1 = fully up)"});
    v("an_elevator_fti_cmd", an_elevator_fti_cmd,
      {.lo = -1.0, .hi = 1.0, .doc = "manoonpong2013: FTi command of the elevator"});
  }
};

// the original controller's searching offsets of stance leg `leg` for drive `a` (above).
inline void OriginalSearchOffsets(const Manoonpong2013Params& p, const SearchLimits& limits,
                                  Leg leg, double a, neural::LegAdaptation& out) {
  SetSearchOffsets({p.an_ctr_gain, p.an_fti_gain, p.an_hind_factor}, limits, leg, a, out);
}

// the original elevator (above): sets s.elevating and, while E > an_elevate_threshold, the
// leg's elevator command.
inline void OriginalElevator(const Manoonpong2013Params& p, Leg leg, LegReflexState& s,
                             neural::LegAdaptation& out) {
  s.elevating = s.elevate > p.an_elevate_threshold;
  if (s.elevating) {
    out.elevator[leg] = true;
    out.ctr_offset_deg[leg] = out.fti_offset_deg[leg] = 0.0;
  }
  out.elevator_ctr_cmd = p.an_elevator_ctr_cmd;
  out.elevator_fti_cmd = p.an_elevator_fti_cmd;
}

class Manoonpong2013Rule {
 public:
  struct LegState {
    double foot_signal = -1;  // f (-1 = contact)
  };

  Manoonpong2013Rule(const Manoonpong2013Params& p, const SearchLimits& limits)
      : p_(p), limits_(limits) {}

  const Manoonpong2013Params& params() const { return p_; }
  const SearchLimits& limits() const { return limits_; }
  const LegState& leg(Leg leg) const { return legs_[leg]; }
  void Reset() { legs_ = {}; }

  // nothing of the ended step is kept.
  void StartSwing(Leg /*leg*/, const LegReflexState& /*s*/) {}
  // f, then S (stance) and E from e.
  void Accumulate(Leg leg, double rf, double fc, LegReflexState& s) {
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
  // the original offsets with a = S.
  void Search(Leg leg, const LegReflexState& s, neural::LegAdaptation& out) const {
    OriginalSearchOffsets(p_, limits_, leg, std::max(s.search - p_.an_search_threshold, 0.0), out);
  }
  // the original elevator.
  void Elevate(Leg leg, LegReflexState& s, neural::LegAdaptation& out) const {
    OriginalElevator(p_, leg, s, out);
  }

 private:
  Manoonpong2013Params p_;
  SearchLimits limits_;
  std::array<LegState, kNumLegs> legs_{};
};

// the rule's own per-leg state, recorded per tick (signals.h).
inline constexpr Signal<Manoonpong2013Rule> kManoonpong2013Signals[] = {
    {.name = "rule_foot_signal",
     .meaning = "manoonpong2013 rule: the low-passed foot signal f (-1 = contact, +1 = none)",
     .symbol = "f",
     .read = [](const Manoonpong2013Rule& r,
                int leg) { return r.leg(static_cast<Leg>(leg)).foot_signal; },
     .index_names = kPerLeg},
};
inline std::span<const Signal<Manoonpong2013Rule>> RuleSignals(const Manoonpong2013Rule&) {
  return kManoonpong2013Signals;
}

}  // namespace sarnwalk::control
