#pragma once
// One trial: a course, a controller and a gait, run in simulation for a duration; the metrics of
// the run (success, traverse time, distance, fall, ...) in a result (trial_result.h), and
// optionally the per-tick time series of sensors, motor commands and every signal the controller
// computes (SeriesDictionary). Recording only reads: a trial's numbers are the same with or
// without it.
//
// A trial is resolved once (ResolveTrial): its course with the course parameters, the gait and the
// backbone mode (the course's defaults, sim/course.h CourseDefaults, unless the parameters name
// them) and the controller's configuration, all checked. Validation, RunTrial, SummaryJson, the
// sweep and the CLI work on that one resolved trial.
//
// Each tick: the controller's command, one simulation step, the metrics (trial_metrics.h), then
// the fall rule, the goal rule and the stall rule (trial_rules.h, where they are defined).
//
// The start pose: the course's start, moved back along its heading by a distance drawn uniformly
// from [0, start_shift] and turned by an angle drawn uniformly from +-start_yaw_spread (own
// addition; the original climbing demos start yawed by -5 deg): so the seeds of a fixed course are
// different trials (the CPG phase at the first contact with the obstacle, the angle of approach),
// not one run repeated. Drawn from the seed on a stream of its own (not the terrain's).
//
// A numerical failure (MuJoCo warning, NaN, blow-up; sim/simulation.h) ends the trial with status
// "unstable" and a reason: it is part of the result, never an exception. Same parameters and seed
// give a bit-identical result (all fields but the wall-clock ones).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/control/controller.h"
#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/experiment/trial_metrics.h"
#include "sarnwalk/experiment/trial_result.h"
#include "sarnwalk/experiment/trial_rules.h"
#include "sarnwalk/forward_model/forward_model.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::experiment {

struct TrialParams {
  std::string course = "flat";             // course name (sim/course.h)
  std::vector<std::string> course_params;  // "name=value" course parameters
  std::string controller = "open-loop";    // controller name (control/controller.h)
  std::string gait;                        // gait name (neural/gaits.h); "" = the course's
  double duration = 20.0;                  // s of simulated time
  std::uint64_t seed = 1;                  // random terrain (and any other randomness)
  double start_shift = 0.1;                // m, largest seeded move back of the start
  double start_yaw_spread = 5.0;           // deg, largest seeded turn of the start heading
  bool record_series = false;              // keep the per-tick time series
  bool stop_at_goal = false;               // end the trial when the goal line is crossed
  double fall_tilt_deg = 60.0;             // deg, |roll| or |pitch| beyond it is a fall
  double fall_drop = 0.07;                 // m, body drop below its start height that is a fall
  double stall_time = 0.0;                 // s without progress that ends the trial; 0 = never
  double stall_progress = 0.02;            // m, the least gain that counts as progress
  sim::SimParams sim;                      // physics timing
  // the adaptive controller (control/adaptive_controller.h)
  // a kind of forward_model/registry.h, or none (the control condition)
  std::string forward_model = std::string(forward_model::kDefaultForwardModel);
  std::string backbone = "auto";  // auto (the course's default), none, gap, climb
  control::SettleParams settle;   // how the trial starts (control/controller.h)
  control::ReflexParams reflex;
  control::GapParams gap;
  control::ClimbParams climb;
  control::HeadingParams heading;
  control::EscapeParams escape;
  control::BellyParams belly;
  // the autonomous controller (control/autonomous_controller.h)
  control::TerrainParams terrain;
  control::AutonomousParams autonomous;
  // the trained forward models (not a field: loaded by the caller, see model_cache.h)
  std::shared_ptr<const forward_model::LegModels> models;

