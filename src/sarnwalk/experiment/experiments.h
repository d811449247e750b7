#pragma once
// The paper's experiments as named sweeps (one list, looked up by name):
//
//   behaviours       every default course (gap, rough, obstacle, stairs, flat), the 0.24 m gap
//                    of the authors' gap simulation ("gap-0.24", where the trunk alone no longer
//                    bridges it) and a 0.10 m obstacle ("obstacle-0.10"), N trials each
//                    (seeds 1..N), with the SARN forward models and with none (the control
//                    condition: the same CPG network, no forward-model reflexes).
//   elastic-terrain  uneven terrain with 0.08 m blocks at elasticity 1, 5 and 10, tetrapod gait,
//                    N trials each (paper Fig. 9; success time = time to cross the uneven
//                    region), factorial: forward model (sarn, adaptive-neuron) x reflex rule
//                    (dead-band, manoonpong2013, dasgupta2015), plus the control condition (no
//                    forward model, no rule); a rule has the same gains with either model. The
//                    same arms walk the flat course too (elastic_analysis.h: its seeds and
//                    duration), for each arm's own speed. Statistics: elastic_analysis.h.
//   gap-width        one gap (width2 = 0) 0.10-0.30 m wide in steps of 0.02 m, N trials per
//                    width without forward models and with each kind of the registry; the
//                    summary gives each kind's widest width crossed in at least 80 % of the
//                    trials (gap_width.h).
//   generalization   every course family swept over its parameter (obstacle height, gap width,
//                    the second gap, rough max_height at five elasticities, stair riser and
//                    tread, friction) with SARN, the adaptive neuron and no forward model, N
//                    trials per value; the summary checks SARN against its targets
//                    (generalization.h).
//   sweep            a parameter sweep on one course (--course): the cross product of the values
//                    of any trial keys and course parameters (--grid, grid.h), N trials per
//                    point; the labels are the grid's keys.
//
// Each trial stops at its goal line (stop_at_goal). Conditions are summarized as trials,
// successes, falls, time-outs, errors and the mean and standard deviation of the success time over
// successful trials.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/experiment/sweep.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::experiment {

// The seeds: an experiment reports the evaluation seeds 1..N. Parameters are tuned on the tuning
// seeds, kTuningSeedFirst and up (ExperimentParams::tuning runs an experiment on them), which no
// reported result uses: N stays below kTuningSeedFirst, and the calibration protocol's flat walks
// are tuning seeds too (calibration.h).
inline constexpr int kTuningSeedFirst = 1000;

struct ExperimentParams {
  int trials = 10;        // seeds 1..trials per condition (the CLI's default: default_trials)
  bool tuning = false;    // the tuning seeds kTuningSeedFirst..kTuningSeedFirst+trials-1 instead
  int jobs = 0;           // worker threads, 0 = all cores
  double duration = 0.0;  // s per trial; 0 = the experiment's default
  // trial-parameter overrides for every trial (not fields of the list below): a TOML file and
  // "section.key=value" assignments, applied after the course's defaults (trial.h). The keys the
  // experiment sets itself are refused (ExperimentTrialDefaults).
  std::filesystem::path config_file;
  std::vector<std::string> sets;
  // course-parameter overrides for every trial ("name=value", as `run --param`), after the
  // parameters the experiment gives each condition; a name the experiment sets for a condition
  // (elasticity in elastic-terrain, width on the 0.24 m gap) is refused (WithCourseParams).
  std::vector<std::string> course_params;
  // 0: every rule with its fixed thresholds; q in (0, 1): the calibration protocol
  // (calibration.h), each arm's thresholds at the q-quantile of its own flat-ground error peaks
  double calibrate = 0.0;
  // only for an experiment whose conditions come from its options (ExperimentEntry::labels_of:
  // sweep): its course and its grid ("key=v1,v2,...", grid.h); the others refuse them.
  std::string course;
  std::vector<std::string> grid;
  // only for an experiment with ExperimentEntry::family_names (generalization): the families to
  // run, by name; empty = all of them.
  std::vector<std::string> families;

  template <class V>
  void Visit(V& v) {
    v("trials", trials,
      {.lo = 1, .hi = kTuningSeedFirst - 1, .doc = "trials per condition (seeds 1..N)"});
    v("tuning", tuning,
      {.doc = "run the tuning seeds (1000 and up) instead of the evaluation seeds 1..N"});
    v("jobs", jobs, {.lo = 0, .hi = 1024, .doc = "worker threads (0 = all cores)"});
    v("duration", duration,
      {.unit = "s",
       .lo = 0.0,
       .hi = 3600.0,
       .doc = "simulated time per trial (0 = the experiment's default)"});
    v("calibrate", calibrate,
      {.lo = 0.0,
       .hi = 1.0,
       .hi_open = true,
       .doc = "reflex thresholds at this quantile of each arm's flat-ground error peaks (0 = the "
              "rules' fixed thresholds)"});
  }
};

// the trial parameters every trial of an experiment starts from on `course`: the course's
// defaults with params.config_file and params.sets applied. Throws UserError for a bad key or
// value, or for a change of a key that defines the experiment's conditions (course, controller,
// forward_model, seed, duration, gait, stop_at_goal).
TrialParams ExperimentTrialDefaults(std::string_view course, const ExperimentParams& params);

// the seeds of an experiment's conditions: 1..N, or with e.tuning the tuning seeds
// kTuningSeedFirst..kTuningSeedFirst+N-1, N = min(e.trials, at_most).
std::vector<int> TrialSeeds(const ExperimentParams& e, int at_most = kTuningSeedFirst - 1);

