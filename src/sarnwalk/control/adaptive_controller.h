#pragma once
// The closed-loop adaptive controller of Dasgupta et al. 2015 (Fig. 1a, Fig. 2a): the CPG-based
// locomotion network (neural/) makes the rhythm; each leg's forward model (forward_model/) turns
// the efference copy of its CTr premotor signal into the foot contact it expects; the difference to
// the real contact drives searching, elevation and backbone control (reflexes.h), whose offsets
// shape the next motor commands. Without forward models (the control condition) the same network
// walks with no forward-model reflexes; the range-sensor backbone control of the climb mode acts in
// both.
//
// The reflex rule is chosen once, here: ResolveReflexRule (`reflex.rule`, `auto` = the forward
// models' own) and MakeReflexRule with the MI of the gait (reflexes.h).
//
// Reset() first runs the network and the forward models for `settle.network_ticks` ticks without
// sending a command (controller.h, SettleParams: the reservoirs' start transient otherwise gives
// prediction errors of MSE > 1 for ~400 ticks, which the accumulators would take for terrain). The
// posture offsets `reflex.stance_ctr/stance_fti` (the original controller's body lift) are added to
// every leg's CTr/FTi offsets from the first tick, and with belly.gain > 0 the belly lift
// (belly_lift.h) from the trunk's and the hind feet's contacts; all act in both conditions, so the
// control condition still differs only by having no forward-model reflexes.
//
// One tick (sensors of the last tick in, commands out):
//   1. Delta = RF(t-1) - FC(t-1) per leg, with RF(t-1) predicted from the efference copy m_C(t-1)
//      that produced the motion the sensors report; reflexes update (their offsets act after
//      `settle.reflex_off_ticks`);
//   2. the network steps with the reflexes' LegAdaptation -> commands and new efference copies;
//   3. each forward model predicts RF(t) from its new efference copy.
// With heading.gain > 0 and walking forward, the heading hold (heading.h) sets the VRN inputs from
// the trunk's yaw before step 2, in both conditions; with escape.gain > 0 the face escape
// (escape.h) raises one side's input from the front range sensors, on top of it.
#include <array>
#include <memory>

#include "sarnwalk/control/controller.h"
#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/forward_model/forward_model.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::control {

using forward_model::LegModels;

// the gait slot of a gait name: wave 0, tetrapod 1, caterpillar 2; throws UserError for others.
int GaitSlot(std::string_view gait);

class AdaptiveController final : public Controller {
 public:
  // config.forward_models may be nullptr (the control condition); each model is cloned.
  // Throws UserError for an unknown gait, direction or backbone mode.
  explicit AdaptiveController(const ControllerConfig& config);

  std::string_view name() const override { return "adaptive"; }
  void Reset() override;
  // throws UserError for a sensor value that is not finite or out of its range (CheckSensorFrame).
  const MotorCommand& Step(const SensorFrame& sensors) override;
  // the network's signals (NetworkSignals), then the forward models' and the reflexes': RF, FC
  // and Delta of the reflex step, the next prediction, S, E, S_peak, S_peak_prev, the phase, the
  // offsets, the backbone, the gap crossing's G and k and the climbing neurons n0, n4.
  void DescribeSignals(std::vector<SignalInfo>& out) const override;
  void AppendSignals(std::vector<double>& row) const override;
  // modulation from outside (the Python package's Gymnasium environments): the CPG's MI from the
  // next tick on (neural/cpg.h; it sets the gait's frequency), and a gain on the reflexes' joint
  // offsets (tc, ctr, fti; 1 = as the rule computes them, 0 = none). Throws UserError for mi
  // outside [0, 0.5] or reflex_gain outside [0, 2].
  void Modulate(double mi, double reflex_gain);
  double reflex_gain() const { return reflex_gain_; }
  // switches to `gait` (neural/gaits.h) from the next tick on without resetting the rhythm: the
  // CPG's MI, every forward model's readout of that gait (GaitSlot) and the reflex rule's MI; the
  // reservoirs' states and the reflexes' accumulators are kept. Throws UserError for an unknown
  // gait, or, with forward models, one they are not trained for.
  void SwitchGait(std::string_view gait);
  // switches the backbone mode from the next tick on (Reflexes::SetMode).
  void SwitchBackbone(BackboneMode mode) { reflexes_.SetMode(mode); }
  BackboneMode backbone_mode() const { return reflexes_.setup().mode; }

  const ReflexState& reflex_state() const { return reflexes_.state(); }
  const EscapeState& escape_state() const { return escape_state_; }
  const BellyState& belly_state() const { return belly_state_; }
  const neural::LegAdaptation& adaptation() const { return adaptation_; }
  const std::array<double, kNumLegs>& prediction() const { return rf_; }
  // what the reflexes stepped on in the last tick (zeros after a reset and in the first tick).
  const ReflexInput& reflex_input() const { return input_; }
  const neural::LocomotionNetwork& network() const { return network_; }
  bool has_forward_models() const { return static_cast<bool>(models_[0]); }
  ReflexRule reflex_rule() const { return rule_; }
  const ReflexParams& reflex_params() const { return params_.reflex; }
  // the rule unit in use, its setup and state.
  const Reflexes& reflexes() const { return reflexes_; }

 private:
  ControllerConfig params_;
  neural::LocomotionNetwork network_;
  LegModels models_;
  ReflexRule rule_ = ReflexRule::kDeadBand;  // resolved: never kAuto
  Reflexes reflexes_;
  neural::LegAdaptation adaptation_;
  ReflexInput input_;                   // of the last reflex step
  std::array<double, kNumLegs> rf_{};   // predictions for the last efference copies
  std::array<double, kNumLegs> ctr_{};  // the last efference copies
  long ticks_ = 0;
  double reflex_gain_ = 1.0;  // Modulate
  HeadingState heading_;
  bool hold_heading_ = false;  // heading.gain > 0 and the direction forward
  EscapeState escape_state_;
  bool escape_ = false;  // escape.gain > 0 and the direction forward
  BellyState belly_state_;
};

}  // namespace sarnwalk::control
