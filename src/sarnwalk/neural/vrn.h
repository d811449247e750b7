#pragma once
// Velocity regulating network (VRN), one per body side (Manoonpong et al. 2013, with the weights of
// the authors' AMOS II controller). A four-hidden-neuron network that approximates a
// multiplication of its two inputs, so the sign of the direction input flips the TC motion of its
// side:
//
//   x = tanh(1.75 y11)           u = tanh(5 I)        (I = I3 on the left, I4 on the right)
//   h1 = tanh( W (x + u) + B)    h2 = tanh(-W (x + u) + B)
//   h3 = tanh( W (x - u) + B)    h4 = tanh( W (-x + u) + B)
//   v = tanh(0.5 (h1 + h2 - h3 - h4))  ~ c x u,     W = 1.7246, B = -2.48285
//
// Layers update synchronously from the previous layer's outputs (one tick per layer).
namespace sarnwalk::neural {

inline constexpr double kVrnWeight = 1.7246;  // W
inline constexpr double kVrnBias = -2.48285;  // B

struct VrnState {
  double x = 0, u = 0;                    // input neurons
  double h1 = 0, h2 = 0, h3 = 0, h4 = 0;  // hidden neurons
  double v = 0;                           // output neuron
};

// one synchronous update with PSN output y11 and direction input `direction` (I3 or I4).
void Step(VrnState& s, double y11, double direction);

}  // namespace sarnwalk::neural