// the adaptive controller with `forward_model` on `course`, seed `seed`, for `duration` s (the
// experiment's --duration instead if it has one), ending at the goal; from
// ExperimentTrialDefaults(course, e).
TrialParams AdaptiveTrial(const std::string& course, const std::string& forward_model, int seed,
                          double duration, const ExperimentParams& e);

// `condition` (a condition's own course parameters) followed by params.course_params; throws
// UserError for an override without '=' or of a name that `condition` sets.
std::vector<std::string> WithCourseParams(const std::vector<std::string>& condition,
                                          const ExperimentParams& params);

struct ConditionSummary {
  std::vector<std::pair<std::string, std::string>> labels;  // the condition's labels, in order
  int trials = 0;
  int successes = 0;
  int falls = 0;           // failed trials that ended in a fall
  int timeouts = 0;        // failed trials that ran to their end without a fall or an error
  int errors = 0;          // trials that ended with status "error" or "unstable"
  double mean_time_s = 0;  // mean success time over successful trials (NaN if none)
  double sd_time_s = 0;    // sample standard deviation (NaN if fewer than 2)

  // the value of label `key`; throws std::invalid_argument if the condition has none.
  const std::string& label(std::string_view key) const;
};

struct ExperimentResult {
  std::string name;
  // the experiment's parameters as run: its fields but jobs (which changes no result), the trial
  // overrides (config file, sets) and the course overrides (sweep: also its course and grid), for
  // conditions.json
  nlohmann::json params;
  std::vector<SweepRecord> records;
  std::vector<ConditionSummary> conditions;
  nlohmann::json calibration;  // CalibratePlan's arms (calibration.h); null without --calibrate
};

// provides the forward models of a kind ("sarn", "adaptive-neuron").
using ModelProvider =
    std::function<std::shared_ptr<const forward_model::LegModels>(const std::string& kind)>;

struct ExperimentEntry {
  std::string_view name;
  std::string_view doc;
  std::vector<std::string_view> group_by;  // labels that define a condition
  std::vector<SweepTrial> (*plan)(const ExperimentParams&, const ModelProvider&);
  // optional: the experiment's own statistics for conditions.json, a JSON object: its key
  // "conditions" (if present) holds fields added to each condition, in the order of
  // ExperimentResult::conditions; every other key (e.g. "comparisons", "summary") is added at the
  // top level. analysis_text: their table for the command's text output.
  nlohmann::json (*analysis)(const ExperimentResult&) = nullptr;
  std::string (*analysis_text)(const ExperimentResult&) = nullptr;
  int default_trials = 10;  // the command's --trials when none is given
  // for an experiment whose conditions come from its options (group_by empty): the labels that
  // define a condition (sweep: the grid's keys). Only such an experiment takes
  // ExperimentParams::course and ::grid.
  std::vector<std::string> (*labels_of)(const ExperimentParams&) = nullptr;
  // for an experiment made of named families (generalization): their names, "a, b, c". Only such
  // an experiment takes ExperimentParams::families.
  std::string (*family_names)() = nullptr;
};

const std::vector<ExperimentEntry>& ExperimentRegistry();
std::string ExperimentNames();
// throws UserError listing the valid names.
const ExperimentEntry& FindExperiment(std::string_view name);

// where an experiment's sweep keeps its records and whom it tells how far it is.
struct SweepOutput {
  std::filesystem::path records;  // the records folder; "" = no records (and no reuse)
  // (trials done, trials in all), called from worker threads (serialized); may be empty
  std::function<void(int, int)> progress;
  // run only this shard's trials (shard.h): the result then has their records and no conditions
  // (the tables need every shard: AggregateExperiment)
  std::optional<Shard> shard;
  // called once the plan is checked (bad input fails before it) and calibrated, before the first
  // trial; may be empty
  std::function<void()> started;
};

// plans, calibrates (params.calibrate > 0: CalibratePlan before any trial runs), runs and
// summarizes an experiment (with output.shard: plans and calibrates it, runs that shard).
ExperimentResult RunExperiment(const ExperimentEntry& experiment, const ExperimentParams& params,
                               const ModelProvider& models, const std::string& robot_xml,
                               const SweepOutput& output);

// an experiment summarized from its records folder alone (e.g. after all shards of a job array
// ended): planned as RunExperiment plans it, every trial's record read (CollectSweep: made for the
// same parameters, any status), no trial run. Only when no record is missing or foreign does
// `result` have its records and conditions.
struct AggregatedExperiment {
  ExperimentResult result;
  std::vector<std::string> missing;  // ids of the trials without a record
  std::vector<std::string> foreign;  // ids whose record was made with other parameters (or damaged)
};
AggregatedExperiment AggregateExperiment(const ExperimentEntry& experiment,
                                         const ExperimentParams& params,
                                         const ModelProvider& models, const std::string& robot_xml,
                                         const std::filesystem::path& records);

// CSV of all trials: id, the labels, seed, then the result's table fields (trial_result.h:
// status, success, traverse_time_s, distance_m, fell, reason), read from each record's summary;
// the reason says why a failed trial failed: its fall or instability, or "timeout: goal not
// reached in T s" for one that ran to its end (commas, quotes and line breaks in it become ';').
std::string TrialsCsv(const ExperimentResult& result);
// {"experiment": name, "conditions": [{labels..., "trials", "successes", "falls", "timeouts",
// "errors", ...}], "summary": the experiment's summary, if it has one, "calibration": the
// calibrated thresholds, if calibrated}; the time fields
// are named for what each experiment measures (mean_traverse_time_s for behaviours;
// mean_success_time_s and sd_success_time_s for elastic-terrain).
std::string ConditionsJson(const ExperimentResult& result);

}  // namespace sarnwalk::experiment
