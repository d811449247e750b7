#pragma once
// Face escape (own addition, the `escape` section; off unless escape.gain > 0): a robot that stands
// with the front of its trunk against a face it does not climb turns away from it, through its
// VRNs (neural/vrn.h) as the heading hold does (heading.h). From the front range sensors (1 = near,
// right US_R and left US_L):
//
//   n(t) = lp n(t-1) + (1 - lp) max(US_R, US_L)         (a slow "face ahead" neuron)
//   s(t) = lp s(t-1) + (1 - lp) (US_R - US_L)            (+ = the face nearer on the right)
//   a    = min(k_e max(n - n_0, 0), a_max)
//   the side is chosen when a leaves 0 and kept while a > 0: away from the nearer face, the left
//   if s >= 0 (the right otherwise); that side's VRN input rises by a (I3 left, I4 right; at most
//   to +1), so its TC swing shrinks (a = 1: stops; a = 2: reverses, that side walks backward) and
//   the robot turns towards it, away from the face.
//
// Why: on rough ground the trials that time out stand for minutes with the trunk's front against a
// plateau's face, both range sensors reading it near (0.9-1.0); the feet touch the ground as
// predicted, so no forward-model reflex acts (docs/generalization.md, "Open problems"). The slow
// neuron (time constant 1 / (1 - lp) ticks, 200 ticks = 7.4 s by default) lets a face met while
// walking pass: a face the robot climbs or walks past is near for a few seconds only. The escape
// reads no forward model, so it acts the same way in the control condition.
//
// A VRN input acts through tanh(5 I): I = -0.4 leaves its side's swing at 0.96 of the full one,
// I = -0.2 at 0.76, I = 0 stops it. So with k_e = 5 and n_0 = 0.8 the escape turns the robot
// noticeably only once n passes about 0.96, a face within about 2 cm of the front sensors.
//
// Off on every course. Measured on rough ground (docs/generalization.md, "The face escape"):
// n_0 = 0.8 and lp = 0.995 were the best of six settings on the tuning seeds (SARN 181 of 200
// against 170), but on the evaluation seeds SARN made 247 of 300 against 249, 5 trials won and 7
// lost.
#include <algorithm>
#include <array>

namespace sarnwalk::control {

struct EscapeParams {
  double gain = 0.0;       // k_e, VRN input change per unit of n over n_0 (0 = off)
  double threshold = 0.8;  // n_0
  double lowpass = 0.995;  // lp
  double max = 1.0;        // a_max

  template <class V>
  void Visit(V& v) {
    v("gain", gain,
      {.lo = 0.0,
       .hi = 20.0,
       .doc = "own addition: face escape, VRN input change per unit of the face neuron over its "
              "threshold (0 = off)"});
    v("threshold", threshold,
      {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "face neuron level the escape starts at"});
    v("lowpass", lowpass,
      {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "low-pass factor of the face neuron"});
    v("max", max,
      {.lo = 0.0,
       .hi = 2.0,
       .doc = "largest change of a VRN input by the escape (1: that side stops, 2: it walks "
              "backward)"});
  }
};

struct EscapeState {
  double face = 0.0;  // n
  double side = 0.0;  // s
  int turn = 0;       // the side turned to while escaping: +1 left, -1 right, 0 not escaping
};

// one tick: the rises {dI3, dI4} of the left and right VRN inputs for the front range sensors
// {US_R, US_L} (SensorFrame::front_range).
inline std::array<double, 2> StepEscape(const EscapeParams& p, const std::array<double, 2>& range,
                                        EscapeState& s) {
  s.face = p.lowpass * s.face + (1.0 - p.lowpass) * std::max(range[0], range[1]);
  s.side = p.lowpass * s.side + (1.0 - p.lowpass) * (range[0] - range[1]);
  const double a = std::min(p.gain * std::max(s.face - p.threshold, 0.0), p.max);
  if (!(a > 0.0)) {
    s.turn = 0;
    return {0.0, 0.0};
  }
  if (s.turn == 0) s.turn = s.side >= 0.0 ? 1 : -1;
  return s.turn > 0 ? std::array<double, 2>{a, 0.0} : std::array<double, 2>{0.0, a};
}

}  // namespace sarnwalk::control
