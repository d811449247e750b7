#include "sarnwalk/experiment/experiments.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/experiment/calibration.h"
#include "sarnwalk/experiment/elastic_analysis.h"
#include "sarnwalk/experiment/gap_width.h"
#include "sarnwalk/experiment/generalization.h"
#include "sarnwalk/experiment/grid.h"
#include "sarnwalk/experiment/provenance.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/io/config.h"

namespace sarnwalk::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<SweepTrial> PlanBehaviours(const ExperimentParams& e, const ModelProvider& models) {
  struct CourseRun {
    const char* label;  // condition label (course name, or course with its parameters)
    const char* course;
    std::vector<std::string> params;
    double duration;  // s, default
  };
  const CourseRun runs[] = {{"gap", "gap", {}, 120},
                            {"gap-0.24", "gap", {"width=0.24", "width2=0"}, 120},
                            {"rough", "rough", {}, 300},
                            {"obstacle", "obstacle", {}, 300},
                            {"obstacle-0.10", "obstacle", {"height=0.10"}, 300},
                            {"stairs", "stairs", {}, 400},
                            {"flat", "flat", {}, 60}};
  std::vector<SweepTrial> out;
  for (const auto& run : runs) {
    for (std::string_view kind :
         {forward_model::kDefaultForwardModel, forward_model::kNoForwardModel}) {
      const std::string fm(kind);
      for (int seed : TrialSeeds(e)) {
        SweepTrial t;
        t.id = std::string(run.label) + "_" + fm + "_" + std::to_string(seed);
        t.labels = {{"course", run.label}, {"forward_model", fm}};
        std::vector<std::string> course_params = WithCourseParams(run.params, e);
        t.params = AdaptiveTrial(run.course, fm, seed, run.duration, e);
        if (kind != forward_model::kNoForwardModel) t.params.models = models(fm);
        t.params.course_params = std::move(course_params);
        out.push_back(std::move(t));
      }
    }
  }
  return out;
}

// elastic-terrain refuses a rule override: the rule is one of its factors.
void RequireAutoRule(const TrialParams& p) {
  for (const std::string* rule :
       {&p.reflex.rule, &p.reflex.rule_sarn, &p.reflex.rule_adaptive_neuron}) {
    if (*rule != "auto") {
      throw UserError("reflex rule '" + *rule +
                      "' cannot be set in elastic-terrain: the reflex rule is one of its factors "
                      "(every forward model runs with every rule)");
    }
  }
}

// one trial of arm `arm` on `course` at `elasticity` (without its models).
SweepTrial ElasticTrial(const ElasticArm& arm, const std::string& course,
                        const std::string& elasticity, int seed, const ExperimentParams& e) {
  const bool flat = course == "flat";
  SweepTrial t;
  t.id = course + "_" + arm.forward_model + "_" + arm.reflex_rule + "_e" + elasticity + "_" +
         std::to_string(seed);
  t.labels = {{"course", course},
              {"forward_model", arm.forward_model},
              {"reflex_rule", arm.reflex_rule},
              {"elasticity", elasticity}};
  std::vector<std::string> condition = {std::string("elasticity=") + elasticity};
  if (!flat) condition.insert(condition.begin(), "max_height=0.08");
  std::vector<std::string> course_params = WithCourseParams(condition, e);
  t.params = AdaptiveTrial(course, arm.forward_model, seed, 300, e);
  RequireAutoRule(t.params);
  if (flat) {  // a fixed walk for the arm's speed (a shorter --duration shortens it too)
    t.params.duration = std::min(kElasticFlatDuration, t.params.duration);
    t.params.stop_at_goal = false;
  }
  if (arm.forward_model != forward_model::kNoForwardModel) t.params.reflex.rule = arm.reflex_rule;
  t.params.gait = "tetrapod";
  t.params.course_params = std::move(course_params);
  return t;
}