  template <class V>
  void Visit(V& v) {
    v("course", course, {.unit = "", .doc = "course name"});
    v("controller", controller, {.unit = "", .doc = "controller name"});
    v("gait", gait, {.unit = "", .doc = "gait of the gait table"});
    v("duration", duration,
      {.unit = "s",
       .lo = 0.0,
       .hi = 3600.0,
       .lo_open = true,
       .doc = "simulated time of the trial"});
    v("seed", seed, {.unit = "", .doc = "seed of the random terrain and the start pose"});
    v("start_shift", start_shift,
      {.unit = "m",
       .lo = 0.0,
       .hi = 0.5,
       .doc = "the start moves back by a seeded distance up to this"});
    v("start_yaw_spread", start_yaw_spread,
      {.unit = "deg",
       .lo = 0.0,
       .hi = 45.0,
       .doc = "the start heading turns by a seeded angle within +- this"});
    v("record_series", record_series, {.unit = "", .doc = "keep the per-tick time series"});
    v("stop_at_goal", stop_at_goal, {.doc = "end the trial when the goal line is crossed"});
    v("fall_tilt_deg", fall_tilt_deg,
      {.unit = "deg", .lo = 10.0, .hi = 180.0, .doc = "roll or pitch beyond it counts as a fall"});
    v("fall_drop", fall_drop,
      {.unit = "m",
       .lo = 0.01,
       .hi = 10.0,
       .doc = "body drop below its start height that counts as a fall"});
    v("stall_time", stall_time,
      {.unit = "s",
       .lo = 0.0,
       .hi = 3600.0,
       .doc = "a trial without progress toward the goal (or up) for this long ends as a "
              "time-out; 0 = never"});
    v("stall_progress", stall_progress,
      {.unit = "m",
       .lo = 0.0,
       .hi = 1.0,
       .lo_open = true,
       .doc = "the least gain toward the goal or in height that counts as progress"});
    v.Section("sim", sim);
    v("forward_model", forward_model,
      {.doc = "forward model of the adaptive controller",
       .choices = forward_model::kForwardModelOrNoneChoices});
    v("backbone", backbone,
      {.doc = "backbone control of the adaptive controller",
       .choices = {"auto", "none", "gap", "climb"}});
    v.Section("settle", settle);
    v.Section("reflex", reflex);
    v.Section("gap", gap);
    v.Section("climb", climb);
    v.Section("heading", heading);
    v.Section("escape", escape);
    v.Section("belly", belly);
    v.Section("terrain", terrain);
    v.Section("autonomous", autonomous);
  }
};

// trial parameters with the course's CourseDefaults::sets applied to the built-in defaults, and
// `course` set; throws UserError for an unknown course (listing the valid ones).
TrialParams TrialDefaultsFor(std::string_view course);

// a trial with everything its parameters leave to the course resolved, and checked (ResolveTrial).
struct ResolvedTrial {
  TrialParams params;                   // as given ("" gait and "auto" backbone stay so)
  std::unique_ptr<sim::Course> course;  // params.course with params.course_params applied
  // what the controller is made with: the resolved gait and backbone mode, the forward models
  control::ControllerConfig controller;

  const std::string& gait() const { return controller.gait; }
  const std::string& backbone() const { return controller.reflex.backbone; }
  // whether the controller takes trained forward models (its registry entry says so, and
  // forward_model is not "none").
  bool needs_models() const;
  // gives the trial its forward models (params.models and the controller's); throws UserError if
  // they are not of the kind params.forward_model names.
  void UseModels(std::shared_ptr<const forward_model::LegModels> models);
};

// resolves and checks a trial: the trial parameters' ranges, the course and its parameters, the
// controller's name, the gait (with forward models also one they are trained for) and, if
// params.models is set and needed, their kind. Throws UserError naming the bad value and the valid
// ones. The forward models may come later (UseModels): callers resolve first to fail before
// anything is loaded, trained or written. Makes no controller (making one runs its pre-roll):
// RunTrial makes the trial's one.
ResolvedTrial ResolveTrial(const TrialParams& params);
// ResolveTrial with the resolved trial dropped: only the checks.
void ValidateTrial(const TrialParams& params);

// optional observers of a running trial (called from the trial's thread).
struct TrialHooks {
  // every `progress_every` ticks: simulated time so far and the duration (s).
  std::function<void(double time_s, double duration_s)> progress;
  long progress_every = 100;
  // after the reset and after every control tick (for rendering), with the trial's controller.
  std::function<void(const sim::Simulation&, const control::Controller&)> on_tick;
  // the tick's row of the time series (values in the order of `columns`, the names of
  // SeriesDictionary, the same object on every call), just before each on_tick. Setting it makes
  // the trial compute the rows even if it does not keep them (record_series false).
  std::function<void(const std::vector<std::string>& columns, const std::vector<double>& row)>
      on_row;
};

