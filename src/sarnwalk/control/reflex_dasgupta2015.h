#pragma once
// The dasgupta2015 rule (`reflex.rule = dasgupta2015`): the error path of the authors' reservoir
// controller for this paper, in the units of manoonpong2013, whose foot filter, offset mapping and
// elevator it uses unchanged (reflex_manoonpong2013.h, the `an_*` keys). Shared pieces:
// reflex_leg.h.
//
//   f(t) as in manoonpong2013;  p(t) = a (1 - 2 RF(t)) + (1 - a) p(t-1): the prediction through
//     the same low-pass (the authors' network learned f itself; the SARN models predict the
//     contact, eq. 7, so the filter is applied to the prediction);  e = f - p = 2 LP(Delta)
//   ebar(t) = l ebar(t-1) + (1 - l) e(t),  l = rc_error_lowpass = 0.95
//   stance, |ebar| > rc_search_threshold = 0.45:  I += |ebar|,
//     A = min(kp |ebar| + ki I + kd (ebar(t) - ebar(t-1)), rc_search_max = 500),
//     kp = 10 + exp(11 MI), ki = kd = 0.5 + exp(11 MI)   (MI of the CPG, given at construction)
//   stance, |ebar| <= rc_search_threshold:  A = 0 (I kept)
//   swing:  E += |ebar| while ebar < rc_elevate_below = 0.35, else E = 0;  stance: E = 0
//   first tick of a swing: A_prev = A of the last stance tick, I = 0 (A sits in S's place, so
//     the shared resets clear it)
//   offsets (stance): the original mapping with a = (A_prev / rc_prev_scale) A, rc_prev_scale =
//     the original's max_scale = 100
//   elevator: the original elevator on E (E > an_elevate_threshold)
// With the SARN models on flat ground its searching is silent but its elevator is not
// (docs/reflexes.md). In gap mode the crossing reads the peak of A, which has other units than S:
// the gap parameters would need other values.
#include <algorithm>
#include <array>
#include <cmath>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/control/reflex_manoonpong2013.h"
#include "sarnwalk/control/signals.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

struct Dasgupta2015Params {
  double rc_error_lowpass = 0.95;     // l, weight of the old value in ebar
  double rc_search_threshold = 0.45;  // |ebar| above it drives A
  double rc_search_max = 500.0;       // largest A
  double rc_prev_scale = 100.0;       // A_prev / this scales the offsets (max_scale)
  double rc_elevate_below = 0.35;     // ebar below it accumulates into E in swing

  template <class V>
  void Visit(V& v) {
    v("rc_error_lowpass", rc_error_lowpass,
      {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "dasgupta2015: low-pass factor of the error"});
    v("rc_search_threshold", rc_search_threshold,
      {.lo = 0.0, .hi = 2.0, .doc = "dasgupta2015: |low-passed error| that drives searching"});
    v("rc_search_max", rc_search_max,
      {.lo = 0.0, .hi = 1e6, .doc = "dasgupta2015: largest searching value A"});
    v("rc_prev_scale", rc_prev_scale,
      {.lo = 0.0,
       .hi = 1e6,
       .lo_open = true,
       .doc = "dasgupta2015: the previous step's A is divided by it to scale the offsets"});
    v("rc_elevate_below", rc_elevate_below,
      {.lo = -2.0,
       .hi = 2.0,
       .doc = "dasgupta2015: low-passed error below it accumulates in swing"});
  }
};

class Dasgupta2015Rule {
 public:
  struct LegState {
    double foot_signal = -1;       // f (-1 = contact)
    double predicted_signal = -1;  // p
    double error_lp = 0;           // ebar
    double error_sum = 0;          // I
    double search_prev = 0;        // A_prev
  };

  // `original`: the foot filter, mapping and elevator; `mi`: the CPG's MI (the PID gains).
  Dasgupta2015Rule(const Dasgupta2015Params& p, const Manoonpong2013Params& original,
                   const SearchLimits& limits, double mi);

