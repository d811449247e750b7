#include "sarnwalk/experiment/trial.h"

#include <unistd.h>

#include <algorithm>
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
#include "sarnwalk/control/controller.h"
#include "sarnwalk/experiment/provenance.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

control::ControllerConfig ControllerConfigOf(const TrialParams& p) {
  const CourseDefaults& d = DefaultsOf(p.course);
  control::ControllerConfig c;
  c.gait = p.gait.empty() ? std::string(d.gait) : p.gait;
  c.control_period = p.sim.control_period;
  c.warmup_ticks = p.warmup_ticks;
  c.reflex = p.reflex;
  c.reflex.backbone = p.backbone == "auto" ? std::string(d.backbone) : p.backbone;
  c.gap = p.gap;
  c.climb = p.climb;
  if (p.controller == "adaptive" && p.forward_model != "none") {
    if (!p.models) {
      throw UserError(
          "the adaptive controller needs trained forward models (--model FILE), or "
          "--forward-model none for the control condition");
    }
    if ((*p.models)[0]->name() != p.forward_model) {
      throw UserError("the forward models are of kind '" + std::string((*p.models)[0]->name()) +
                      "', but --forward-model is '" + p.forward_model + "'");
    }
    c.forward_models = p.models.get();
  }
  return c;
}

void AppendRow(const SensorFrame& s, const MotorCommand& cmd, std::vector<double>& row) {
  row.clear();
  row.push_back(s.time);
  for (double v : s.body_position) row.push_back(v);
  for (double v : s.body_rpy) row.push_back(v);
  for (double v : s.joint_angle) row.push_back(v);
  for (double v : s.foot_contact) row.push_back(v);
  for (double v : s.front_range) row.push_back(v);
  for (double v : s.leg_ir) row.push_back(v);
  for (double v : cmd) row.push_back(v);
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

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

const CourseDefaults& DefaultsOf(std::string_view course) {
  for (const auto& d : kCourseDefaults) {
    if (d.course == course) return d;
  }
  return kCourseDefaults[0];
}

TrialParams TrialDefaultsFor(std::string_view course) {
  TrialParams p;
  std::vector<std::string> sets;
  for (std::string_view s : DefaultsOf(course).sets) {
    if (!s.empty()) sets.emplace_back(s);
  }
  io::Configure(p, {}, sets);
  p.course = std::string(course);
  return p;
}

std::vector<std::string> SeriesColumns() {
  std::vector<std::string> c = {"time_s", "x", "y", "z", "roll", "pitch", "yaw"};
  for (auto m : kMotorNames) c.push_back("angle_" + std::string(m));
  for (auto l : kLegNames) c.push_back("contact_" + std::string(l));
  c.push_back("range_FR");
  c.push_back("range_FL");
  for (auto l : kLegNames) c.push_back("ir_" + std::string(l));
  for (auto m : kMotorNames) c.push_back("cmd_" + std::string(m));
  return c;
}

void ValidateTrial(const TrialParams& params) {
  TrialParams copy = params;
  Validate(copy);
  sim::MakeCourse(params.course, params.course_params);
  // forward models not yet loaded (the caller loads or trains them after this check): everything
  // else of the controller is checked now, with the control condition's, and the gait must be one
  // the models are trained for
  const bool models_later = copy.controller == "adaptive" && copy.forward_model != "none" &&
                            !copy.models;
  if (models_later) copy.forward_model = "none";
  const control::ControllerConfig config = ControllerConfigOf(copy);
  control::MakeController(copy.controller, config);
  if (models_later) control::GaitSlot(config.gait);
}

TrialResult RunTrial(const TrialParams& params, const std::string& robot_xml,
                     const TrialHooks& hooks) {
  ValidateTrial(params);
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::CourseWorld world =
      sim::MakeCourse(params.course, params.course_params)->Build(params.seed);
  auto controller = control::MakeController(params.controller, ControllerConfigOf(params));
  // the goal (exit square, goal line) stays the course's; only the robot's start pose moves
  sim::Simulation sim(robot_xml, PlaceStart(world, params), params.sim);

  TrialResult r;
  r.goal_x = world.goal_x;
  r.traverse_time_s = kNaN;
  r.fall_time_s = kNaN;
  const mjModel* m = sim.model();
  std::vector<char> is_foot_body(static_cast<size_t>(m->nbody), 0);
  for (int leg = 0; leg < kNumLegs; ++leg)
    is_foot_body[sim.foot_body_id(static_cast<Leg>(leg))] = 1;

  const long max_ticks = std::lround(params.duration / params.sim.control_period);
  std::vector<double> row;
  if (params.record_series) {
    r.series.columns = SeriesColumns();
    r.series.rows.reserve(static_cast<size_t>(max_ticks + 1));
  }

  controller->Reset();
  SensorFrame frame = sim.Reset();
  const std::array<double, 3> start = frame.body_position;
  const double start_yaw = frame.body_rpy[2];
  const double tilt_limit = params.fall_tilt_deg * std::numbers::pi / 180.0;
  double sink_sum = 0.0, contact_sum = 0.0;
  long sink_count = 0;
  if (params.record_series) {
    AppendRow(frame, sim.command(), row);
    r.series.rows.push_back(row);
  }
  if (hooks.on_tick) hooks.on_tick(sim);

  for (long tick = 0; tick < max_ticks; ++tick) {
    const MotorCommand& command = controller->Step(frame);
    frame = sim.Step(command);
    if (sim.status() != sim::SimStatus::kOk) {
      r.status = "unstable";
      r.reason = sim.status_reason();
      break;
    }
    ++r.ticks;
    if (params.record_series) {
      AppendRow(frame, command, row);
      r.series.rows.push_back(row);
    }
    const mjData* d = sim.data();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (is_foot_body[m->geom_bodyid[con.geom1]] || is_foot_body[m->geom_bodyid[con.geom2]]) {
        const double sink = std::max(0.0, -con.dist);
        sink_sum += sink;
        ++sink_count;
        r.max_foot_sink_m = std::max(r.max_foot_sink_m, sink);
      }
    }
    for (double fc : frame.foot_contact) contact_sum += fc;
    r.max_abs_roll_rad = std::max(r.max_abs_roll_rad, std::abs(frame.body_rpy[0]));
    r.max_abs_pitch_rad = std::max(r.max_abs_pitch_rad, std::abs(frame.body_rpy[1]));
    if (hooks.on_tick) hooks.on_tick(sim);
    if (hooks.progress && hooks.progress_every > 0 && r.ticks % hooks.progress_every == 0) {
      hooks.progress(frame.time, params.duration);
    }
    const bool tipped =
        std::abs(frame.body_rpy[0]) > tilt_limit || std::abs(frame.body_rpy[1]) > tilt_limit;
    // below the start height (less the course's walkable ground below the start)
    const bool dropped =
        frame.body_position[2] < start[2] - params.fall_drop - world.drop_allowance;
    if (tipped || dropped) {
      r.fell = true;
      r.fall_time_s = frame.time;
      r.reason = tipped ? "fell: body tilt beyond " + FormatNumber(params.fall_tilt_deg) + " deg"
                        : "fell: body dropped more than " + FormatNumber(params.fall_drop) +
                              " m below its start height";
      break;
    }
    if (!r.success && sim::ReachedGoal(world, frame.body_position[0], frame.body_position[1],
                                       frame.body_position[2])) {
      r.success = true;
      r.traverse_time_s = frame.time;
      if (params.stop_at_goal) break;
    }
  }

  r.sim_time_s = frame.time;
  r.distance_m = frame.body_position[0] - start[0];
  r.lateral_drift_m = frame.body_position[1] - start[1];
  r.heading_change_rad = std::remainder(frame.body_rpy[2] - start_yaw, 2.0 * std::numbers::pi);
  r.mean_speed_m_s = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  r.mean_foot_sink_m = sink_count > 0 ? sink_sum / static_cast<double>(sink_count) : 0.0;
  r.mean_foot_contact = r.ticks > 0 ? contact_sum / static_cast<double>(r.ticks * kNumLegs) : 0.0;
  r.warnings = sim.warning_count();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  r.realtime_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  if (hooks.progress) hooks.progress(frame.time, params.duration);
  return r;
}

