#pragma once
// The dead-band rule (`reflex.rule = dead-band`, what `auto` gives the SARN models): the paper's
// searching and elevation neurons (Dasgupta et al. 2015 section 4.2, eq. 7) fed by the raw contact
// through a dead band, with thresholds before they act. Silent on flat ground, unlike the two
// original rules (the flat-walking behaviour test). Shared pieces: reflex_leg.h.
//
//   S(t) = S(t-1) + max( Delta(t) - d0, 0)   in stance   (searching neuron, linear, self-weight 1)
//   E(t) = E(t-1) + max(-Delta(t) - d0, 0)   in swing    (elevation neuron, linear, self-weight 1)
//   E_prev = E at the end of the previous swing
//   d0: the small prediction error of normal walking stays below it and does not accumulate.
//
// searching (stance):  a = max(S - theta_s, 0),  CTr = h min(g_ctr a, max_ctr),
//                      FTi = h min(g_fti a, max_fti),  h = hind_gain on the hind legs:
//                      the leg is pushed down and the tibia extended until the foot finds ground;
//                      theta_s (own addition) keeps the searching as quiet as the elevation.
// elevation (swing):   elevating = E > theta_e  or  (memory and E_prev > theta_e);
//                      while elevating CTr = -elevate_ctr (lifted higher), FTi = +elevate_fti
//                      (tibia extended to reach over the obstacle).
//                      memory (own addition): a swing lasts only ~8-18 ticks and E crosses theta_e
//                      in its last ticks when the foot hits a face, too late to act in that swing.
// max_ctr and max_fti cap the two original rules too (the original controller had only the joint
// range). The measurements behind the defaults: docs/reflexes.md.
#include <algorithm>
#include <array>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/control/signals.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

struct DeadBandParams {
  double d0 = 0.5;  // dead band, error below it does not accumulate (key dead_band)
  // searching gains and limits; the rough course has stronger ones (its defaults,
  // sim/course_registry.cc)
  double search_ctr_gain = 1.0;    // g_ctr, deg per unit of a
  double search_fti_gain = 1.0;    // g_fti, deg per unit of a
  double search_ctr_max = 30.0;    // max_ctr, deg (every rule)
  double search_fti_max = 40.0;    // max_fti, deg (every rule)
  double search_threshold = 2.0;   // theta_s
  double hind_gain = 0.7;          // h
  double elevate_threshold = 1.0;  // theta_e
  double elevate_ctr = 20.0;       // deg the CTr range is raised while elevating
  double elevate_fti = 60.0;       // deg the tibia is extended while elevating
  bool elevate_memory = true;      // E_prev > theta_e lifts the whole next swing

  SearchLimits limits() const { return {search_ctr_max, search_fti_max}; }

  template <class V>
  void Visit(V& v) {
    v("dead_band", d0, {.lo = 0.0, .hi = 1.0, .doc = "error below it does not accumulate"});
    v("search_ctr_gain", search_ctr_gain,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 100.0,
       .doc = "CTr searching offset per unit accumulated error"});
    v("search_fti_gain", search_fti_gain,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 100.0,
       .doc = "FTi searching offset per unit accumulated error"});
    v("search_ctr_max", search_ctr_max,
      {.unit = "deg", .lo = 0.0, .hi = 90.0, .doc = "largest CTr searching offset"});
    v("search_fti_max", search_fti_max,
      {.unit = "deg", .lo = 0.0, .hi = 110.0, .doc = "largest FTi searching offset"});
    v("search_threshold", search_threshold,
      {.lo = 0.0, .hi = 1000.0, .doc = "accumulated stance error that starts searching"});
    v("hind_gain", hind_gain, {.lo = 0.0, .hi = 2.0, .doc = "factor on the hind legs' offsets"});
    v("elevate_threshold", elevate_threshold,
      {.lo = 0.0, .hi = 1000.0, .doc = "accumulated swing error that lifts the leg"});
    v("elevate_ctr", elevate_ctr,
      {.unit = "deg", .lo = 0.0, .hi = 90.0, .doc = "CTr lift while elevating"});
    v("elevate_fti", elevate_fti,
      {.unit = "deg", .lo = 0.0, .hi = 110.0, .doc = "FTi extension while elevating"});
    v("elevate_memory", elevate_memory,
      {.doc = "own addition: a swing whose E crossed the threshold "
              "lifts the leg for the whole next swing"});
  }
};

class DeadBandRule {
 public:
  struct LegState {
    double elevate_prev = 0;  // E_prev
  };

  DeadBandRule() = default;
  explicit DeadBandRule(const DeadBandParams& p) : p_(p) {}

  const DeadBandParams& params() const { return p_; }
  const LegState& leg(Leg leg) const { return legs_[leg]; }
  void Reset() { legs_ = {}; }

  // at the first tick of a swing, before the shared resets: E_prev = E.
  void StartSwing(Leg leg, const LegReflexState& s) { legs_[leg].elevate_prev = s.elevate; }
  // S (stance) or E (swing) from s.delta.
  void Accumulate(Leg /*leg*/, double /*rf*/, double /*fc*/, LegReflexState& s) const {
    if (s.swing) {
      s.elevate += std::max(-s.delta - p_.d0, 0.0);
    } else {
      s.search += std::max(s.delta - p_.d0, 0.0);
    }
  }
  // the searching offsets of a stance leg.
  void Search(Leg leg, const LegReflexState& s, neural::LegAdaptation& out) const {
    const double a = std::max(s.search - p_.search_threshold, 0.0);
    SetSearchOffsets({p_.search_ctr_gain, p_.search_fti_gain, p_.hind_gain}, p_.limits(), leg, a,
                     out);
  }
  // in swing: s.elevating and the elevation offsets.
  void Elevate(Leg leg, LegReflexState& s, neural::LegAdaptation& out) const {
    if (!s.swing) return;
    s.elevating = s.elevate > p_.elevate_threshold ||
                  (p_.elevate_memory && legs_[leg].elevate_prev > p_.elevate_threshold);
    if (s.elevating) {
      out.ctr_offset_deg[leg] = -p_.elevate_ctr;
      out.fti_offset_deg[leg] = p_.elevate_fti;
    }
  }

 private:
  DeadBandParams p_;
  std::array<LegState, kNumLegs> legs_{};
};

// the rule's own per-leg state, recorded per tick (signals.h; the shared S and E are the
// controller's columns).
inline constexpr Signal<DeadBandRule> kDeadBandSignals[] = {
    {.name = "rule_elevate_prev",
     .meaning = "dead-band rule: E at the end of the previous swing (the elevation memory)",
     .symbol = "E_prev",
     .read = [](const DeadBandRule& r,
                int leg) { return r.leg(static_cast<Leg>(leg)).elevate_prev; },
     .index_names = kPerLeg},
};
inline std::span<const Signal<DeadBandRule>> RuleSignals(const DeadBandRule&) {
  return kDeadBandSignals;
}

}  // namespace sarnwalk::control
