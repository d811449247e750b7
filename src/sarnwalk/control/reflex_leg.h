#pragma once
// What every reflex rule shares, leg by leg: the input of one tick, the phase test, the
// accumulators S and E with their resets at the start of a swing, and the capped searching
// offsets. The rules themselves: reflex_dead_band.h, reflex_manoonpong2013.h,
// reflex_dasgupta2015.h; how one tick runs them: reflexes.h.
//
// Per leg and tick, with the forward model's expected contact RF and the real contact FC (both in
// [0, 1], 1 = ground contact) of the tick the CTr efference copy m_C belongs to:
//   Delta(t) = RF(t) - FC(t)                                               (eq. 7)
//   phase: stance while m_C = -1, swing otherwise (one test for every rule; the original
//          controllers reset at m_C > -0.7 or on a falling CTr signal)
//   first tick of a swing: S_peak_prev = S_peak (the largest S of the stance that ended),
//          S = E = S_peak = 0 (a rule keeps what it needs of the ended step first)
//   every stance tick, after the rule's accumulation: S_peak = max(S_peak, S)
// Searching offsets of a stance leg from a rule's drive a (deg, + = leg down / tibia extended):
//   CTr = h min(g_ctr a, max_ctr),  FTi = h min(g_fti a, max_fti)
//   h = the rule's factor on the hind legs, 1 on the front and middle legs.
#include <algorithm>
#include <array>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

using LegValues = std::array<double, kNumLegs>;

// the sensors and efference copies of one tick.
struct ReflexInput {
  LegValues rf{};                       // RF, the forward models' expected contact, [0, 1]
  LegValues fc{};                       // FC, the real contact, [0, 1]
  LegValues ctr_premotor{};             // m_C, the CTr efference copies RF was predicted from
  std::array<double, 2> front_range{};  // range sensors right, left (1 = near; climbing.h)
  double pitch = 0;                     // body pitch, rad (+ = nose up; climbing.h leveling)
};

// the accumulators of one leg that every rule keeps (a rule's own state is in its unit).
struct LegReflexState {
  bool swing = false;           // phase of the last tick
  double delta = 0;             // Delta(t), eq. 7
  double search = 0;            // S(t), the searching neuron (dasgupta2015: its value A)
  double elevate = 0;           // E(t), the elevation neuron
  double search_peak = 0;       // S_peak, the largest S of the current stance
  double search_peak_prev = 0;  // S_peak_prev, the largest S of the previous stance
  bool elevating = false;       // the rule's elevation acted in the current or last swing
};

// the phase test: swing while the CTr efference copy is above -1.
inline bool InSwing(double ctr_premotor) { return ctr_premotor > -1.0; }

// the shared resets at the first tick of a swing.
inline void StartSwing(LegReflexState& s) {
  s.search_peak_prev = s.search_peak;
  s.search_peak = 0;
  s.search = 0;
  s.elevate = 0;
}

// max_ctr and max_fti, deg.
struct SearchLimits {
  double ctr_max = 0;
  double fti_max = 0;
};

// g_ctr and g_fti (deg per unit drive) and h.
struct SearchGains {
  double ctr = 0;
  double fti = 0;
  double hind = 1;
};

// the searching offsets of stance leg `leg` for drive `a` (above).
inline void SetSearchOffsets(const SearchGains& g, const SearchLimits& limits, Leg leg, double a,
                             neural::LegAdaptation& out) {
  const double h = LegPosition(leg) == 2 ? g.hind : 1.0;
  out.ctr_offset_deg[leg] = h * std::min(g.ctr * a, limits.ctr_max);
  out.fti_offset_deg[leg] = h * std::min(g.fti * a, limits.fti_max);
}

}  // namespace sarnwalk::control
