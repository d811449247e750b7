#include "sarnwalk/neural/trace.h"

#include "sarnwalk/common/error.h"

namespace sarnwalk::neural {

NetworkTrace RecordNetwork(const LocomotionParams& params, long steps) {
  if (steps < 0) throw UserError("steps must be >= 0, got " + std::to_string(steps));
  LocomotionNetwork net(params);
  NetworkTrace trace;
  trace.control_period = params.control_period;
  trace.signals.reserve(static_cast<size_t>(steps));
  trace.commands.reserve(static_cast<size_t>(steps));
  for (long t = 0; t < steps; ++t) {
    trace.commands.push_back(net.Step());
    trace.signals.push_back(net.signals());
  }
  return trace;
}

}  // namespace sarnwalk::neural
