#include "sarnwalk/control/adaptive_controller.h"

#include "sarnwalk/common/error.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::control {
namespace {

neural::LocomotionParams NetworkParams(const ControllerConfig& config) {
  neural::LocomotionParams p;
  p.mi = neural::GaitMi(config.gait);
  p.direction = config.direction;
  p.control_period = config.control_period;
  return p;
}

}  // namespace

int GaitSlot(std::string_view gait) {
  if (gait == "wave") return 0;
  if (gait == "tetrapod") return 1;
  if (gait == "caterpillar") return 2;
  throw UserError("the forward models are trained for wave, tetrapod and caterpillar, got gait '" +
                  std::string(gait) + "'");
}

AdaptiveController::AdaptiveController(const ControllerConfig& config)
    : params_(config), network_(NetworkParams(config)) {
  const ReflexSetup setup = MakeReflexSetup(config.reflex, config.gap, config.climb);
  Validate(params_.reflex);
  Validate(params_.gap);
  Validate(params_.climb);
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
  rf_.fill(0.0);
  ctr_.fill(-1.0);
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
    reflexes_.Step({rf, sensors.foot_contact, ctr_, sensors.front_range}, adaptation_);
    if (ticks_ < params_.settle.reflex_off_ticks) adaptation_ = neural::LegAdaptation{};
  }
  // the posture offsets (the body lift) act from the first tick in both conditions
  neural::LegAdaptation applied = adaptation_;
  for (int i = 0; i < kNumLegs; ++i) {
    applied.ctr_offset_deg[i] += params_.reflex.stance_ctr;
    applied.fti_offset_deg[i] += params_.reflex.stance_fti;
  }
  const MotorCommand& command = network_.Step(applied);
  for (int i = 0; i < kNumLegs; ++i) {
    ctr_[i] = network_.ctr_premotor(static_cast<Leg>(i));
    if (models_[i]) rf_[i] = models_[i]->Predict(ctr_[i]);
  }
  ++ticks_;
  return command;
}

}  // namespace sarnwalk::control
