#pragma once
// Heading hold (own addition, the `heading` section; off unless heading.gain > 0): the robot keeps
// the heading it started walking with by steering through its VRNs (neural/vrn.h), the network's
// own steering input. Walking forward the VRN inputs are I3 = I4 = -1; raising one side's input
// towards 0 shrinks that side's TC swing (and its front and hind FTi gains), so the robot turns
// towards that side:
//
//   e  = wrap(psi_0 - psi)                      (rad, in (-pi, pi]; + = turned right of psi_0)
//   a  = clamp(k_h e, -a_max, a_max)
//   I3 = -1 + max(a, 0),   I4 = -1 + max(-a, 0)
//
// psi is the trunk's yaw (SensorFrame::body_rpy; on the robot a gyro's integral), psi_0 the yaw at
// the first walking tick. Why: a front leg that loses the ground first (a gap edge or a step met
// at an angle) searches and elevates before the other, the two sides push unequally and the robot
// turns further towards the edge; without a hold it can end up walking along a gap and fall in
// sideways, or walk off the side of a flight of stairs and time out. The same hold acts with and
// without forward models.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace sarnwalk::control {

struct HeadingParams {
  double gain = 0.0;  // k_h, per rad (0 = off)
  double max = 1.0;   // a_max, the largest change of a VRN input (1: that side's TC swing stops)

  template <class V>
  void Visit(V& v) {
    v("gain", gain,
      {.unit = "1/rad",
       .lo = 0.0,
       .hi = 20.0,
       .doc = "own addition: heading hold, VRN input change per rad of heading error (0 = off)"});
    v("max", max,
      {.lo = 0.0, .hi = 1.0, .doc = "largest change of a VRN input by the heading hold"});
  }
};

struct HeadingState {
  bool started = false;
  double reference = 0.0;  // psi_0, rad
};

// the angle wrapped into (-pi, pi].
inline double WrapAngle(double a) {
  using std::numbers::pi;
  a = std::remainder(a, 2.0 * pi);  // [-pi, pi]
  return a <= -pi ? a + 2.0 * pi : a;
}

// one tick: the VRN inputs {I3, I4} for the trunk's yaw `psi` (the first call sets psi_0).
inline std::array<double, 2> StepHeading(const HeadingParams& p, double psi, HeadingState& s) {
  if (!s.started) {
    s.started = true;
    s.reference = psi;
  }
  const double a = std::clamp(p.gain * WrapAngle(s.reference - psi), -p.max, p.max);
  return {-1.0 + std::max(a, 0.0), -1.0 + std::max(-a, 0.0)};
}

}  // namespace sarnwalk::control
