#include "sarnwalk/control/autonomous_controller.h"

namespace sarnwalk::control {
namespace {

using C = AutonomousController;

double Index(auto e) { return static_cast<double>(static_cast<int>(e)); }

// the estimator's signals and the behaviour in use (after the adaptive controller's).
constexpr Signal<C> kAutonomousSignals[] = {
    {.name = "terrain_range",
     .meaning = "terrain estimator: range envelope, the front range sensors' peak with decay",
     .symbol = "R",
     .read = [](const C& c, int) { return c.estimator().range_envelope(); }},
    {.name = "terrain_error",
     .meaning = "terrain estimator: error level, low-passed mean |Delta| of the six legs",
     .symbol = "e",
     .read = [](const C& c, int) { return c.estimator().error_level(); }},
    {.name = "terrain_loss",
     .meaning =
         "terrain estimator: front-foot loss, low-passed mean max(Delta, 0) of R0 and L0 less "
         "the mean |Delta| of the other legs",
     .symbol = "l",
     .read = [](const C& c, int) { return c.estimator().front_loss(); }},
    {.name = "terrain_evidence",
     .meaning = "terrain estimator: 1 = the situation's evidence counts in this tick",
     .symbol = "",
     .read = [](const C& c,
                int k) { return c.estimator().evidence(static_cast<Terrain>(k)) ? 1.0 : 0.0; },
     .index_names = kTerrainNames},
    {.name = "terrain_state",
     .meaning = "terrain estimator: the situation, 0 flat, 1 step, 2 gap, 3 rough",
     .symbol = "",
     .read = [](const C& c, int) { return Index(c.estimator().state()); }},
    {.name = "gait_slot",
     .meaning = "gait in use: 0 wave, 1 tetrapod, 2 caterpillar",
     .symbol = "",
     .read = [](const C& c, int) { return static_cast<double>(c.gait_slot()); }},
    {.name = "backbone_mode",
     .meaning = "backbone mode in use: 0 none, 1 gap, 2 climb",
     .symbol = "",
     .read = [](const C& c, int) { return Index(c.adaptive().backbone_mode()); }},
};

}  // namespace

ControllerConfig AutonomousController::Inner(const ControllerConfig& config) {
  ControllerConfig inner = config;
  Validate(inner.terrain);
  Validate(inner.autonomous);
  const Behaviour flat = BehaviourOf(config.autonomous, Terrain::kFlat);
  inner.gait = std::string(flat.gait);
  inner.reflex.backbone = std::string(kBackboneModeNames[static_cast<int>(flat.backbone)]);
  return inner;
}

AutonomousController::AutonomousController(const ControllerConfig& config)
    : table_(config.autonomous),
      inner_(Inner(config)),
      estimator_(config.terrain, config.control_period),
      quiet_ticks_(config.settle.reflex_off_ticks) {
  for (int k = 0; k < static_cast<int>(Terrain::kCount); ++k) {
    slots_[k] = GaitSlot(BehaviourOf(table_, static_cast<Terrain>(k)).gait);
  }
}

void AutonomousController::Reset() {
  Apply(Terrain::kFlat);  // before the adaptive controller's pre-roll, which runs in its gait
  inner_.Reset();
  estimator_.Reset();
  ticks_ = 0;
}

void AutonomousController::Apply(Terrain t) {
  const Behaviour b = BehaviourOf(table_, t);
  inner_.SwitchGait(b.gait);
  inner_.SwitchBackbone(b.backbone);
  applied_ = t;
}

const MotorCommand& AutonomousController::Step(const SensorFrame& sensors) {
  const MotorCommand& command = inner_.Step(sensors);
  if (ticks_ >= quiet_ticks_) {
    const Terrain t = estimator_.Step(inner_.reflex_input());  // this tick's, pitch included
    if (t != applied_) Apply(t);                               // acts from the next tick on
  }
  ++ticks_;
  return command;
}

std::string AutonomousController::Status() const {
  const Behaviour b = BehaviourOf(table_, applied_);
  return std::string(kTerrainNames[static_cast<int>(applied_)]) + ": " + std::string(b.gait) +
         " / " + std::string(kBackboneModeNames[static_cast<int>(b.backbone)]);
}

void AutonomousController::DescribeSignals(std::vector<SignalInfo>& out) const {
  inner_.DescribeSignals(out);
  control::DescribeSignals<C>(kAutonomousSignals, out);
}

void AutonomousController::AppendSignals(std::vector<double>& row) const {
  inner_.AppendSignals(row);
  control::AppendSignals<C>(kAutonomousSignals, *this, row);
}

}  // namespace sarnwalk::control
