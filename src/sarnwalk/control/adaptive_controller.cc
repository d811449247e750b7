#include "sarnwalk/control/adaptive_controller.h"

#include <algorithm>
#include <array>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::control {
namespace {

// the reflexes' joint offsets times `gain` (AdaptiveController::Modulate).
void ScaleOffsets(double gain, neural::LegAdaptation& a) {
  for (int i = 0; i < kNumLegs; ++i) {
    a.tc_offset_deg[i] *= gain;
    a.ctr_offset_deg[i] *= gain;
    a.fti_offset_deg[i] *= gain;
  }
}

neural::LocomotionParams NetworkParams(const ControllerConfig& config) {
  neural::LocomotionParams p;
  p.mi = neural::GaitMi(config.gait);
  p.direction = config.direction;
  p.control_period = config.control_period;
  return p;
}

using C = AdaptiveController;

double Flag(bool b) { return b ? 1.0 : 0.0; }

// the forward models' and the reflexes' signals (after the network's).
constexpr Signal<C> kAdaptiveSignals[] = {
    {.name = "rf",
     .meaning = "expected foot contact the reflexes compared in this tick: the forward model's "
                "prediction from the previous tick's efference copy (FC itself without forward "
                "models; 0 in the first tick)",
     .symbol = "RF",
     .read = [](const C& c, int leg) { return c.reflex_input().rf[leg]; },
     .index_names = kPerLeg},
    {.name = "fc",
     .meaning = "foot contact the reflexes compared in this tick: the previous row's contact "
                "(0 in the first tick)",
     .symbol = "FC",
     .read = [](const C& c, int leg) { return c.reflex_input().fc[leg]; },
     .index_names = kPerLeg},
    {.name = "delta",
     .meaning = "instantaneous prediction error, RF - FC",
     .symbol = "Delta",
     .read = [](const C& c, int leg) { return c.reflex_state().legs[leg].delta; },
     .index_names = kPerLeg},
    {.name = "prediction",
     .meaning = "the forward model's prediction from this tick's efference copy m_C (compared in "
                "the next tick; 0 without forward models)",
     .symbol = "RF",
     .read = [](const C& c, int leg) { return c.prediction()[leg]; },
     .index_names = kPerLeg},
    {.name = "swing",
     .meaning = "phase the reflexes saw: 1 = swing, 0 = stance (m_C = -1)",
     .symbol = "",
     .read = [](const C& c, int leg) { return Flag(c.reflex_state().legs[leg].swing); },
     .index_names = kPerLeg},
    {.name = "search",
     .meaning = "searching accumulator (dasgupta2015 rule: its value A)",
     .symbol = "S",
     .read = [](const C& c, int leg) { return c.reflex_state().legs[leg].search; },
     .index_names = kPerLeg},
    {.name = "elevate",
     .meaning = "elevation accumulator",
     .symbol = "E",
     .read = [](const C& c, int leg) { return c.reflex_state().legs[leg].elevate; },
     .index_names = kPerLeg},
    {.name = "search_peak",
     .meaning = "largest S of the current stance",
     .symbol = "S_peak",
     .read = [](const C& c, int leg) { return c.reflex_state().legs[leg].search_peak; },
     .index_names = kPerLeg},
    {.name = "search_peak_prev",
     .meaning = "largest S of the previous stance",
     .symbol = "S_peak_prev",
     .read = [](const C& c, int leg) { return c.reflex_state().legs[leg].search_peak_prev; },
     .index_names = kPerLeg},
    {.name = "elevating",
     .meaning = "1 = the rule's elevation acted in the leg's current or last swing",
     .symbol = "",
     .read = [](const C& c, int leg) { return Flag(c.reflex_state().legs[leg].elevating); },
     .index_names = kPerLeg},
    {.name = "tc_offset",
     .unit = "deg",
     .meaning = "reflex offset of the TC forward limit (+ = further forward)",
     .symbol = "",
     .read = [](const C& c, int leg) { return c.adaptation().tc_offset_deg[leg]; },
     .index_names = kPerLeg},
    {.name = "ctr_offset",
     .unit = "deg",
     .meaning = "reflex offset of the CTr range (+ = leg down); reflex.stance_ctr is added to it",
     .symbol = "",
     .read = [](const C& c, int leg) { return c.adaptation().ctr_offset_deg[leg]; },
     .index_names = kPerLeg},
    {.name = "fti_offset",
     .unit = "deg",
     .meaning = "reflex offset of the FTi range (+ = tibia extended); reflex.stance_fti is "
                "added to it",
     .symbol = "",
     .read = [](const C& c, int leg) { return c.adaptation().fti_offset_deg[leg]; },
     .index_names = kPerLeg},
    {.name = "elevator",
     .meaning = "1 = the elevator reflex sets the leg's CTr and FTi commands and freezes its TC",
     .symbol = "",
     .read = [](const C& c, int leg) { return Flag(c.adaptation().elevator[leg]); },
     .index_names = kPerLeg},
    {.name = "backbone_cmd",
     .meaning = "backbone joint command before the clip to [-1, 1] (normalized)",
     .symbol = "BJ",
     .read = [](const C& c, int) { return c.adaptation().backbone; }},
    {.name = "backbone_offset",
     .meaning = "backbone offset of the gap crossing or climbing (normalized, added to the "
                "normal position)",
     .symbol = "",
     .read = [](const C& c, int) { return c.reflex_state().backbone_offset; }},
    {.name = "gap_signal",
     .meaning = "gap crossing: mean S_peak_prev of the front legs",
     .symbol = "G",
     .read = [](const C& c, int) { return c.reflex_state().gap.signal; }},
    {.name = "gap_counter",
     .unit = "ticks",
     .meaning = "gap crossing: ticks since the crossing started (0 = none)",
     .symbol = "k",
     .read = [](const C& c, int) { return static_cast<double>(c.reflex_state().gap.counter); }},
    {.name = "climb_n0",
     .meaning = "climbing: low-passed range signal",
     .symbol = "n0",
     .read = [](const C& c, int) { return c.reflex_state().climb.n0; }},
    {.name = "climb_n4",
     .meaning = "climbing: low-passed front-foot loss (drives the front down)",
     .symbol = "n4",
     .read = [](const C& c, int) { return c.reflex_state().climb.n4; }},
    {.name = "escape_face",
     .meaning = "face escape: low-passed range signal (0 while the escape is off)",
     .symbol = "n",
     .read = [](const C& c, int) { return c.escape_state().face; }},
    {.name = "escape_turn",
     .meaning = "face escape: the side it turns to, +1 left, -1 right, 0 not escaping",
     .symbol = "",
     .read = [](const C& c, int) { return static_cast<double>(c.escape_state().turn); }},
    {.name = "belly_lift",
     .meaning = "belly lift: low-passed belly contact times the hind feet's contact (0 while the "
                "lift is off)",
     .symbol = "b",
     .read = [](const C& c, int) { return c.belly_state().lift; }},
};

}  // namespace

