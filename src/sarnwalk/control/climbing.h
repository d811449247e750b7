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
//   leveling:     a middle or hind leg in stance adds, from the body pitch theta (+ = nose up),
//                   L = min(level_gain max(theta - level_pitch, 0), level_max)    (deg)
//                 CTr + m L (pushed down) and FTi + m level_fti L (extended), m = level_middle
//                 for the middle legs, 1 for the hind legs. A trunk pitched nose-up by theta has
//                 its rear legs about l sin(theta) lower than its front legs (l the leg spacing):
//                 on a tread shorter than the trunk the front legs stand a riser higher, the
//                 belly rests on the edge between, and the rear legs hang short of their ground.
//                 The pitch says how much further they must reach, whatever the riser or tread.
//                 The middle legs, ahead of the rear body's centre, raise the nose as they push,
//                 so they take a smaller share.
//   All three only in climb mode: on rough ground the stance lift cut the distance walked
//   (measurements: docs/reflexes.md). The leveling reads no forward model, so it acts in the
//   control condition too. It is off by default and on in the obstacle and stairs courses'
//   defaults (sim/course_registry.cc): where gaps are walked in climb mode (the mixed course) a
//   trunk whose hind legs step into a gap pitches up too, and the push tips it over backwards.
#include <algorithm>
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
  double level_gain = 0.0;           // deg per rad of pitch, the leveling (courses: 200)
  double level_pitch = 0.05;         // rad, the pitch it starts from
  double level_max = 45.0;           // deg, its largest CTr push
  double level_fti = 1.3;            // FTi extension per degree of CTr push
  double level_middle = 0.5;         // factor for the middle legs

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
    v("level_gain", level_gain,
      {.unit = "deg/rad",
       .lo = 0.0,
       .hi = 1000.0,
       .doc = "own addition: CTr push of a middle or hind stance leg per rad of nose-up body "
              "pitch beyond level_pitch (backbone climb only; 0 = off)"});
    v("level_pitch", level_pitch,
      {.unit = "rad", .lo = 0.0, .hi = 1.0, .doc = "body pitch the leveling starts from"});
    v("level_max", level_max,
      {.unit = "deg", .lo = 0.0, .hi = 60.0, .doc = "largest CTr push of the leveling"});
    v("level_fti", level_fti,
      {.lo = 0.0, .hi = 3.0, .doc = "FTi extension of the leveling per degree of CTr push"});
    v("level_middle", level_middle,
      {.lo = 0.0, .hi = 2.0, .doc = "factor on the leveling for the middle legs"});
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

// L, the leveling's CTr push (deg) at body pitch `pitch` (rad).
inline double LevelingPush(const ClimbLegParams& p, double pitch) {
  return std::min(p.level_gain * std::max(pitch - p.level_pitch, 0.0), p.level_max);
}

// the leveling of stance leg `leg` (after the stance lift).
inline void AddLeveling(const ClimbLegParams& p, Leg leg, double pitch,
                        neural::LegAdaptation& out) {
  if (LegPosition(leg) == 0) return;
  const double push = (LegPosition(leg) == 1 ? p.level_middle : 1.0) * LevelingPush(p, pitch);
  out.ctr_offset_deg[leg] += push;
  out.fti_offset_deg[leg] += p.level_fti * push;
}

// the swing reach of leg `leg` (after its elevation).
inline void AddSwingReach(const ClimbLegParams& p, Leg leg, const LegReflexState& s,
                          neural::LegAdaptation& out) {
  if (!s.elevating) return;
  const double k = LegPosition(leg) == 1 ? p.elevate_tc_middle : 1.0;
  out.tc_offset_deg[leg] = k * p.elevate_tc;
}

}  // namespace sarnwalk::control