std::vector<SweepTrial> PlanElastic(const ExperimentParams& e, const ModelProvider& models) {
  std::vector<SweepTrial> out;
  for (const ElasticArm& arm : ElasticArms()) {
    for (const char* course : {"rough", "flat"}) {
      const std::vector<int> seeds =
          std::string(course) == "flat" ? TrialSeeds(e, kElasticFlatSeeds) : TrialSeeds(e);
      for (const char* elasticity : {"1", "5", "10"}) {
        for (int seed : seeds) {
          SweepTrial t = ElasticTrial(arm, course, elasticity, seed, e);
          if (arm.forward_model != forward_model::kNoForwardModel) {
            t.params.models = models(arm.forward_model);
          }
          out.push_back(std::move(t));
        }
      }
    }
  }
  return out;
}

// the single gap (width2 = 0) at widths 0.10, 0.12, ..., 0.30 m, without forward models and with
// each kind of the registry (its own reflex rule under reflex.rule = auto), caterpillar gait and
// gap backbone (the course's defaults), N trials per width.
std::vector<SweepTrial> PlanGapWidth(const ExperimentParams& e, const ModelProvider& models) {
  std::vector<std::string> kinds = {std::string(forward_model::kNoForwardModel)};
  for (const auto& kind : forward_model::ForwardModelRegistry()) kinds.emplace_back(kind.name);
  std::vector<SweepTrial> out;
  for (const std::string& fm : kinds) {
    for (int i = 0; i <= kGapWidthSteps; ++i) {
      char width[16];
      std::snprintf(width, sizeof width, "%.2f", kGapWidthFirst + kGapWidthStep * i);
      for (int seed : TrialSeeds(e)) {
        SweepTrial t;
        t.id = "gap_" + fm + "_w" + width + "_" + std::to_string(seed);
        t.labels = {{"forward_model", fm}, {"width", width}};
        std::vector<std::string> course_params =
            WithCourseParams({std::string("width=") + width, "width2=0"}, e);
        t.params = AdaptiveTrial("gap", fm, seed, kGapWidthDuration, e);
        if (fm != forward_model::kNoForwardModel) t.params.models = models(fm);
        t.params.course_params = std::move(course_params);
        out.push_back(std::move(t));
      }
    }
  }
  return out;
}

double Json(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

// the conditions of `plan` (its trials grouped by the labels `group_by`, in the order they first
// appear) with the outcomes of their records: trials, successes, errors and the success times.
std::vector<ConditionSummary> Summarize(const std::vector<std::string>& group_by,
                                        const std::vector<SweepTrial>& plan,
                                        const std::vector<SweepRecord>& records) {
  std::vector<ConditionSummary> conditions;
  std::map<std::vector<std::string>, size_t> index;
  std::vector<std::vector<double>> times;
  for (size_t i = 0; i < plan.size(); ++i) {
    std::vector<std::string> key;
    for (const auto& label : group_by) key.push_back(plan[i].labels.at(label));
    auto [it, fresh] = index.try_emplace(key, conditions.size());
    if (fresh) {
      ConditionSummary c;
      for (size_t k = 0; k < key.size(); ++k) c.labels.emplace_back(group_by[k], key[k]);
      conditions.push_back(c);
      times.emplace_back();
    }
    ConditionSummary& c = conditions[it->second];
    const TrialResult r = ResultFromJson(records[i].summary);
    ++c.trials;
    const bool error = r.status == "error" || r.status == "unstable";
    if (error) ++c.errors;
    if (!r.success && r.fell) ++c.falls;
    if (!r.success && !r.fell && !error) ++c.timeouts;
    if (r.success) {
      ++c.successes;
      times[it->second].push_back(r.traverse_time_s);
    }
  }
  for (size_t k = 0; k < conditions.size(); ++k) {
    const auto& t = times[k];
    double mean = 0, var = 0;
    for (double v : t) mean += v / static_cast<double>(t.size());
    for (double v : t) var += (v - mean) * (v - mean);
    conditions[k].mean_time_s = t.empty() ? kNaN : mean;
    conditions[k].sd_time_s =
        t.size() < 2 ? kNaN : std::sqrt(var / static_cast<double>(t.size() - 1));
  }
  return conditions;
}

}  // namespace