std::string SummaryJson(const TrialParams& params, const TrialResult& r) {
  nlohmann::json j;
  j["course"] = params.course;
  nlohmann::json cp = nlohmann::json::object();
  {
    auto course = sim::MakeCourse(params.course, params.course_params);
    for (const auto& f : course->Fields()) {
      if (f.kind == FieldKind::kInt) {
        cp[f.path] = *static_cast<int*>(f.ptr);
      } else if (f.kind == FieldKind::kDouble) {
        cp[f.path] = *static_cast<double*>(f.ptr);
      } else {
        cp[f.path] = f.ValueText();
      }
    }
  }
  j["course_params"] = cp;
  j["provenance"] = Provenance();
  TrialParams effective = params;
  j["trial_params"] = io::ToJson(Flatten(effective));  // every key of `run --show-config`
  j["controller"] = params.controller;
  j["gait"] = params.gait.empty() ? std::string(DefaultsOf(params.course).gait) : params.gait;
  if (params.controller == "adaptive") {
    j["forward_model"] = params.forward_model;
    j["backbone"] = params.backbone == "auto" ? std::string(DefaultsOf(params.course).backbone)
                                              : params.backbone;
  }
  j["duration_s"] = params.duration;
  j["seed"] = params.seed;
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["success"] = r.success;
  j["traverse_time_s"] = Number(r.traverse_time_s);
  j["goal_x_m"] = r.goal_x;
  j["distance_m"] = r.distance_m;
  j["lateral_drift_m"] = r.lateral_drift_m;
  j["heading_change_rad"] = r.heading_change_rad;
  j["fell"] = r.fell;
  j["fall_time_s"] = Number(r.fall_time_s);
  j["max_abs_roll_rad"] = r.max_abs_roll_rad;
  j["max_abs_pitch_rad"] = r.max_abs_pitch_rad;
  j["mean_speed_m_s"] = r.mean_speed_m_s;
  j["mean_foot_sink_m"] = r.mean_foot_sink_m;
  j["max_foot_sink_m"] = r.max_foot_sink_m;
  j["mean_foot_contact"] = r.mean_foot_contact;
  j["warnings"] = r.warnings;
  j["sim_time_s"] = r.sim_time_s;
  j["ticks"] = r.ticks;
  j["wall_time_s"] = r.wall_time_s;
  j["realtime_factor"] = r.realtime_factor;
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
