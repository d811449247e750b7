#pragma once
// The controller interface: one Step() per control tick maps the robot's sensors to its 19 motor
// commands (common/amos2.h). Every controller of the project implements it (the open-loop CPG gait
// player and the adaptive controller with forward models), so trials, sweeps and the CLI treat them
// alike. Controllers never see MuJoCo. Step() must not allocate: it runs once per control tick.
//
// Controllers are looked up by name in one list (controller_registry.cc): adding one is one new
// file and one line.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::control {

// what every controller is configured with.
struct ControllerConfig {
  std::string gait = "tetrapod";      // gait of the table in neural/gaits.h (sets the CPG's MI)
  std::string direction = "forward";  // walking direction (VRN inputs)
  double control_period = 0.0372;     // s per control tick
  // for the adaptive controller: the trained forward models of the six legs (nullptr = none, the
  // control condition) and its reflex parameters (not in the field list: set by the trial)
  const forward_model::LegModels* forward_models = nullptr;
  int warmup_ticks = 100;  // ticks before the reflexes act (the reservoirs settle first)
  ReflexParams reflex;
  GapParams gap;
  ClimbParams climb;

  template <class V>
  void Visit(V& v) {
    v("gait", gait, {.unit = "", .doc = "gait of the gait table (neural/gaits.h)"});
    v("direction", direction,
      {.unit = "",
       .doc = "walking direction",
       .choices = {"forward", "backward", "left", "right"}});
    v("control_period", control_period,
      {.unit = "s", .lo = 0.001, .hi = 1.0, .doc = "time per control tick"});
  }
};

class Controller {
 public:
  virtual ~Controller() = default;
  // the registry name ("open-loop").
  virtual std::string_view name() const = 0;
  // back to the initial state (start of a trial).
  virtual void Reset() = 0;
  // one control tick: sensors of the last tick -> motor commands (valid until the next Step).
  virtual const MotorCommand& Step(const SensorFrame& sensors) = 0;
};

// one entry of the controller list.
struct ControllerEntry {
  std::string_view name;
  std::string_view doc;
  std::unique_ptr<Controller> (*make)(const ControllerConfig&);
};

// every controller, in listing order.
const std::vector<ControllerEntry>& ControllerRegistry();
// "open-loop".
std::string ControllerNames();
// a controller by name; throws UserError listing the valid names, or for a bad config value
// (an unknown gait lists the gaits).
std::unique_ptr<Controller> MakeController(std::string_view name, const ControllerConfig& config);

}  // namespace sarnwalk::control