const std::string& ConditionSummary::label(std::string_view key) const {
  for (const auto& [k, v] : labels) {
    if (k == key) return v;
  }
  throw std::invalid_argument("a condition without the label '" + std::string(key) + "'");
}

std::vector<int> TrialSeeds(const ExperimentParams& e, int at_most) {
  const int first = e.tuning ? kTuningSeedFirst : 1;
  std::vector<int> seeds;
  for (int k = 0; k < std::min(e.trials, at_most); ++k) seeds.push_back(first + k);
  return seeds;
}

TrialParams AdaptiveTrial(const std::string& course, const std::string& forward_model, int seed,
                          double duration, const ExperimentParams& e) {
  TrialParams p = ExperimentTrialDefaults(course, e);
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.seed = static_cast<std::uint64_t>(seed);
  p.duration = e.duration > 0 ? e.duration : duration;
  p.stop_at_goal = true;
  return p;
}

TrialParams ExperimentTrialDefaults(std::string_view course, const ExperimentParams& params) {
  const TrialParams defaults = TrialDefaultsFor(course);
  TrialParams p = defaults;
  io::Configure(p, params.config_file, params.sets);
  const std::pair<std::string_view, bool> owned[] = {
      {"course", p.course != defaults.course},
      {"controller", p.controller != defaults.controller},
      {"forward_model", p.forward_model != defaults.forward_model},
      {"seed", p.seed != defaults.seed},
      {"duration", p.duration != defaults.duration},
      {"gait", p.gait != defaults.gait},
      {"stop_at_goal", p.stop_at_goal != defaults.stop_at_goal}};
  for (const auto& [key, changed] : owned) {
    if (changed) {
      throw UserError("'" + std::string(key) +
                      "' cannot be set in an experiment: the experiment sets it per condition and "
                      "trial (--trials for the seeds, --duration for the time)");
    }
  }
  return p;
}

std::vector<std::string> WithCourseParams(const std::vector<std::string>& condition,
                                          const ExperimentParams& params) {
  const auto name_of = [](const std::string& assignment) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UserError("course parameter '" + assignment + "' must be name=value");
    }
    return assignment.substr(0, eq);
  };
  std::vector<std::string> out = condition;
  for (const std::string& assignment : params.course_params) {
    const std::string name = name_of(assignment);
    for (const std::string& own : condition) {
      if (name_of(own) == name) {
        throw UserError("course parameter '" + name +
                        "' cannot be set in this experiment: it defines a condition (" + own + ")");
      }
    }
    out.push_back(assignment);
  }
  return out;
}

const std::vector<ExperimentEntry>& ExperimentRegistry() {
  static const std::vector<ExperimentEntry> kExperiments = {
      {"behaviours",
       "every default course with the SARN forward models and without",
       {"course", "forward_model"},
       &PlanBehaviours},
      {"elastic-terrain",
       "uneven terrain at elasticity 1, 5, 10: forward model x reflex rule, and the same arms on "
       "flat ground (Fig. 9)",
       {"course", "forward_model", "reflex_rule", "elasticity"},
       &PlanElastic,
       &ElasticAnalysisJson,
       &ElasticAnalysisText,
       20},
      {"gap-width",
       "single gap 0.10-0.30 m: no, SARN and adaptive-neuron forward models",
       {"forward_model", "width"},
       &PlanGapWidth,
       &GapWidthAnalysis},
      {"generalization",
       "each course family swept over its parameter: SARN, adaptive-neuron and no forward model",
       {"family", "value", "forward_model"},
       &PlanGeneralization,
       &GeneralizationAnalysis,
       &GeneralizationText,
       10,
       nullptr,
       &FamilyNames},
      {"sweep",
       "a parameter sweep on one course (--course): the cross product of --grid KEY=v1,v2,...",
       {},
       &PlanGridSweep,
       nullptr,
       nullptr,
       10,
       &GridLabels},
  };
  return kExperiments;
}

