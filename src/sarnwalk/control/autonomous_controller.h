#pragma once
// The autonomous controller (own addition, beyond the paper): the adaptive controller
// (adaptive_controller.h) with the gait and the backbone mode chosen by the robot itself. In the
// paper a person picks them per course; here the terrain-state estimator (terrain_estimator.h)
// reads the six forward models' errors, the front range sensors and the body pitch every tick,
// and each of its four situations has a gait and a backbone mode (behaviour.h, the `autonomous`
// section):
//
//   situation  meaning                                   default gait / backbone mode
//   flat       none of the others                        wave / climb
//   step       an obstacle or a step ahead, or climbing  wave / climb
//   gap        the ground lost under the front legs      caterpillar / gap
//   rough      every leg's prediction poor               tetrapod / climb
//
// A change of situation switches the gait through the CPG's MI, with the forward models' readout
// of the new gait selected and the rhythm kept (AdaptiveController::SwitchGait), and the backbone
// mode (AdaptiveController::SwitchBackbone), from the next tick on. The estimator starts after
// `settle.reflex_off_ticks` (the start of walking is not terrain); the controller starts in the
// flat behaviour. The choices of the table are the gaits the forward models have readouts for.
// docs/autonomous.md has what was tuned, on which seeds, and the measurements.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/control/behaviour.h"
#include "sarnwalk/control/terrain_estimator.h"

namespace sarnwalk::control {

class AutonomousController final : public Controller {
 public:
  // config.gait and config.reflex.backbone are not used (the flat behaviour starts); the rest as
  // for the adaptive controller. Throws UserError as it does, or for a bad `terrain` or
  // `autonomous` value.
  explicit AutonomousController(const ControllerConfig& config);

  std::string_view name() const override { return "autonomous"; }
  void Reset() override;
  const MotorCommand& Step(const SensorFrame& sensors) override;
  // the adaptive controller's signals, then the estimator's (R, e, l, the evidence, the state)
  // and the behaviour in use (gait slot, backbone mode).
  void DescribeSignals(std::vector<SignalInfo>& out) const override;
  void AppendSignals(std::vector<double>& row) const override;
  // "rough: tetrapod / climb" (the video's overlay).
  std::string Status() const override;

  const AdaptiveController& adaptive() const { return inner_; }
  const TerrainEstimator& estimator() const { return estimator_; }
  Terrain applied() const { return applied_; }  // the situation whose behaviour is in use
  int gait_slot() const { return slots_[static_cast<int>(applied_)]; }  // of the gait in use

 private:
  // the adaptive controller's configuration: the flat behaviour; checks `terrain`, `autonomous`.
  static ControllerConfig Inner(const ControllerConfig& config);
  void Apply(Terrain t);

  AutonomousParams table_;
  AdaptiveController inner_;
  TerrainEstimator estimator_;
  int quiet_ticks_ = 0;  // settle.reflex_off_ticks
  long ticks_ = 0;
  Terrain applied_ = Terrain::kFlat;
  std::array<int, static_cast<int>(Terrain::kCount)> slots_{};  // gait slot per situation
};

}  // namespace sarnwalk::control
