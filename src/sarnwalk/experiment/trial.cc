#include "sarnwalk/experiment/trial.h"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"
#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/experiment/provenance.h"
#include "sarnwalk/experiment/trial_metrics.h"
#include "sarnwalk/experiment/trial_rules.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// what making the controller would refuse, checked without making it: its name and its gait. The
// rest that the controllers' constructors check is checked with the trial parameters (their
// ranges and choices: the reflex, gap, climb and heading sections, the backbone mode, the control
// period); the walking direction is always forward.
void CheckController(const std::string& name, const std::string& gait) {
  control::FindController(name);  // throws for an unknown name, listing the controllers
  neural::GaitMi(gait);           // throws for an unknown gait, listing the gaits
}

// what a trial records of one tick besides the controller's signals.
struct TickSample {
  const SensorFrame* frame;
  const MotorCommand* command;
  int terrain_truth;  // sim::TerrainTruth under and ahead of the front body
};

// m: the terrain truth covers the stretch from the front body's centre this far ahead, the reach
// of the front feet (about 0.1 m) and of the range sensors' view of a face.
constexpr double kTruthAhead = 0.25;

constexpr std::array<std::string_view, 2> kRangeNames = {"FR", "FL"};

// the sensors, the body pose and the motor commands (the first columns of series.csv).
constexpr control::Signal<TickSample> kTickSignals[] = {
    {.name = "time_s",
     .unit = "s",
     .meaning = "simulated time since the start of the trial",
     .symbol = "t",
     .read = [](const TickSample& s, int) { return s.frame->time; }},
    {.name = "x",
     .unit = "m",
     .meaning = "body position x, world frame",
     .read = [](const TickSample& s, int) { return s.frame->body_position[0]; }},
    {.name = "y",
     .unit = "m",
     .meaning = "body position y, world frame",
     .read = [](const TickSample& s, int) { return s.frame->body_position[1]; }},
    {.name = "z",
     .unit = "m",
     .meaning = "body position z (height), world frame",
     .read = [](const TickSample& s, int) { return s.frame->body_position[2]; }},
    {.name = "roll",
     .unit = "rad",
     .meaning = "body roll",
     .read = [](const TickSample& s, int) { return s.frame->body_rpy[0]; }},
    {.name = "pitch",
     .unit = "rad",
     .meaning = "body pitch (+ = nose up)",
     .read = [](const TickSample& s, int) { return s.frame->body_rpy[1]; }},
    {.name = "yaw",
     .unit = "rad",
     .meaning = "body yaw",
     .read = [](const TickSample& s, int) { return s.frame->body_rpy[2]; }},
    {.name = "angle",
     .meaning = "joint angle sensor, normalized like the motor command (BJ: the backbone angle)",
     .read = [](const TickSample& s, int m) { return s.frame->joint_angle[m]; },
     .index_names = control::kPerMotor},
    {.name = "contact",
     .meaning = "foot contact sensor, 0 = none, 1 = full stance load",
     .symbol = "FC",
     .read = [](const TickSample& s, int leg) { return s.frame->foot_contact[leg]; },
     .index_names = control::kPerLeg},
    {.name = "range",
     .meaning = "front range sensor (ultrasonic), 1 = near, 0 = nothing in range",
     .symbol = "US",
     .read = [](const TickSample& s, int i) { return s.frame->front_range[i]; },
     .index_names = kRangeNames},
    {.name = "ir",
     .meaning = "leg infrared range sensor, 1 = near, 0 = nothing in range",
     .read = [](const TickSample& s, int leg) { return s.frame->leg_ir[leg]; },
     .index_names = control::kPerLeg},
    {.name = "cmd",
     .meaning = "motor command sent in this tick, normalized [-1, 1] (cmd_BJ: the backbone)",
     .read = [](const TickSample& s, int m) { return (*s.command)[m]; },
     .index_names = control::kPerMotor},
    {.name = "terrain_truth",
     .meaning =
         "the terrain under and up to 0.25 m ahead of the front body, from the course's "
         "listed stretches (the mixed course): 0 flat, 1 rough, 2 stairs, 3 obstacle, 4 gap, "
         "the later of two; -1 = none listed",
     .read = [](const TickSample& s, int) { return static_cast<double>(s.terrain_truth); }},
    {.name = "trunk_contact",
     .meaning = "1 if the rear / front box of the trunk touched the ground in this tick (any "
                "physics step), else 0: a belly on an edge (own addition, read by the belly lift)",
     .read = [](const TickSample& s, int k) { return s.frame->trunk_contact[k]; },
     .index_names = kTrunkNames},
};