std::string ExperimentNames() { return JoinNames(ExperimentRegistry()); }

const ExperimentEntry& FindExperiment(std::string_view name) {
  return FindByName(ExperimentRegistry(), name, "experiment");
}

namespace {

// throws UserError if `params` make no valid plan of `experiment`: a parameter out of its range,
// an option the experiment does not take, a trial parameter that does not check. Loads no model
// and runs nothing.
void CheckPlan(const ExperimentEntry& experiment, const ExperimentParams& params) {
  ExperimentParams p = params;
  Validate(p);
  if (experiment.labels_of == nullptr && (!p.course.empty() || !p.grid.empty())) {
    throw UserError("--course and --grid are options of `experiment sweep`, not of " +
                    std::string(experiment.name));
  }
  if (experiment.family_names == nullptr && !p.families.empty()) {
    throw UserError("--family is not an option of " + std::string(experiment.name) +
                    ": it has no families");
  }
  const ModelProvider no_models = [](const std::string&) {
    return std::shared_ptr<const forward_model::LegModels>();
  };
  for (const SweepTrial& t : experiment.plan(p, no_models)) ValidateTrial(t.params);
}

// an experiment's checked parameters, its trials and, with --calibrate, the calibration.
struct PlannedExperiment {
  ExperimentParams params;
  std::vector<SweepTrial> trials;
  nlohmann::json calibration;  // CalibratePlan's arms; null without --calibrate
};

// the plan, checked (CheckPlan: bad input fails before any model is loaded or trained and before
// any trial runs), then calibrated (calibration.h: deterministic, so every shard and the
// aggregation make the same trials).
PlannedExperiment Plan(const ExperimentEntry& experiment, const ExperimentParams& params,
                       const ModelProvider& models, const std::string& robot_xml) {
  CheckPlan(experiment, params);
  ExperimentParams p = params;
  std::vector<SweepTrial> plan = experiment.plan(p, models);
  nlohmann::json calibration;
  if (p.calibrate > 0) calibration = CalibratePlan(plan, p.calibrate, p.sets, robot_xml, p.jobs);
  return {std::move(p), std::move(plan), std::move(calibration)};
}

// the result of `plan` with `records` and, if `complete` (one record per trial, in plan order),
// its conditions.
ExperimentResult Summarized(const ExperimentEntry& experiment, const PlannedExperiment& planned,
                            std::vector<SweepRecord> records, bool complete) {
  const ExperimentParams& p = planned.params;
  const std::vector<SweepTrial>& plan = planned.trials;
  ExperimentResult result;
  result.calibration = planned.calibration;
  result.name = std::string(experiment.name);
  ExperimentParams fields = p;  // Flatten takes a mutable struct
  result.params = io::ToJson(Flatten(fields));
  result.params.erase("jobs");  // how many threads ran it changes no result: the tables do not
                                // depend on it (a single run and its shards agree byte for byte)
  result.params["config_file"] = p.config_file.string();
  result.params["sets"] = p.sets;
  result.params["course_params"] = p.course_params;
  if (experiment.labels_of != nullptr) {
    result.params["course"] = p.course;
    result.params["grid"] = p.grid;
  }
  if (experiment.family_names != nullptr) result.params["families"] = p.families;
  result.records = std::move(records);
  if (complete) {
    std::vector<std::string> group_by(experiment.group_by.begin(), experiment.group_by.end());
    if (experiment.labels_of != nullptr) group_by = experiment.labels_of(p);
    result.conditions = Summarize(group_by, plan, result.records);
  }
  return result;
}

}  // namespace

