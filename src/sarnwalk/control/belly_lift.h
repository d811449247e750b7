#pragma once
// Belly lift (own addition, the `belly` section; off unless belly.gain > 0): a robot whose trunk
// rests on an edge while its hind feet stand pushes every leg down, so that the trunk rises off
// the edge. From the trunk's contact sensors (SensorFrame::trunk_contact: T_rear, T_front, 1 = the
// box touches the ground in the tick) and the hind feet's contacts (C_R2, C_L2, in [0, 1]):
//
//   c(t) = max(T_rear, T_front) (C_R2 + C_L2) / 2    (the belly down while the hind legs stand)
//   b(t) = lp b(t-1) + (1 - lp) c(t)                 (time constant 1 / (1 - lp) ticks)
//   every leg's CTr offset += k_b b                  (deg; + = leg down, so the body rises)
//
// Why: on stair treads shorter than the trunk the joint between the trunk's boxes comes to rest on
// a nosing and the front feet hang above their tread, where the searching does not reach
// (docs/generalization.md, "Open problems"). A higher constant stance lifted the trunk there too,
// but it cost the high risers, and it acts where nothing is wrong.
//
// Why the hind feet: at a 0.12 m riser the rear box rests on each nosing while the hind feet hang
// over the tread below; pushing the legs down there lifts the rear body off its support, and the
// robot tipped over backwards (without the hind feet's factor, k_b = 20 deg: 1 of 10 on the tuning
// seeds, 10 of 10 with it). Measured in docs/reflexes.md, "Belly lift".
//
// It reads no forward model, so it acts the same way in the control condition. The lift is added to
// the reflexes' CTr offsets before the network's motor neurons, like the posture offsets
// reflex.stance_ctr; the neurons' own limits bound the sum. On by default on the stairs only
// (sim/course_registry.cc, k_b = 60 deg): on the obstacle and on rough ground it did not pay. With
// the belly down in about 60 % of the ticks and the hind feet at about 0.6, b settles near 0.35
// there, a push of about 20 deg.
#include <algorithm>

#include "sarnwalk/common/amos2.h"

namespace sarnwalk::control {

struct BellyParams {
  double gain = 0.0;      // k_b, deg of CTr at b = 1 (0 = off)
  double lowpass = 0.97;  // lp

  template <class V>
  void Visit(V& v) {
    v("gain", gain,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 90.0,
       .doc = "own addition: belly lift, CTr push of every leg (+ = down) while the trunk rests "
              "on the ground and the hind feet stand (0 = off)"});
    v("lowpass", lowpass,
      {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "low-pass factor of the belly lift's neuron"});
  }
};

struct BellyState {
  double lift = 0.0;  // b
};

// c(t) of the header: the belly's contact times the hind feet's mean contact.
inline double BellyContact(const SensorFrame& s) {
  const double belly = std::max(s.trunk_contact[0], s.trunk_contact[1]);
  return belly * 0.5 * (s.foot_contact[kR2] + s.foot_contact[kL2]);
}

// one tick: b(t) from the sensors; returns the CTr offset k_b b (deg) for every leg.
inline double StepBelly(const BellyParams& p, const SensorFrame& sensors, BellyState& s) {
  s.lift = p.lowpass * s.lift + (1.0 - p.lowpass) * BellyContact(sensors);
  return p.gain * s.lift;
}

}  // namespace sarnwalk::control
