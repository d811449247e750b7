#pragma once
// The premotor source neurons and the FTi gains of the locomotion network (Manoonpong et al. 2013;
// the motor neurons of Dasgupta et al. 2015 section 2, element 4). Only the hind legs have source
// neurons; every other leg gets a delayed copy of its joint's source (delay_line.h). With the VRN
// outputs v_left, v_right (vrn.h) and the PSN outputs y10, y11 (psn.h):
//
//   TC, per side      tr  = tanh(w_tc v_right),   tl = tanh(w_tc v_left)      w_tc    = -2.5
//   CTr               c   = tanh(w_ctr y11 + b)                                w_ctr   = 5
//   FTi front/hind    f   = tanh(w_fti y11 + b)                                w_fti   = -5
//   FTi middle        f_m = tanh(w_fti_m y10 + b)                              w_fti_m = 5
//                     b = -0.5 for the CTr and FTi sources
//
// After the delay line of a leg (delay d, delay_line.h) its FTi premotor value is
//
//   front    g_front (-I) f(t - d)      g_front  = -1.5
//   middle   g_middle f_m(t - d)        g_middle = -1.2
//   hind     g_hind (-I) f(t - d)       g_hind   = 1.5
//
// with I the direction input of the leg's side (I3 left, I4 right; -1 walking forward, so forward
// walking scales the hind FTi by 1.5, the front by -1.5 and the middle by -1.2; an input of +1,
// walking backward or the inner side of a turn, flips the front and hind signs). The CTr value
// after its delay line goes through the swing-only step of locomotion_network.h; the backbone has
// no source neuron (its normal position is kBackboneNormal, motor_mapping.h).
namespace sarnwalk::neural {

inline constexpr double kTcSourceWeight = -2.5;        // w_tc, VRN output -> TC source
inline constexpr double kCtrSourceWeight = 5.0;        // w_ctr, PSN y11 -> CTr source
inline constexpr double kFtiSourceWeight = -5.0;       // w_fti, PSN y11 -> front/hind FTi source
inline constexpr double kFtiMiddleSourceWeight = 5.0;  // w_fti_m, PSN y10 -> middle FTi source
inline constexpr double kSourceBias = -0.5;            // b, bias of the CTr and FTi sources
inline constexpr double kFtiFrontGain = -1.5;          // g_front, times -I of the side
inline constexpr double kFtiMiddleGain = -1.2;         // g_middle
inline constexpr double kFtiHindGain = 1.5;            // g_hind, times -I of the side

}  // namespace sarnwalk::neural