int GaitSlot(std::string_view gait) {
  const auto& slots = forward_model::kGaitSlotNames;
  const auto found = std::find(slots.begin(), slots.end(), gait);
  if (found != slots.end()) return static_cast<int>(found - slots.begin());
  throw UserError("the forward models are trained for " + JoinNames(slots) + ", got gait '" +
                  std::string(gait) + "'");
}

AdaptiveController::AdaptiveController(const ControllerConfig& config)
    : params_(config), network_(NetworkParams(config)) {
  const ReflexSetup setup = MakeReflexSetup(config.reflex, config.gap, config.climb);
  Validate(params_.reflex);
  Validate(params_.gap);
  Validate(params_.climb);
  Validate(params_.heading);
  Validate(params_.escape);
  Validate(params_.belly);
  hold_heading_ = params_.heading.gain > 0.0 && params_.direction == "forward";
  escape_ = params_.escape.gain > 0.0 && params_.direction == "forward";
  const LegModels* models = config.forward_models;
  if (models != nullptr && (*models)[0]) {
    const int slot = GaitSlot(config.gait);
    for (int i = 0; i < kNumLegs; ++i) {
      if (!(*models)[i]) {
        throw UserError("forward model of leg " + std::string(kLegNames[i]) + " missing");
      }
      models_[i] = (*models)[i]->Clone();
      models_[i]->SelectGait(slot);
    }
  }
  rule_ = ResolveReflexRule(config.reflex, models_[0] ? models_[0]->name() : std::string_view());
  reflexes_ = Reflexes(setup, MakeReflexRule(rule_, config.reflex, neural::GaitMi(config.gait)));
  Reset();
}