// one CSV field, quoted if it has a comma, quote or line break.
std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

// throws UserError if `trial` needs forward models and has none.
void RequireModels(const ResolvedTrial& trial) {
  if (trial.needs_models() && trial.controller.forward_models == nullptr) {
    throw UserError(
        "the adaptive controller needs trained forward models (--model FILE), or "
        "--forward-model none for the control condition");
  }
}

// the course's start pose moved back and turned by the seeded amounts (trial.h, start pose).
sim::CourseWorld PlaceStart(const sim::CourseWorld& world, const TrialParams& p) {
  constexpr std::uint64_t kStartStream = 0x5354415254ULL;  // "START": not the terrain's draws
  Rng rng(p.seed ^ kStartStream);
  const double back = rng.Uniform(0.0, p.start_shift);
  const double turn = rng.Uniform(-1.0, 1.0) * p.start_yaw_spread * std::numbers::pi / 180.0;
  sim::CourseWorld placed = world;
  placed.start_x -= back * std::cos(world.start_yaw);
  placed.start_y -= back * std::sin(world.start_yaw);
  placed.start_yaw += turn;
  return placed;
}

}  // namespace

TrialRun::TrialRun(const ResolvedTrial& trial, const std::string& robot_xml,
                   const TrialHooks& hooks, const sim::SensorOptions& sensors)
    : p_(trial.params),
      hooks_(hooks),
      world_(trial.course->Build(p_.seed)),
      controller_(control::MakeController(p_.controller, trial.controller)),
      // the goal (exit square, goal line) stays the course's; only the robot's start pose moves
      sim_(robot_xml, PlaceStart(world_, p_), p_.sim, sensors),
      max_ticks_(std::lround(p_.duration / p_.sim.control_period)),
      frame_(sim_.Reset()),  // a new controller is already reset (control/controller.h)
      metrics_(frame_),
      fall_(p_.fall_tilt_deg, p_.fall_drop, frame_.body_position[2], world_.drop_allowance),
      stall_(p_.stall_time, p_.stall_progress, world_, frame_),
      rows_(p_.record_series || hooks_.on_row) {
  r_.goal_x_m = world_.goal_x;
  r_.traverse_time_s = kNaN;
  r_.fall_time_s = kNaN;
  if (rows_) {
    std::vector<control::SignalInfo> dictionary = SeriesDictionary(*controller_);
    for (const auto& c : dictionary) columns_.push_back(c.name);
    row_.reserve(columns_.size());
    if (p_.record_series) {
      r_.series_dictionary = std::move(dictionary);
      r_.series.columns = columns_;
      r_.series.rows.reserve(static_cast<size_t>(max_ticks_ + 1));
    }
    Record(sim_.command());
  }
  if (hooks_.on_tick) hooks_.on_tick(sim_, *controller_);
}

void TrialRun::Record(const MotorCommand& command) {
  row_.clear();
  const int truth = sim::TerrainTruth(world_, FrontX(), kTruthAhead);  // -1 without sections
  control::AppendSignals<TickSample>(kTickSignals, {&frame_, &command, truth}, row_);
  controller_->AppendSignals(row_);
  if (p_.record_series) r_.series.rows.push_back(row_);
  if (hooks_.on_row) hooks_.on_row(columns_, row_);
}

