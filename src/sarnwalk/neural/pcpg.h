#pragma once
// CPG post-processing (PCPG): turns one CPG output into an asymmetric triangle (sawtooth)
// (Manoonpong et al. 2013, as in the authors' AMOS II controller). For a CPG output o:
//
//   s(t) = +1 if o(t) >= theta (0.85), else -1
//   while s = +1: up += 1, down = 0;  while s = -1: down += 1, up = 0
//   falling edge (+1 -> -1): delta_up = length of the +1 run that just ended
//   rising edge (-1 -> +1):  delta_down = length of the -1 run that just ended
//   y = 2 up / delta_up - 1      if s = +1   (fast rise from -1 to +1)
//   y = 1 - 2 down / delta_down  if s = -1   (slow fall from +1 to -1)
//   y clipped to [-1, 1]
//
// The deltas start at 1 (the original code starts at 0 and relies on the clip of +-inf).
namespace sarnwalk::neural {

struct PcpgParams {
  double threshold = 0.85;  // theta, CPG output level that starts the rise
};

struct PcpgState {
  int sign = -1;       // s(t-1)
  int up = 0;          // steps of the current +1 run
  int down = 0;        // steps of the current -1 run
  int delta_up = 1;    // length of the last completed +1 run, steps
  int delta_down = 1;  // length of the last completed -1 run, steps
  double output = -1;  // y(t), [-1, 1]
};

// one tick with CPG output `o`; returns the PCPG output y(t).
double Step(const PcpgParams& p, PcpgState& s, double o);

}  // namespace sarnwalk::neural
