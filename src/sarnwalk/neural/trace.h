#pragma once
// Records the open-loop locomotion network for a number of ticks (no robot attached): the data
// behind `sarnwalk cpg`.
#include <vector>

#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::neural {

struct NetworkTrace {
  double control_period = 0.0372;            // s per tick
  std::vector<LocomotionSignals> signals;    // one per tick
  std::vector<MotorCommand> commands;        // one per tick
};

// runs a fresh network for `steps` ticks; throws UserError for invalid params or steps < 0.
NetworkTrace RecordNetwork(const LocomotionParams& params, long steps);

}  // namespace sarnwalk::neural