bool TrialRun::Tick() {
  if (r_.ticks >= max_ticks_) return false;
  return Advance(controller_->Step(frame_));
}

bool TrialRun::TickWith(const MotorCommand& command) {
  if (r_.ticks >= max_ticks_) return false;
  return Advance(command);
}

bool TrialRun::Advance(const MotorCommand& command) {
  frame_ = sim_.Step(command);
  if (sim_.status() != sim::SimStatus::kOk) {
    r_.status = "unstable";
    r_.reason = sim_.status_reason();
    return false;
  }
  ++r_.ticks;
  if (rows_) Record(command);
  sim_.FootPenetrations(sinks_);
  metrics_.AddTick(frame_, sinks_);
  if (hooks_.on_tick) hooks_.on_tick(sim_, *controller_);
  if (hooks_.progress && hooks_.progress_every > 0 && r_.ticks % hooks_.progress_every == 0) {
    hooks_.progress(frame_.time, p_.duration);
  }
  if (std::string fall = fall_.Check(frame_); !fall.empty()) {
    r_.fell = true;
    r_.fall_time_s = frame_.time;
    r_.reason = std::move(fall);
    return false;
  }
  if (!r_.success && AtGoal(world_, frame_)) {
    r_.success = true;
    r_.traverse_time_s = frame_.time;
    if (p_.stop_at_goal) return false;
  }
  if (!r_.success) {
    if (std::string stall = stall_.Check(frame_); !stall.empty()) {
      r_.reason = std::move(stall);
      return false;
    }
  }
  return true;
}

TrialResult TrialRun::Finish() {
  WriteEnd(r_);
  return std::move(r_);
}

TrialResult TrialRun::Summary() const {
  TrialResult r = r_;
  WriteEnd(r);
  return r;
}

double TrialRun::FrontX() const { return sim_.data()->xpos[3 * sim_.front_body_id()]; }

void TrialRun::WriteEnd(TrialResult& r) const {
  metrics_.WriteTo(frame_, r);
  r.warnings = sim_.warning_count();
  const sim::TerrainSection* section = sim::SectionAt(world_, FrontX());
  r.end_section = section ? section->kind : "";
}

bool ResolvedTrial::needs_models() const {
  return control::FindController(params.controller).forward_models &&
         params.forward_model != forward_model::kNoForwardModel;
}

void ResolvedTrial::UseModels(std::shared_ptr<const forward_model::LegModels> models) {
  const std::string kind((*models)[0]->name());
  if (kind != params.forward_model) {
    throw UserError("the forward models are of kind '" + kind + "', but --forward-model is '" +
                    params.forward_model + "'");
  }
  params.models = std::move(models);
  controller.forward_models = params.models.get();
}

TrialParams TrialDefaultsFor(std::string_view course) {
  const auto& sets = sim::FindCourse(course).defaults.sets;
  TrialParams p;
  io::Configure(p, {}, std::vector<std::string>(sets.begin(), sets.end()));
  p.course = std::string(course);
  return p;
}

ResolvedTrial ResolveTrial(const TrialParams& params) {
  ResolvedTrial t;
  t.params = params;
  Validate(t.params);
  t.course = sim::MakeCourse(params.course, params.course_params);
  const sim::CourseDefaults& defaults = sim::FindCourse(params.course).defaults;
  control::ControllerConfig& c = t.controller;
  c.gait = params.gait.empty() ? std::string(defaults.gait) : params.gait;
  c.control_period = params.sim.control_period;
  c.settle = params.settle;
  t.params.sim.settle_time = params.settle.stand_time;  // settle phase 1, in the simulation
  c.reflex = params.reflex;
  c.reflex.backbone = params.backbone == "auto" ? std::string(defaults.backbone) : params.backbone;
  c.gap = params.gap;
  c.climb = params.climb;
  c.heading = params.heading;
  c.escape = params.escape;
  c.belly = params.belly;
  c.terrain = params.terrain;
  c.autonomous = params.autonomous;
  CheckController(params.controller, c.gait);
  if (t.needs_models()) {
    control::GaitSlot(c.gait);  // throws for a gait the forward models are not trained for
    if (params.models) t.UseModels(params.models);
  }
  return t;
}

