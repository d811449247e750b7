#pragma once
// Phase switching network (PSN), 12 tanh neurons (Manoonpong et al. 2013, with the weights of the
// authors' AMOS II controller). Inputs: the PCPG outputs p1, p2 and the switch I2 in {0, 1}. All
// neurons update synchronously from the previous outputs y:
//
//   a0 = -I2 + 1                 a1 = I2
//   a2 = 0.5 p1 - 5 y0           a3 = 0.5 p2 - 5 y1
//   a4 = 0.5 p2 - 5 y0           a5 = 0.5 p1 - 5 y1
//   a6 = 0.5 y2 + 0.5            a7 = 0.5 y3 + 0.5
//   a8 = 0.5 y4 + 0.5            a9 = 0.5 y5 + 0.5
//   a10 = 3 y6 + 3 y7 - 1.35     a11 = 3 y8 + 3 y9 - 1.35
//   y_i = tanh(a_i)
//
// With I2 = 1, y10 follows p1 and y11 follows p2; I2 = 0 swaps them. y10 drives the middle FTi
// premotor neuron; y11 drives the CTr, the front/hind FTi premotor neurons and both VRNs.
#include <array>

namespace sarnwalk::neural {

struct PsnState {
  std::array<double, 12> y{};  // neuron outputs y0..y11
};

// one synchronous update with PCPG outputs p1, p2 and switch input i2.
void Step(PsnState& s, double p1, double p2, double i2);

}  // namespace sarnwalk::neural
