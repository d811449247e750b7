#pragma once
// The open-loop gait player: the CPG-based neural locomotion network (neural/locomotion_network.h,
// Dasgupta et al. 2015 section 2) drives the robot with no sensory feedback. The gait is the CPG's
// modulatory input MI from the gait table (neural/gaits.h); the sensors are ignored. This is the
// baseline the adaptive controller is compared against: on flat ground it walks, at a gap or a
// high step it has no way to react.
#include "sarnwalk/control/controller.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::control {

class OpenLoopController final : public Controller {
 public:
  // throws UserError for an unknown gait or direction.
  explicit OpenLoopController(const ControllerConfig& config);

  std::string_view name() const override { return "open-loop"; }
  void Reset() override;
  const MotorCommand& Step(const SensorFrame& sensors) override;
  // the network's signals (NetworkSignals).
  void DescribeSignals(std::vector<SignalInfo>& out) const override;
  void AppendSignals(std::vector<double>& row) const override;

  const neural::LocomotionNetwork& network() const { return network_; }

 private:
  static neural::LocomotionParams NetworkParams(const ControllerConfig& config);
  neural::LocomotionNetwork network_;
};

}  // namespace sarnwalk::control
