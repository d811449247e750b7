#pragma once
// Climbing (backbone mode `climb`: obstacle and stairs): reactive backbone control after
// Goldschmidt et al. 2014, and two own additions on the legs after an elevated swing.
//
// Backbone, from the front range sensors and the front feet:
//   n0(t) = lp n0(t-1) + (1 - lp) max(US_right, US_left)   (range sensors, 1 = near)
//   n1 = 1 if both front feet have lost contact (FC < 0.5) and n0 < 0.1, else 0
//   n4(t) = lp n4(t-1) - (1 - lp) n1                       (drives the front down after foot loss)
//   backbone = normal + min(k_up n0, up_max) + down_max n4
// Legs (any rule; `elevating` of reflex_leg.h: the rule's elevation acted in the leg's current or
// last swing):
//   stance lift:  in the stance after an elevated swing a middle or hind leg adds
//                 CTr + elevate_stance_ctr (pushed down): the rear body rises over the edge its
//                 legs just stepped onto instead of sticking on it.
//   swing reach:  while elevating (the elevated swing and the stance after it) the leg's TC
//                 forward limit moves elevate_tc deg forward (middle legs x elevate_tc_middle): a
//                 foot that hit a face is put down well on top instead of on the edge.
//   Both only in climb mode: on rough ground the stance lift cut the distance walked
//   (measurements: docs/reflexes.md).
#include <array>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

// the backbone (the `climb` section).
struct ClimbParams {
  double lowpass = 0.9;   // lp, low-pass factor of the range and foot-loss neurons
  double up_gain = 1.5;   // k_up, normalized tilt per unit of n0
  double up_max = 0.5;    // largest upward tilt, normalized
  double down_max = 0.4;  // tilt down at full foot loss, normalized

  template <class V>
  void Visit(V& v) {
    v("lowpass", lowpass, {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "low-pass factor"});
    v("up_gain", up_gain,
      {.lo = 0.0, .hi = 10.0, .doc = "tilt per unit range signal (normalized)"});
    v("up_max", up_max, {.lo = 0.0, .hi = 1.0, .doc = "largest upward tilt (normalized)"});
    v("down_max", down_max, {.lo = 0.0, .hi = 1.0, .doc = "downward tilt after front-foot loss"});
  }
};

// the legs' additions (keys of the `reflex` section, ReflexParams).
struct ClimbLegParams {
  double elevate_stance_ctr = 25.0;  // deg, the stance lift (+ = down)
  double elevate_tc = 40.0;          // deg, the swing reach
  double elevate_tc_middle = 1.0;    // factor on elevate_tc for the middle legs

  template <class V>
  void Visit(V& v) {
    v("elevate_stance_ctr", elevate_stance_ctr,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 45.0,
       .doc = "own addition: CTr push (+ = down) of the middle and hind legs "
              "in the stance after an elevated swing (backbone climb only)"});
    v("elevate_tc", elevate_tc,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 90.0,
       .doc = "own addition: TC forward reach of a leg in an elevated "
              "swing and the stance after it (backbone climb only)"});
    v("elevate_tc_middle", elevate_tc_middle,
      {.lo = 0.0, .hi = 2.0, .doc = "factor on elevate_tc for the middle legs"});
  }
};

struct ClimbState {
  double n0 = 0;
  double n4 = 0;
};

// one tick of the backbone: updates `s`; returns the backbone offset (normalized, added to the
// normal position).
double StepClimbing(const ClimbParams& p, const ReflexInput& in, ClimbState& s);

// the stance lift of stance leg `leg` (after its searching offsets).
inline void AddStanceLift(const ClimbLegParams& p, Leg leg, const LegReflexState& s,
                          neural::LegAdaptation& out) {
  if (s.elevating && LegPosition(leg) > 0) out.ctr_offset_deg[leg] += p.elevate_stance_ctr;
}

// the swing reach of leg `leg` (after its elevation).
inline void AddSwingReach(const ClimbLegParams& p, Leg leg, const LegReflexState& s,
                          neural::LegAdaptation& out) {
  if (!s.elevating) return;
  const double k = LegPosition(leg) == 1 ? p.elevate_tc_middle : 1.0;
  out.tc_offset_deg[leg] = k * p.elevate_tc;
}

}  // namespace sarnwalk::control
