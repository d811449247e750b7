// The controller list, looked up by name: one line per controller.
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/control/autonomous_controller.h"
#include "sarnwalk/control/controller.h"
#include "sarnwalk/control/open_loop_controller.h"

namespace sarnwalk::control {
namespace {

template <class C>
std::unique_ptr<Controller> Make(const ControllerConfig& config) {
  return std::make_unique<C>(config);
}

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kControllers = {
      {.name = "open-loop",
       .doc = "CPG gait player without feedback",
       .make = &Make<OpenLoopController>},
      {.name = "adaptive",
       .doc = "CPG network with forward models and searching, elevation, backbone reflexes",
       .make = &Make<AdaptiveController>,
       .forward_models = true},
      {.name = "autonomous",
       .doc = "the adaptive controller with gait and backbone mode chosen by a terrain-state "
              "estimator",
       .make = &Make<AutonomousController>,
       .forward_models = true,
       .own_gait = true},
  };
  return kControllers;
}

std::string ControllerNames() { return JoinNames(ControllerRegistry()); }

const ControllerEntry& FindController(std::string_view name) {
  return FindByName(ControllerRegistry(), name, "controller");
}

std::unique_ptr<Controller> MakeController(std::string_view name, const ControllerConfig& config) {
  return FindController(name).make(config);
}

}  // namespace sarnwalk::control
