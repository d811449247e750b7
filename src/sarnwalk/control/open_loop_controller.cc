#include "sarnwalk/control/open_loop_controller.h"

#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::control {

neural::LocomotionParams OpenLoopController::NetworkParams(const ControllerConfig& config) {
  neural::LocomotionParams p;
  p.mi = neural::GaitMi(config.gait);
  p.direction = config.direction;
  p.control_period = config.control_period;
  return p;
}

OpenLoopController::OpenLoopController(const ControllerConfig& config)
    : network_(NetworkParams(config)) {}

void OpenLoopController::Reset() { network_.Reset(); }

const MotorCommand& OpenLoopController::Step(const SensorFrame& /*sensors*/) {
  return network_.Step();
}

void OpenLoopController::DescribeSignals(std::vector<SignalInfo>& out) const {
  control::DescribeSignals(NetworkSignals(), out);
}

void OpenLoopController::AppendSignals(std::vector<double>& row) const {
  control::AppendSignals(NetworkSignals(), network_.signals(), row);
}

}  // namespace sarnwalk::control