// one running trial, a tick at a time: its world, controller and simulation, the metrics and the
// rules. RunTrial is `while (run.Tick()) {}` and Finish(); stepping it from outside (the Python
// package's Gymnasium environments and live viewer) gives the same ticks. Keeps references to
// `trial` and `hooks`, which must outlive it. Throws UserError as RunTrial (but does not check for
// forward models: RunTrial does).
class TrialRun {
 public:
  TrialRun(const ResolvedTrial& trial, const std::string& robot_xml, const TrialHooks& hooks,
           const sim::SensorOptions& sensors = {});
  // one control tick; false once the trial has ended (duration, instability, fall, goal).
  bool Tick();
  // one control tick with `command` instead of the controller's (which does not step): for an
  // agent that sends the 19 motor commands itself. The same rules end the trial.
  bool TickWith(const MotorCommand& command);
  // the result of the ticks so far (without the wall-clock fields); the run is used up.
  TrialResult Finish();
  // the same as a copy, the run goes on.
  TrialResult Summary() const;

  const SensorFrame& frame() const { return frame_; }  // the sensors after the last tick
  sim::Simulation& sim() { return sim_; }
  const sim::Simulation& sim() const { return sim_; }
  control::Controller& controller() { return *controller_; }
  const sim::CourseWorld& world() const { return world_; }
  long ticks() const { return r_.ticks; }
  long max_ticks() const { return max_ticks_; }

 private:
  void Record(const MotorCommand& command);
  bool Advance(const MotorCommand& command);  // the tick after the command
  void WriteEnd(TrialResult& r) const;        // the metrics and the end of the run into r
  double FrontX() const;  // m, the front body's centre along x (the terrain truth's reference)

  const TrialParams& p_;
  const TrialHooks& hooks_;
  const sim::CourseWorld world_;
  const std::unique_ptr<control::Controller> controller_;
  sim::Simulation sim_;
  const long max_ticks_;
  SensorFrame frame_;
  TrialMetrics metrics_;
  const FallRule fall_;
  StallRule stall_;
  TrialResult r_;
  const bool rows_;  // the series' rows are computed (kept, or given to hooks_.on_row)
  std::vector<std::string> columns_;
  std::vector<double> sinks_, row_;
};

// runs a resolved trial with the robot model text `robot_xml` (models/amos2.xml). Throws UserError
// if it needs forward models and has none; numerical trouble is reported in the result. The leg IR
// rangefinders, which no controller reads, are cast only if the trial records its series or has an
// on_tick or on_row hook (sim::SensorOptions): a bare trial, as in an experiment, runs without
// them, with the same result.
TrialResult RunTrial(const ResolvedTrial& trial, const std::string& robot_xml,
                     const TrialHooks& hooks = {});
// RunTrial(ResolveTrial(params), robot_xml, hooks).
TrialResult RunTrial(const TrialParams& params, const std::string& robot_xml,
                     const TrialHooks& hooks = {});

// the columns of the time series, in order, with their units and meanings (control/signals.h):
// time_s, x, y, z, roll, pitch, yaw, angle_<motor> x 19, contact_<leg> x 6, range_FR, range_FL,
// ir_<leg> x 6, cmd_<motor> x 19, then the signals of `controller` (Controller::DescribeSignals).
// Row 0 is the start (the reset controller, the standing robot); row t the sensors after tick t's
// command and the signals the controller computed in tick t (from the sensors of row t - 1).
std::vector<control::SignalInfo> SeriesDictionary(const control::Controller& controller);
// the names of the series columns of `trial` (SeriesDictionary of its controller). Makes the
// controller (with its pre-roll): the columns of the reflex rule depend on the forward models'
// kind, so a trial that needs forward models must have them (UserError otherwise, as RunTrial).
std::vector<std::string> SeriesColumns(const ResolvedTrial& trial);
// the dictionary as CSV text: a header name,unit,meaning,symbol and one line per column.
std::string DictionaryCsv(const std::vector<control::SignalInfo>& dictionary);

// the summary as a JSON object text (no time series), keys in alphabetical order: the result's
// fields (trial_result.h, NaN as null); the course, its parameters with the defaults resolved
// ("course_params") and every trial parameter ("trial_params", the keys of `run --show-config`);
// the controller and the resolved gait, for the adaptive controller also the forward model and
// the resolved backbone mode; duration_s, seed, and the provenance (provenance.h).
std::string SummaryJson(const ResolvedTrial& trial, const TrialResult& result);

// the text of the robot model file: `path` if it exists, else `path` relative to the parent of the
// executable's directory (a build directory inside the source tree). Throws UserError naming both
// if neither.
std::string ReadRobotModel(const std::string& path = "models/amos2.xml");

}  // namespace sarnwalk::experiment