void ValidateTrial(const TrialParams& params) { ResolveTrial(params); }

std::vector<control::SignalInfo> SeriesDictionary(const control::Controller& controller) {
  std::vector<control::SignalInfo> d;
  control::DescribeSignals<TickSample>(kTickSignals, d);
  controller.DescribeSignals(d);
  return d;
}

std::string DictionaryCsv(const std::vector<control::SignalInfo>& dictionary) {
  std::string out = "name,unit,meaning,symbol\n";
  for (const auto& c : dictionary) {
    out += CsvField(c.name) + "," + CsvField(c.unit) + "," + CsvField(c.meaning) + "," +
           CsvField(c.symbol) + "\n";
  }
  return out;
}

std::vector<std::string> SeriesColumns(const ResolvedTrial& trial) {
  RequireModels(trial);
  const auto controller = control::MakeController(trial.params.controller, trial.controller);
  std::vector<std::string> names;
  for (const auto& c : SeriesDictionary(*controller)) names.push_back(c.name);
  return names;
}

TrialResult RunTrial(const ResolvedTrial& trial, const std::string& robot_xml,
                     const TrialHooks& hooks) {
  RequireModels(trial);
  const auto wall_start = std::chrono::steady_clock::now();
  const bool observed = trial.params.record_series || hooks.on_tick || hooks.on_row;
  TrialRun run(trial, robot_xml, hooks, {.leg_ir = observed});
  while (run.Tick()) {
  }
  TrialResult r = run.Finish();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.realtime_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  if (hooks.progress) hooks.progress(r.sim_time_s, trial.params.duration);
  return r;
}

TrialResult RunTrial(const TrialParams& params, const std::string& robot_xml,
                     const TrialHooks& hooks) {
  return RunTrial(ResolveTrial(params), robot_xml, hooks);
}

std::string SummaryJson(const ResolvedTrial& trial, const TrialResult& result) {
  const TrialParams& p = trial.params;
  nlohmann::json j = ResultJson(result);
  j["course"] = p.course;
  j["course_params"] = io::ToJson(trial.course->Fields());
  // the stretches of a mixed course, as the trial's seed drew them
  if (const sim::CourseWorld world = trial.course->Build(p.seed); !world.sections.empty()) {
    nlohmann::json sections = nlohmann::json::array();
    for (const sim::TerrainSection& s : world.sections) {
      sections.push_back(
          {{"kind", s.kind}, {"x0", s.x0}, {"x1", s.x1}, {"size", s.size}, {"level", s.level}});
    }
    j["course_sections"] = std::move(sections);
  }
  j["provenance"] = Provenance();
  TrialParams listed = p;
  j["trial_params"] = io::ToJson(Flatten(listed));  // every key of `run --show-config`
  j["controller"] = p.controller;
  const control::ControllerEntry& entry = control::FindController(p.controller);
  j["gait"] = entry.own_gait ? "autonomous" : trial.gait();
  if (entry.forward_models) {
    j["forward_model"] = p.forward_model;
    j["backbone"] = entry.own_gait ? "autonomous" : trial.backbone();
  }
  j["duration_s"] = p.duration;
  j["seed"] = p.seed;
  return j.dump(2) + "\n";
}

std::string ReadRobotModel(const std::string& path) {
  std::filesystem::path tried;
  const std::filesystem::path found = io::FindProjectFile(path, &tried);
  if (!found.empty()) return io::ReadFile(found);
  throw UserError("robot model '" + path + "' not found" +
                  (tried.empty() ? std::string() : " (also tried '" + tried.string() + "')"));
}

}  // namespace sarnwalk::experiment