ExperimentResult RunExperiment(const ExperimentEntry& experiment, const ExperimentParams& params,
                               const ModelProvider& models, const std::string& robot_xml,
                               const SweepOutput& output) {
  const PlannedExperiment planned = Plan(experiment, params, models, robot_xml);
  if (output.started) output.started();
  auto records = RunSweep(planned.trials, robot_xml, planned.params.jobs,
                          {output.records, output.shard}, output.progress);
  return Summarized(experiment, planned, std::move(records), !output.shard);
}

AggregatedExperiment AggregateExperiment(const ExperimentEntry& experiment,
                                         const ExperimentParams& params,
                                         const ModelProvider& models, const std::string& robot_xml,
                                         const std::filesystem::path& records) {
  const PlannedExperiment planned = Plan(experiment, params, models, robot_xml);
  CollectedSweep collected = CollectSweep(planned.trials, robot_xml, records);
  AggregatedExperiment out;
  const bool complete = collected.complete();
  out.result = Summarized(experiment, planned, std::move(collected.records), complete);
  out.missing = std::move(collected.missing);
  out.foreign = std::move(collected.foreign);
  return out;
}

std::string TrialsCsv(const ExperimentResult& result) {
  std::string out = "id";
  std::vector<std::string> labels;
  if (!result.records.empty()) {
    for (const auto& [k, v] : result.records[0].summary["labels"].items()) labels.push_back(k);
  }
  for (const auto& l : labels) out += "," + l;
  out += ",seed";
  for (const auto& column : ResultTableColumns()) out += "," + column;
  out += "\n";
  const auto number = [](double v) { return std::isfinite(v) ? FormatNumber(v) : std::string(); };
  for (const auto& rec : result.records) {
    const auto& s = rec.summary;
    out += rec.id;
    for (const auto& l : labels) out += "," + s["labels"].value(l, "");
    out += "," + number(Json(s, "seed"));
    TrialResult r = ResultFromJson(s);
    if (!r.success) r.reason = FailureText(r);
    for (std::string cell : ResultTableCells(r)) {
      for (char& ch : cell) {
        if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
      }
      out += "," + cell;
    }
    out += "\n";
  }
  return out;
}

std::string ConditionsJson(const ExperimentResult& result) {
  const bool elastic = result.name == "elastic-terrain";
  nlohmann::json conditions = nlohmann::json::array();
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  for (const auto& c : result.conditions) {
    nlohmann::json j;
    for (const auto& [k, v] : c.labels) {
      if (k == "elasticity") {
        j[k] = std::stod(v);
      } else {
        j[k] = v;
      }
    }
    j["trials"] = c.trials;
    j["successes"] = c.successes;
    if (elastic) {
      j["mean_success_time_s"] = number(c.mean_time_s);
      j["sd_success_time_s"] = number(c.sd_time_s);
    } else {
      j["mean_traverse_time_s"] = number(c.mean_time_s);
    }
    j["falls"] = c.falls;
    j["timeouts"] = c.timeouts;
    j["errors"] = c.errors;
    conditions.push_back(j);
  }
  nlohmann::json out = {{"experiment", result.name},
                        {"provenance", Provenance()},
                        {"experiment_params", result.params},
                        {"conditions", conditions}};
  if (!result.calibration.is_null()) out["calibration"] = result.calibration;
  const ExperimentEntry& entry = FindExperiment(result.name);
  if (entry.analysis != nullptr) {  // its per-condition fields and its own keys
    const nlohmann::json analysis = entry.analysis(result);
    for (const auto& [key, value] : analysis.items()) {
      if (key != "conditions") {
        out[key] = value;
        continue;
      }
      for (size_t k = 0; k < conditions.size(); ++k) out["conditions"][k].update(value[k]);
    }
  }
  return out.dump(2) + "\n";
}

}  // namespace sarnwalk::experiment
