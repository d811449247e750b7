#pragma once
// One trial: a course, a controller and a gait, run in simulation for a duration; the metrics of
// the run (success, traverse time, distance, fall, ...) in a result struct, and optionally the
// per-tick time series of sensors and motor commands.
//
// Definitions (rear-body centre p = SensorFrame::body_position, orientation SensorFrame::body_rpy):
//   distance_m       p_x(end) - p_x(start): forward progress along the course (+x)
//   lateral_drift_m  p_y(end) - p_y(start)
//   heading_change   yaw(end) - yaw(start), wrapped to (-pi, pi]
//   fell             |roll| > fall_tilt or |pitch| > fall_tilt (tipped over), or p_z dropped more
//                    than fall_drop below its height at the start (fell off a platform, into a
//                    gap); the trial ends at the fall
//   start pose       the course's start, moved back along its heading by a distance drawn
//                    uniformly from [0, start_shift] and turned by an angle drawn uniformly from
//                    +-start_yaw_spread (own addition; the original climbing demos start yawed by
//                    -5 deg): so the seeds of a fixed course are different trials (the CPG phase
//                    at the first contact with the obstacle, the angle of approach), not one run
//                    repeated. Drawn from the seed on a stream of its own (not the terrain's).
//   success          the goal is reached before the duration ends, without a fall: p_x >= goal_x
//                    (the course's goal line), or, on a course with an exit square
//                    (CourseWorld::exit_half_size > 0, rough), p leaves that square on any side;
//                    p_z >= CourseWorld::goal_min_z (on top of an obstacle or the stairs)
//   traverse_time_s  the time of the first tick at the goal (NaN if never)
//   mean_speed_m_s   distance_m / sim_time_s
//   foot sink        penetration depth of the foot-terrain contacts at the end of each tick: the
//                    mean over all ticks and contacts, and the maximum
// A numerical failure (MuJoCo warning, NaN, blow-up; sim/simulation.h) ends the trial with status
// "unstable" and a reason; it is recorded, never thrown (STYLE.md item 6c). Same parameters and
// seed give a bit-identical result (all fields but the wall-clock ones).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/forward_model/forward_model.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::experiment {

struct TrialParams {
  std::string course = "flat";             // course name (sim/course.h)
  std::vector<std::string> course_params;  // "name=value" course parameters
  std::string controller = "open-loop";    // controller name (control/controller.h)
  std::string gait;                        // gait name (neural/gaits.h); "" = the course's default
  double duration = 20.0;                  // s of simulated time
  std::uint64_t seed = 1;                  // random terrain (and any other randomness)
  double start_shift = 0.1;                // m, largest seeded move back of the start
  double start_yaw_spread = 5.0;           // deg, largest seeded turn of the start heading
  bool record_series = false;              // keep the per-tick time series
  bool stop_at_goal = false;               // end the trial when the goal line is crossed
  double fall_tilt_deg = 60.0;             // deg, |roll| or |pitch| beyond it is a fall
  double fall_drop = 0.07;                 // m, body drop below its start height that is a fall
  sim::SimParams sim;                      // physics timing
  // the adaptive controller (control/adaptive_controller.h)
  std::string forward_model = "sarn";  // sarn, adaptive-neuron or none (the control condition)
  std::string backbone = "auto";       // auto (the course's default), none, gap, climb
  int warmup_ticks = 100;              // ticks before the reflexes act
  control::ReflexParams reflex;
  control::GapParams gap;
  control::ClimbParams climb;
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
    v.Section("sim", sim);
    v("forward_model", forward_model,
      {.doc = "forward model of the adaptive controller",
       .choices = {"sarn", "adaptive-neuron", "none"}});
    v("backbone", backbone,
      {.doc = "backbone control of the adaptive controller",
       .choices = {"auto", "none", "gap", "climb"}});
    v("warmup_ticks", warmup_ticks,
      {.unit = "ticks", .lo = 0, .hi = 1000000, .doc = "ticks before the reflexes act"});
    v.Section("reflex", reflex);
    v.Section("gap", gap);
    v.Section("climb", climb);
  }
};

