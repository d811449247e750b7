#pragma once
// Gap crossing (backbone mode `gap`, Dasgupta et al. 2015 Fig. 7): when the front feet find no
// ground at the end of a stance, the backbone tilts up over the gap and the front legs reach
// further, then time-outs bring the body back.
//
//   G = (S_peak_prev(R0) + S_peak_prev(L0)) / 2   (the largest S of each front leg's previous
//                                                  stance, reflex_leg.h)
//   a counter k (0 = no crossing under way) advances by one in every tick with G > theta_gap
//   and holds its value in the other ticks (timeout = above-threshold, the original gap
//   controller's counter); with timeout = every-tick it advances in every tick once it is above
//   0. After the advance, while k > 0:
//     k <= t_up:              backbone = normal + min(k_bj G, bj_max)     (tilt up)
//     t_up < k <= t_down:     backbone = normal - down_bj                 (tilt down)
//     t_down < k <= t_reset:  backbone = normal
//     k > t_reset:            k = 0 (the next crossing may start)
//   While k holds (G at or below theta_gap), the phase of k still decides the backbone: in the
//   tilt-up phase the tilt follows G, so it falls back as G falls (the original controller's
//   offset G/400 does the same); in the tilt-down phase the backbone stays down until G rises
//   again and k moves on.
//   front legs while k > 0: TC forward limit + min(k_tc S_peak_prev, tc_max),
//                           FTi + min(k_fti S_peak_prev, fti_max)
// Searching and elevation are off in this mode, as in the original gap controller (reflexes.h).
#include <array>
#include <string>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

struct GapParams {
  double threshold = 3.0;  // theta_gap, front-leg S_peak_prev that starts a crossing
  double bj_gain = 0.03;   // k_bj, normalized backbone tilt per unit of G
  double bj_max = 0.6;     // largest upward tilt, normalized (27 deg)
  double down_bj = 0.1;    // tilt down after t_up, normalized
  int t_up = 80;           // ticks of tilting up before the time-out
  int t_down = 100;        // ticks until the backbone returns to normal
  int t_reset = 200;       // ticks until the counter restarts
  double tc_gain = 1.0;    // k_tc, deg of extra TC reach per unit S_peak_prev (front legs)
  double tc_max = 20.0;    // deg, largest extra TC reach
  double fti_gain = 1.5;   // k_fti, deg of tibia extension per unit S_peak_prev (front legs)
  double fti_max = 40.0;   // deg
  // when k advances: "above-threshold" (in ticks with G > theta_gap only) or "every-tick"
  std::string timeout = "above-threshold";

  template <class V>
  void Visit(V& v) {
    v("threshold", threshold,
      {.lo = 0.0, .hi = 1000.0, .doc = "front-leg error that starts a crossing"});
    v("bj_gain", bj_gain,
      {.lo = 0.0, .hi = 1.0, .doc = "backbone tilt per unit error (normalized)"});
    v("bj_max", bj_max,
      {.lo = 0.0, .hi = 1.0, .doc = "largest upward tilt (normalized, 1 = 45 deg)"});
    v("down_bj", down_bj, {.lo = 0.0, .hi = 1.0, .doc = "downward tilt after the up time-out"});
    v("t_up", t_up, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "up time-out"});
    v("t_down", t_down, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "down time-out"});
    v("t_reset", t_reset, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "counter restart"});
    v("tc_gain", tc_gain,
      {.unit = "deg", .lo = 0.0, .hi = 100.0, .doc = "extra TC reach per unit error"});
    v("tc_max", tc_max, {.unit = "deg", .lo = 0.0, .hi = 90.0, .doc = "largest extra TC reach"});
    v("fti_gain", fti_gain,
      {.unit = "deg", .lo = 0.0, .hi = 100.0, .doc = "tibia extension per unit error"});
    v("fti_max", fti_max,
      {.unit = "deg", .lo = 0.0, .hi = 110.0, .doc = "largest tibia extension"});
    v("timeout", timeout,
      {.doc = "when the time-out counter advances: above-threshold (only while the front-leg "
              "error is above the threshold) or every-tick (every tick of a crossing)",
       .choices = {"above-threshold", "every-tick"}});
  }
};

struct GapState {
  int counter = 0;    // k
  double signal = 0;  // G
};

// one tick from the legs' accumulators: updates `s`, writes the front legs' reach into `out`;
// returns the backbone offset (normalized, added to the normal position).
double StepGapCrossing(const GapParams& p, const std::array<LegReflexState, kNumLegs>& legs,
                       GapState& s, neural::LegAdaptation& out);

}  // namespace sarnwalk::control
