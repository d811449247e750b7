#pragma once
// The CPG-based neural locomotion network of AMOS II (Manoonpong et al. 2013; Dasgupta et al. 2015
// section 2 and supplementary Fig. 1; docs/model.md). One Step() per control tick (default period
// 0.0372 s, the paper's ~27 Hz):
//
//   CPG (cpg.h) -> PCPG (pcpg.h) -> PSN (psn.h) -> VRN left/right (vrn.h)
//     -> premotor source neurons (premotor.h) -> delay lines (delay_line.h)
//     -> CTr swing-only post-processing -> motor mapping (motor_mapping.h)
//     -> 19 normalized motor commands.
//
// All neurons are discrete-time rate neurons with tanh activation; within a module they update
// synchronously from the previous outputs, and modules run in sequence within one tick.
#include <array>
#include <string>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/neural/cpg.h"
#include "sarnwalk/neural/delay_line.h"
#include "sarnwalk/neural/motor_mapping.h"
#include "sarnwalk/neural/pcpg.h"
#include "sarnwalk/neural/psn.h"
#include "sarnwalk/neural/vrn.h"

namespace sarnwalk::neural {

// walking direction, set through the VRN inputs I3 (left) and I4 (right).
enum class Direction : int { kForward, kBackward, kLeft, kRight, kCount };
inline constexpr std::array<std::string_view, 4> kDirectionNames = {"forward", "backward", "left",
                                                                    "right"};
// the direction by name; throws UserError listing the valid names.
Direction ParseDirection(std::string_view name);
// I3 (left VRN) and I4 (right VRN) for a direction: forward -1/-1, backward +1/+1,
// turn left +1/-1, turn right -1/+1.
std::array<double, 2> VrnInputs(Direction d);

struct LocomotionParams {
  double mi = 0.06;                   // modulatory input of the CPG (gait), [0, 0.5]
  int psn_input = 1;                  // I2 of the PSN, 0 or 1
  std::string direction = "forward";  // VRN inputs I3/I4
  double control_period = 0.0372;     // s per control tick (paper: ~27 Hz)

  template <class V>
  void Visit(V& v) {
    v("mi", mi, {.lo = 0.0, .hi = 0.5, .doc = "modulatory input of the CPG (selects the gait)"});
    v("psn_input", psn_input, {.lo = 0, .hi = 1, .doc = "PSN input I2 (1 = normal phase)"});
    v("direction", direction,
      {.doc = "walking direction (VRN inputs I3, I4)",
       .choices = {"forward", "backward", "left", "right"}});
    v("control_period", control_period,
      {.unit = "s", .lo = 0.001, .hi = 1.0, .doc = "time per control tick"});
  }
};

// the network's internal signals of the last tick (for logs and tests).
struct LocomotionSignals {
  double cpg_o1 = 0, cpg_o2 = 0;                // CPG outputs
  double pcpg_1 = 0, pcpg_2 = 0;                // PCPG outputs (sawtooth)
  double psn_10 = 0, psn_11 = 0;                // PSN outputs feeding the premotor neurons
  double vrn_left = 0, vrn_right = 0;           // VRN outputs
  std::array<double, kNumLegs> tc_premotor{};   // delayed TC premotor signals
  std::array<double, kNumLegs> ctr_premotor{};  // CTr premotor after swing-only processing
  std::array<double, kNumLegs> fti_premotor{};  // FTi premotor signals (with gains)
};

class LocomotionNetwork {
 public:
  // validates params; throws UserError for an out-of-range value.
  explicit LocomotionNetwork(const LocomotionParams& params = {});

  // back to the initial state (CPG outputs 0.1, empty delay lines).
  void Reset();
  // changes the gait without resetting the rhythm.
  void SetMi(double mi);
  void SetDirection(Direction direction);
  // the VRN inputs I3 (left) and I4 (right) directly, each in [-1, 1] (steering between the
  // directions: control/heading.h); until the next SetDirection or Reset.
  void SetVrnInputs(double i3, double i4) {
    i3_ = i3;
    i4_ = i4;
  }

  // one control tick; returns the 19 motor commands, each in [-1, 1].
  const MotorCommand& Step(const LegAdaptation& adaptation = {});

  const MotorCommand& command() const { return command_; }
  const LocomotionSignals& signals() const { return signals_; }
  // the efference copy a forward model receives: the CTr premotor signal of a leg.
  double ctr_premotor(Leg leg) const { return signals_.ctr_premotor[leg]; }
  double mi() const { return cpg_params_.mi; }
  long step_count() const { return steps_; }

 private:
  LocomotionParams params_;
  CpgParams cpg_params_;
  CpgState cpg_;
  PcpgState pcpg_[2];
  PsnState psn_;
  VrnState vrn_left_, vrn_right_;
  double i3_ = -1, i4_ = -1;
  DelayLine tc_left_line_, tc_right_line_, ctr_line_, fti_line_, fti_mid_line_;
  std::array<double, kNumLegs> ctr_prev_delayed_{};
  MotorCommand command_{};
  LocomotionSignals signals_;
  long steps_ = 0;
};

}  // namespace sarnwalk::neural