  const Dasgupta2015Params& params() const { return p_; }
  double mi() const { return mi_; }
  // a new MI (a gait switch): the PID gains follow it; the accumulators are kept.
  void SetMi(double mi);
  const LegState& leg(Leg leg) const { return legs_[leg]; }
  void Reset() { legs_ = {}; }

  // at the first tick of a swing, before the shared resets: A_prev = A, I = 0.
  void StartSwing(Leg leg, const LegReflexState& s) {
    legs_[leg].search_prev = s.search;
    legs_[leg].error_sum = 0;
  }
  // f, p, ebar, then A (stance) or E (swing).
  void Accumulate(Leg leg, double rf, double fc, LegReflexState& s) {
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
  // the original offsets with a = (A_prev / rc_prev_scale) A.
  void Search(Leg leg, const LegReflexState& s, neural::LegAdaptation& out) const {
    OriginalSearchOffsets(original_, limits_, leg,
                          legs_[leg].search_prev / p_.rc_prev_scale * s.search, out);
  }
  // the original elevator.
  void Elevate(Leg leg, LegReflexState& s, neural::LegAdaptation& out) const {
    OriginalElevator(original_, leg, s, out);
  }

 private:
  // A in stance from ebar now and `before`, the tick before.
  void Pid(LegState& own, double before, LegReflexState& s) const {
    const double magnitude = std::fabs(own.error_lp);
    if (magnitude > p_.rc_search_threshold) {
      own.error_sum += magnitude;
      s.search = std::min(kp_ * magnitude + kid_ * own.error_sum + kid_ * (own.error_lp - before),
                          p_.rc_search_max);
    } else {
      s.search = 0;
    }
  }

  Dasgupta2015Params p_;
  Manoonpong2013Params original_;
  SearchLimits limits_;
  double mi_;
  double kp_ = 0, kid_ = 0;  // kp, ki = kd
  std::array<LegState, kNumLegs> legs_{};
};

// the rule's own per-leg state, recorded per tick (signals.h; its value A is the controller's
// `search` column).
using D15 = Dasgupta2015Rule;
inline constexpr Signal<D15> kDasgupta2015Signals[] = {
    {.name = "rule_foot_signal",
     .meaning = "dasgupta2015 rule: the low-passed foot signal f (-1 = contact, +1 = none)",
     .symbol = "f",
     .read = [](const D15& r, int leg) { return r.leg(static_cast<Leg>(leg)).foot_signal; },
     .index_names = kPerLeg},
    {.name = "rule_predicted_signal",
     .meaning = "dasgupta2015 rule: the prediction through the same low-pass, p",
     .symbol = "p",
     .read = [](const D15& r, int leg) { return r.leg(static_cast<Leg>(leg)).predicted_signal; },
     .index_names = kPerLeg},
    {.name = "rule_error_lp",
     .meaning = "dasgupta2015 rule: the low-passed error ebar of e = f - p",
     .symbol = "ebar",
     .read = [](const D15& r, int leg) { return r.leg(static_cast<Leg>(leg)).error_lp; },
     .index_names = kPerLeg},
    {.name = "rule_error_sum",
     .meaning = "dasgupta2015 rule: the sum I of |ebar| over the stance (the PID's integral)",
     .symbol = "I",
     .read = [](const D15& r, int leg) { return r.leg(static_cast<Leg>(leg)).error_sum; },
     .index_names = kPerLeg},
    {.name = "rule_search_prev",
     .meaning = "dasgupta2015 rule: A at the last tick of the previous stance (scales the offsets)",
     .symbol = "A_prev",
     .read = [](const D15& r, int leg) { return r.leg(static_cast<Leg>(leg)).search_prev; },
     .index_names = kPerLeg},
};
inline std::span<const Signal<D15>> RuleSignals(const D15&) { return kDasgupta2015Signals; }

}  // namespace sarnwalk::control