// the paper's choice per course (section 4.2): the gait and the backbone control; and parameter
// defaults of this project's own per course (`sets`, "section.key=value", applied to the trial's
// defaults before a config file and --set, which override them; shown by --show-config).
//   rough: stronger searching. The body often rests on a ridge between plateaus with the legs short
//   of the ground; measured (sarnwalk run rough --controller adaptive --duration 300, seeds 1-20,
//   SARN models): 17 of 20 leave the patch with 3 deg/unit and limits 45 / 60 deg, 14 of 20 with
//   the defaults (1 deg/unit, 30 / 40 deg). On the stairs these gains fail (0 of 4 at 400 s), so
//   they are the rough course's only.
struct CourseDefaults {
  std::string_view course, gait, backbone;
  std::array<std::string_view, 4> sets{};  // empty entries are unused
};
inline constexpr std::array<CourseDefaults, 5> kCourseDefaults = {{
    {"flat", "tetrapod", "none", {}},
    {"gap", "caterpillar", "gap", {}},  // caterpillar crosses gaps; backbone tilts over the gap
    // tetrapod for uneven terrain, no backbone control
    {"rough", "tetrapod", "none",
     {"reflex.search_ctr_gain=3", "reflex.search_fti_gain=3", "reflex.search_ctr_max=45",
      "reflex.search_fti_max=60"}},
    {"obstacle", "wave", "climb", {}},  // slow wave and reactive backbone control for climbing
    {"stairs", "wave", "climb", {}},
}};
// the defaults of a course (flat's for a course without an entry).
const CourseDefaults& DefaultsOf(std::string_view course);
// trial parameters with the course's `sets` applied to the defaults, and `course` set.
TrialParams TrialDefaultsFor(std::string_view course);

struct TrialResult {
  std::string status = "ok";        // "ok" or "unstable"
  std::string reason;               // why the trial ended early ("" if it ran to the end)
  bool success = false;             // crossed the goal line without falling
  double traverse_time_s = 0.0;     // s, when the goal line was crossed (NaN if never)
  double distance_m = 0.0;          // m, forward progress
  double lateral_drift_m = 0.0;     // m
  double heading_change_rad = 0.0;  // rad
  bool fell = false;
  double fall_time_s = 0.0;        // s (NaN if no fall)
  double max_abs_roll_rad = 0.0;   // rad
  double max_abs_pitch_rad = 0.0;  // rad
  double mean_speed_m_s = 0.0;     // m/s
  double mean_foot_sink_m = 0.0;   // m, mean foot-terrain penetration in contact
  double max_foot_sink_m = 0.0;    // m, deepest foot-terrain penetration
  double mean_foot_contact = 0.0;  // [0, 1], mean over feet and ticks of SensorFrame::foot_contact
  int warnings = 0;                // MuJoCo warnings
  double goal_x = 0.0;             // m, the course's goal line
  double sim_time_s = 0.0;         // s simulated
  long ticks = 0;                  // control ticks
  double wall_time_s = 0.0;        // s of wall-clock time (not reproducible)
  double realtime_factor = 0.0;    // sim_time_s / wall_time_s (not reproducible)
  io::Table series;                // per-tick time series (empty unless record_series)
};

// optional observers of a running trial (called from the trial's thread).
struct TrialHooks {
  // every `progress_every` ticks: simulated time so far and the duration (s).
  std::function<void(double time_s, double duration_s)> progress;
  long progress_every = 100;
  // after the reset and after every control tick (for rendering).
  std::function<void(const sim::Simulation&)> on_tick;
};

// checks course, course parameters, controller and gait; throws UserError naming the bad value and
// the valid ones. RunTrial() calls it; callers may call it first to fail before writing anything,
// also before the forward models are loaded (`models` empty: checked as far as possible without).
void ValidateTrial(const TrialParams& params);

// runs one trial with the robot model text `robot_xml` (models/amos2.xml). Throws UserError for
// bad parameters (before simulating); numerical trouble is reported in the result.
TrialResult RunTrial(const TrialParams& params, const std::string& robot_xml,
                     const TrialHooks& hooks = {});

// column names of the time series: time_s, x, y, z, roll, pitch, yaw, angle_<motor> x 19,
// contact_<leg> x 6, range_FR, range_FL, ir_<leg> x 6, cmd_<motor> x 19.
std::vector<std::string> SeriesColumns();

// the summary as a JSON object text (no time series), fields named as in TrialResult, NaN as null,
// with the trial's course parameters (defaults resolved), its every trial parameter
// ("trial_params", the keys of `run --show-config`) and its provenance (provenance.h).
std::string SummaryJson(const TrialParams& params, const TrialResult& result);

// the text of the robot model file: `path` if it exists, else `path` relative to the parent of the
// executable's directory (a build directory inside the source tree). Throws UserError naming both
// if neither.
std::string ReadRobotModel(const std::string& path = "models/amos2.xml");

}  // namespace sarnwalk::experiment
