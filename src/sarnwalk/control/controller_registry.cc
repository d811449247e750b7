// The controller list, looked up by name: one line per controller.
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/control/adaptive_controller.h"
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
      {"open-loop", "CPG gait player without feedback", &Make<OpenLoopController>},
      {"adaptive", "CPG network with forward models and searching, elevation, backbone reflexes",
       &Make<AdaptiveController>},
  };
  return kControllers;
}

std::string ControllerNames() { return JoinNames(ControllerRegistry()); }

std::unique_ptr<Controller> MakeController(std::string_view name, const ControllerConfig& config) {
  return FindByName(ControllerRegistry(), name, "controller").make(config);
}

}  // namespace sarnwalk::control
