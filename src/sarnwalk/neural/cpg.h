#pragma once
// SO(2)-type two-neuron CPG with modulatory input (Pasemann et al. 2003; Manoonpong et al. 2013;
// Dasgupta et al. 2015 section 2, element 1). The weights are those of the authors' AMOS II
// controller (docs/parameters.md).
//
//   a_1(t+1) = w11 o_1(t) + w12 o_2(t) + b,   a_2(t+1) = w22 o_2(t) + w21 o_1(t) + b
//   o_i(t+1) = tanh(a_i(t+1))
//   w11 = w22 = 1.4,  w12 = 0.18 + MI,  w21 = -(0.18 + MI),  b = 0,  o_1(0) = o_2(0) = 0.1
//
// Both neurons update synchronously from the previous outputs. MI sets the frequency: the period is
// 106.6 steps at MI = 0.02, 60.2 at 0.06, 47.4 at 0.09, 30.4 at 0.18; the outputs saturate at about
// +-0.88.
namespace sarnwalk::neural {

struct CpgParams {
  double mi = 0.06;             // modulatory input, [0, 0.5]
  double w_self = 1.4;          // w11 = w22, self-connections
  double w_cross = 0.18;        // w12 = w_cross + mi, w21 = -(w_cross + mi)
  double bias = 0.0;            // b
  double initial_output = 0.1;  // o_1(0) = o_2(0)
};

struct CpgState {
  double o1 = 0.1;  // output of neuron 1
  double o2 = 0.1;  // output of neuron 2
};

// the initial state of the oscillator.
CpgState InitialCpgState(const CpgParams& p);

// one synchronous update of both neurons.
void Step(const CpgParams& p, CpgState& s);

}  // namespace sarnwalk::neural
