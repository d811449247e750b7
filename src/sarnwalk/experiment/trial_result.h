#pragma once
// The result of a trial as one field list (a Visit template, like the parameter structs of
// common/params.h): the JSON summary of `run` and of every sweep record (trial.h SummaryJson) and
// the experiment's trials.csv (experiments.h TrialsCsv) are written from this list, so a new
// result field is one line in it. What the metrics mean: trial_metrics.h; fall and goal:
// trial_rules.h.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/control/signals.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::experiment {

// what a result field is: its unit, one line of documentation, and whether it is a column of the
// experiment's trials.csv (the columns follow the order of the list).
struct ResultSpec {
  std::string_view unit;  // "m", "s", "" = none
  std::string_view doc;
  bool table = false;
};

struct TrialResult {
  std::string status = "ok";        // "ok" or "unstable"
  bool success = false;             // reached the goal without falling
  double traverse_time_s = 0.0;     // s, when the goal was reached (NaN if never)
  double distance_m = 0.0;          // m, forward progress
  bool fell = false;                // the trial ended in a fall
  std::string reason;               // why the trial ended early ("" if it ran to the end)
  std::string end_section;          // kind of stretch under the front body at the end (mixed)
  double goal_x_m = 0.0;            // m, the course's goal line
  double lateral_drift_m = 0.0;     // m
  double heading_change_rad = 0.0;  // rad
  double fall_time_s = 0.0;         // s (NaN if no fall)
  double max_abs_roll_rad = 0.0;    // rad
  double max_abs_pitch_rad = 0.0;   // rad
  double mean_speed_m_s = 0.0;      // m/s
  double mean_foot_sink_m = 0.0;    // m, mean foot-terrain penetration in contact
  double max_foot_sink_m = 0.0;     // m, deepest foot-terrain penetration
  double mean_foot_contact = 0.0;   // [0, 1], mean over feet and ticks of SensorFrame::foot_contact
  int warnings = 0;                 // MuJoCo warnings
  double sim_time_s = 0.0;          // s simulated
  long ticks = 0;                   // control ticks
  double wall_time_s = 0.0;         // s of wall-clock time (not reproducible)
  double realtime_factor = 0.0;     // sim_time_s / wall_time_s (not reproducible)
  // per-tick time series (empty unless TrialParams::record_series); not in the field list: it is
  // written as series.csv, and the dictionary of its columns (trial.h SeriesDictionary)
  io::Table series;
  std::vector<control::SignalInfo> series_dictionary;

  template <class V>
  void Visit(V& v) {
    VisitFields(*this, v);
  }
  template <class V>
  void Visit(V& v) const {
    VisitFields(*this, v);
  }

 private:
  template <class R, class V>
  static void VisitFields(R& r, V& v) {
    v("status", r.status, {.doc = "ok, or unstable (a numerical failure ended it)", .table = true});
    v("success", r.success, {.doc = "reached the goal without falling", .table = true});
    v("traverse_time_s", r.traverse_time_s,
      {.unit = "s", .doc = "time of the first tick at the goal (NaN if never)", .table = true});
    v("distance_m", r.distance_m, {.unit = "m", .doc = "forward progress", .table = true});
    v("fell", r.fell, {.doc = "the trial ended in a fall", .table = true});
    v("reason", r.reason,
      {.doc = "why the trial ended early (\"\" if it ran to its end)", .table = true});
    v("end_section", r.end_section,
      {.doc = "the kind of stretch (sim/world.h TerrainSection) under the front body at the end; "
              "\"\" on a course without sections",
       .table = true});
    v("goal_x_m", r.goal_x_m, {.unit = "m", .doc = "the course's goal line"});
    v("lateral_drift_m", r.lateral_drift_m, {.unit = "m", .doc = "sideways progress"});
    v("heading_change_rad", r.heading_change_rad, {.unit = "rad", .doc = "turn of the heading"});
    v("fall_time_s", r.fall_time_s, {.unit = "s", .doc = "time of the fall (NaN if none)"});
    v("max_abs_roll_rad", r.max_abs_roll_rad, {.unit = "rad", .doc = "largest |roll|"});
    v("max_abs_pitch_rad", r.max_abs_pitch_rad, {.unit = "rad", .doc = "largest |pitch|"});
    v("mean_speed_m_s", r.mean_speed_m_s, {.unit = "m/s", .doc = "distance / simulated time"});
    v("mean_foot_sink_m", r.mean_foot_sink_m,
      {.unit = "m", .doc = "mean foot-terrain penetration over ticks and contacts"});
    v("max_foot_sink_m", r.max_foot_sink_m, {.unit = "m", .doc = "deepest foot penetration"});
    v("mean_foot_contact", r.mean_foot_contact, {.doc = "mean foot contact over feet and ticks"});
    v("warnings", r.warnings, {.doc = "MuJoCo warnings"});
    v("sim_time_s", r.sim_time_s, {.unit = "s", .doc = "simulated time"});
    v("ticks", r.ticks, {.doc = "control ticks"});
    v("wall_time_s", r.wall_time_s, {.unit = "s", .doc = "wall-clock time (not reproducible)"});
    v("realtime_factor", r.realtime_factor,
      {.doc = "simulated time / wall-clock time (not reproducible)"});
  }
};

// the fields as a JSON object, named as in the list, NaN as null.
nlohmann::json ResultJson(const TrialResult& result);

// the result fields of a JSON object as ResultJson writes it (other keys are ignored). A field
// that is missing, null or of another type reads as NaN if it is a number of type double and
// keeps its default otherwise; a missing status reads as "error" (an object without one is not a
// finished trial's).
TrialResult ResultFromJson(const nlohmann::json& json);

// the names of the fields with ResultSpec::table, in list order.
std::vector<std::string> ResultTableColumns();
// the values of those fields as table cells: numbers as FormatNumber (NaN as ""), true / false as
// 1 / 0, text as it is.
std::vector<std::string> ResultTableCells(const TrialResult& result);

// why an unsuccessful trial failed: its reason, or for one that ran to the end without reaching
// the goal "timeout: goal not reached in T s" (T its simulated time); "" for a success.
std::string FailureText(const TrialResult& result);

}  // namespace sarnwalk::experiment
