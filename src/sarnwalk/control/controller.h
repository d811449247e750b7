#pragma once
// The controller interface: one Step() per control tick maps the robot's sensors to its 19 motor
// commands (common/amos2.h). Every controller of the project implements it (the open-loop CPG gait
// player and the adaptive controller with forward models), so trials, sweeps and the CLI treat them
// alike. Controllers never see MuJoCo. Step() must not allocate: it runs once per control tick.
// A controller lists the signals it computes (DescribeSignals, AppendSignals), which a trial
// records per tick; it knows nothing of files.
//
// Controllers are looked up by name in one list (controller_registry.cc): adding one is one new
// file and one line.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/behaviour.h"
#include "sarnwalk/control/belly_lift.h"
#include "sarnwalk/control/escape.h"
#include "sarnwalk/control/heading.h"
#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/control/signals.h"
#include "sarnwalk/control/terrain_estimator.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::control {

// How a trial starts, in three phases, one after the other (own additions, not in the paper; the
// reasons and what was measured are in docs/deviations.md):
//   1. `stand_time`: the robot stands in its standing posture while the physics settles its feet
//      onto the ground (sim::Simulation::Reset, before the trial's clock starts);
//   2. `network_ticks`: at the controller's Reset() the locomotion network and the forward models
//      run without sending a command, so that the CPG is on its cycle and the reservoirs have left
//      their start transient (prediction MSE > 1 for ~400 ticks, which the reflexes' accumulators
//      would otherwise take for terrain);
//   3. `reflex_off_ticks`: the first ticks of walking, in which the accumulators run but the
//      reflexes' offsets are discarded while the legs go from standing to walking.
// One section, `settle`, for all three, read by the trial (phase 1) and the controller (2, 3).
struct SettleParams {
  double stand_time = 0.5;     // s
  int network_ticks = 600;     // ticks
  int reflex_off_ticks = 100;  // ticks

  template <class V>
  void Visit(V& v) {
    v("stand_time", stand_time,
      {.unit = "s",
       .lo = 0.0,
       .hi = 10.0,
       .doc = "standing time on the ground before a trial starts"});
    v("network_ticks", network_ticks,
      {.unit = "ticks",
       .lo = 0,
       .hi = 100000,
       .doc = "network and forward-model ticks before the first command"});
    v("reflex_off_ticks", reflex_off_ticks,
      {.unit = "ticks",
       .lo = 0,
       .hi = 1000000,
       .doc = "first ticks of walking in which the reflexes do not act"});
  }
};

// what every controller is configured with.
struct ControllerConfig {
  std::string gait = "tetrapod";      // gait of the table in neural/gaits.h (sets the CPG's MI)
  std::string direction = "forward";  // walking direction (VRN inputs)
  double control_period = 0.0372;     // s per control tick
  // for the adaptive controller: the trained forward models of the six legs (nullptr = none, the
  // control condition) and its reflex parameters (not in the field list: set by the trial)
  const forward_model::LegModels* forward_models = nullptr;
  SettleParams
      settle;  // network_ticks and reflex_off_ticks (not in the field list: set by the trial)
  ReflexParams reflex;
  GapParams gap;
  ClimbParams climb;
  HeadingParams heading;
  EscapeParams escape;
  BellyParams belly;
  // for the autonomous controller (not in the field list: set by the trial)
  TerrainParams terrain;
  AutonomousParams autonomous;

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
  // back to the initial state (start of a trial). A controller is in this state when it is made,
  // so a trial does not call Reset() on a new one.
  virtual void Reset() = 0;
  // one control tick: sensors of the last tick -> motor commands (valid until the next Step).
  virtual const MotorCommand& Step(const SensorFrame& sensors) = 0;
  // the signals of a tick (signals.h): one entry per column, in the order AppendSignals writes.
  virtual void DescribeSignals(std::vector<SignalInfo>& out) const = 0;
  // appends the signals' values of the last Step (after a reset: of the reset state) to `row`.
  // Reads only; allocates only if `row` has to grow. Not called unless a trial records.
  virtual void AppendSignals(std::vector<double>& row) const = 0;
  // what the controller is doing, in a few words, for a video's overlay ("" = nothing to say).
  virtual std::string Status() const { return {}; }
};

// one entry of the controller list.
struct ControllerEntry {
  std::string_view name;
  std::string_view doc;
  std::unique_ptr<Controller> (*make)(const ControllerConfig&);
  bool forward_models = false;  // takes trained forward models (ControllerConfig::forward_models)
  bool own_gait = false;        // chooses its gait and backbone mode itself
};

// every controller, in listing order.
const std::vector<ControllerEntry>& ControllerRegistry();
// "open-loop".
std::string ControllerNames();
// the entry of a controller by name; throws UserError listing the valid names.
const ControllerEntry& FindController(std::string_view name);
// a controller by name; throws UserError listing the valid names, or for a bad config value
// (an unknown gait lists the gaits).
std::unique_ptr<Controller> MakeController(std::string_view name, const ControllerConfig& config);

}  // namespace sarnwalk::control
