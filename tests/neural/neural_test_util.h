#pragma once
// Helpers for the neural tests: run the open-loop network and read rhythm and phase from it.
#include <cmath>
#include <numbers>
#include <vector>

#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::neural::testing {

// ticks at which the CTr premotor signal of each leg starts a swing (-1 -> lifted).
struct SwingOnsets {
  std::array<std::vector<long>, kNumLegs> ticks;
};

inline SwingOnsets RecordSwingOnsets(LocomotionNetwork& net, long steps) {
  SwingOnsets s;
  std::array<double, kNumLegs> prev;
  prev.fill(-1.0);
  for (long t = 0; t < steps; ++t) {
    net.Step();
    for (int l = 0; l < kNumLegs; ++l) {
      const double c = net.ctr_premotor(static_cast<Leg>(l));
      if (prev[l] == -1.0 && c > -1.0 && t > 300) s.ticks[l].push_back(t);
      prev[l] = c;
    }
  }
  return s;
}

// mean interval between consecutive onsets of one leg, ticks.
inline double MeanPeriod(const std::vector<long>& onsets) {
  return static_cast<double>(onsets.back() - onsets.front()) /
         static_cast<double>(onsets.size() - 1);
}

// circular mean phase lag of `leg` behind `ref`, in [0, 1) of a period.
inline double PhaseLag(const SwingOnsets& s, Leg ref, Leg leg) {
  const double period = MeanPeriod(s.ticks[ref]);
  double sx = 0, sy = 0;
  for (long t0 : s.ticks[ref]) {
    for (long t1 : s.ticks[leg]) {
      if (t1 >= t0) {
        const double phi = 2 * std::numbers::pi * static_cast<double>(t1 - t0) / period;
        sx += std::cos(phi);
        sy += std::sin(phi);
        break;
      }
    }
  }
  double lag = std::atan2(sy, sx) / (2 * std::numbers::pi);
  return lag < 0 ? lag + 1 : lag;
}

// circular distance between two phases in [0, 1), in [0, 0.5].
inline double PhaseDistance(double a, double b) {
  double d = std::fabs(a - b);
  d -= std::floor(d);
  return std::min(d, 1.0 - d);
}

}  // namespace sarnwalk::neural::testing