void AdaptiveController::Reset() {
  network_.Reset();
  for (auto& m : models_) {
    if (m) m->ResetState();
  }
  reflexes_.Reset();
  adaptation_ = neural::LegAdaptation{};
  input_ = ReflexInput{};
  rf_.fill(0.0);
  ctr_.fill(-1.0);
  heading_ = HeadingState{};
  escape_state_ = EscapeState{};
  belly_state_ = BellyState{};
  // settle phase 2 (SettleParams): network and models settle, no command is sent
  for (int t = 0; t < params_.settle.network_ticks; ++t) {
    network_.Step(neural::LegAdaptation{});
    for (int i = 0; i < kNumLegs; ++i) {
      ctr_[i] = network_.ctr_premotor(static_cast<Leg>(i));
      if (models_[i]) rf_[i] = models_[i]->Predict(ctr_[i]);
    }
  }
  ticks_ = 0;
}

const MotorCommand& AdaptiveController::Step(const SensorFrame& sensors) {
  CheckSensorFrame(sensors);
  if (ticks_ > 0) {
    // without forward models every prediction equals the contact: no error, no leg reflexes; the
    // range-sensor backbone control (climb mode) still acts, so both conditions share it
    const auto& rf = has_forward_models() ? rf_ : sensors.foot_contact;
    input_ = {rf, sensors.foot_contact, ctr_, sensors.front_range, sensors.body_rpy[1]};
    reflexes_.Step(input_, adaptation_);
    if (ticks_ < params_.settle.reflex_off_ticks) adaptation_ = neural::LegAdaptation{};
  }
  // the posture offsets (the body lift) act from the first tick in both conditions
  neural::LegAdaptation applied = adaptation_;
  if (reflex_gain_ != 1.0) ScaleOffsets(reflex_gain_, applied);
  const double belly =
      params_.belly.gain > 0.0 ? StepBelly(params_.belly, sensors, belly_state_) : 0.0;
  for (int i = 0; i < kNumLegs; ++i) {
    applied.ctr_offset_deg[i] += params_.reflex.stance_ctr + belly;
    applied.fti_offset_deg[i] += params_.reflex.stance_fti;
  }
  if (hold_heading_ || escape_) {
    std::array<double, 2> vrn = hold_heading_
                                    ? StepHeading(params_.heading, sensors.body_rpy[2], heading_)
                                    : neural::VrnInputs(neural::Direction::kForward);  // I3, I4
    if (escape_) {
      const auto rise = StepEscape(params_.escape, sensors.front_range, escape_state_);
      for (int k = 0; k < 2; ++k) vrn[k] = std::min(vrn[k] + rise[k], 1.0);
    }
    network_.SetVrnInputs(vrn[0], vrn[1]);
  }
  const MotorCommand& command = network_.Step(applied);
  for (int i = 0; i < kNumLegs; ++i) {
    ctr_[i] = network_.ctr_premotor(static_cast<Leg>(i));
    if (models_[i]) rf_[i] = models_[i]->Predict(ctr_[i]);
  }
  ++ticks_;
  return command;
}

void AdaptiveController::Modulate(double mi, double reflex_gain) {
  if (!(reflex_gain >= 0.0 && reflex_gain <= 2.0)) {
    throw UserError("reflex_gain must be in [0, 2], got " + FormatNumber(reflex_gain));
  }
  network_.SetMi(mi);
  reflex_gain_ = reflex_gain;
}

void AdaptiveController::SwitchGait(std::string_view gait) {
  const double mi = neural::GaitMi(gait);
  if (has_forward_models()) {
    const int slot = GaitSlot(gait);
    for (auto& m : models_) m->SelectGait(slot);
  }
  network_.SetMi(mi);
  reflexes_.SetMi(mi);
}

void AdaptiveController::DescribeSignals(std::vector<SignalInfo>& out) const {
  control::DescribeSignals(NetworkSignals(), out);
  control::DescribeSignals<C>(kAdaptiveSignals, out);
  // the rule in use adds its own state (the columns depend on the rule)
  std::visit([&](const auto& rule) { control::DescribeSignals(RuleSignals(rule), out); },
             reflexes_.rule());
}

void AdaptiveController::AppendSignals(std::vector<double>& row) const {
  control::AppendSignals(NetworkSignals(), network_.signals(), row);
  control::AppendSignals<C>(kAdaptiveSignals, *this, row);
  std::visit([&](const auto& rule) { control::AppendSignals(RuleSignals(rule), rule, row); },
             reflexes_.rule());
}

}  // namespace sarnwalk::control
