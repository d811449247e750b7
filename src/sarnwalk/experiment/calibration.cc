#include "sarnwalk/experiment/calibration.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/experiment/statistics.h"

namespace sarnwalk::experiment {
namespace {

enum class Quantity { kSearch, kElevate, kError };

// which threshold of which rule is compared with which quantity (the table in the header).
struct CalibratedKey {
  std::string_view rule;
  std::string_view key;
  Quantity quantity;
};

constexpr CalibratedKey kCalibratedKeys[] = {
    {"dead-band", "reflex.search_threshold", Quantity::kSearch},
    {"dead-band", "reflex.elevate_threshold", Quantity::kElevate},
    {"manoonpong2013", "reflex.an_search_threshold", Quantity::kSearch},
    {"manoonpong2013", "reflex.an_elevate_threshold", Quantity::kElevate},
    {"dasgupta2015", "reflex.rc_search_threshold", Quantity::kError},
    {"dasgupta2015", "reflex.an_elevate_threshold", Quantity::kElevate},
};

const std::vector<double>& Samples(const StepPeaks& peaks, Quantity q) {
  switch (q) {
    case Quantity::kSearch:
      return peaks.search;
    case Quantity::kElevate:
      return peaks.elevate;
    case Quantity::kError:
      break;
  }
  return peaks.error;
}

// the double field `key` of `params`; throws std::logic_error if there is none.
double& Field(TrialParams& params, std::string_view key) {
  for (const FieldRef& f : Flatten(params)) {
    if (f.path == key && f.kind == FieldKind::kDouble) return *static_cast<double*>(f.ptr);
  }
  throw std::logic_error("no parameter " + std::string(key));
}

int Column(const io::Table& t, const std::string& name, bool required) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  if (it != t.columns.end()) return static_cast<int>(it - t.columns.begin());
  if (required) throw std::logic_error("no series column " + name);
  return -1;
}

// the peaks of one leg's columns (header): stances and steps bounded by swing onsets.
void LegPeaks(const io::Table& t, std::size_t first, const std::string& leg, StepPeaks& out) {
  const int swing = Column(t, "swing_" + leg, true), search = Column(t, "search_" + leg, true),
            elevate = Column(t, "elevate_" + leg, true),
            error = Column(t, "rule_error_lp_" + leg, false);
  bool started = false;  // a swing onset seen: the step under way is complete at the next one
  double s_peak = 0, e_peak = 0, err_peak = 0;
  for (std::size_t i = first; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const bool in_swing = row[swing] > 0.5;
    const bool onset = in_swing && i > first && t.rows[i - 1][swing] <= 0.5;
    if (onset) {
      if (started) {
        out.search.push_back(s_peak);
        out.elevate.push_back(e_peak);
        if (error >= 0) out.error.push_back(err_peak);
      }
      started = true;
      s_peak = e_peak = err_peak = 0;
    }
    e_peak = std::max(e_peak, row[elevate]);
    if (!in_swing) {
      s_peak = std::max(s_peak, row[search]);
      if (error >= 0) err_peak = std::max(err_peak, std::fabs(row[error]));
    }
  }
}

// the arm of a trial: forward model, resolved rule, resolved gait.
struct Arm {
  std::string forward_model, rule, gait;
  bool operator==(const Arm&) const = default;
};

Arm ArmOf(const ResolvedTrial& r) {
  const TrialParams& p = r.params;
  const control::ReflexRule rule = control::ResolveReflexRule(p.reflex, p.forward_model);
  return {p.forward_model, std::string(control::kReflexRuleNames[static_cast<int>(rule)]),
          r.gait()};
}

// the calibration walk of `arm` with seed `seed`, from a trial of the arm (header).
TrialParams CalibrationWalk(const TrialParams& trial, const Arm& arm, std::uint64_t seed) {
  TrialParams p = TrialDefaultsFor("flat");
  p.controller = trial.controller;
  p.forward_model = trial.forward_model;
  p.models = trial.models;
  p.sim = trial.sim;
  p.settle = trial.settle;
  p.reflex = trial.reflex;
  p.reflex.rule = arm.rule;
  p.reflex.listen_only = true;
  p.gait = arm.gait;
  p.backbone = "none";
  p.seed = seed;
  p.duration = kCalibrationDuration;
  p.stop_at_goal = false;
  p.record_series = true;
  return p;
}

StepPeaks ArmPeaks(const TrialParams& trial, const Arm& arm, const std::string& robot_xml) {
  StepPeaks all;
  for (const std::uint64_t seed : kCalibrationSeeds) {
    const TrialResult r = RunTrial(CalibrationWalk(trial, arm, seed), robot_xml);
    if (r.status != "ok") {
      throw UserError("calibration walk of " + arm.forward_model + " / " + arm.rule + " (seed " +
                      std::to_string(seed) + ") failed: " + r.reason);
    }
    const StepPeaks p = PeaksFromSeries(r.series, kCalibrationSkip);
    all.search.insert(all.search.end(), p.search.begin(), p.search.end());
    all.elevate.insert(all.elevate.end(), p.elevate.begin(), p.elevate.end());
    all.error.insert(all.error.end(), p.error.begin(), p.error.end());
  }
  return all;
}

void RefuseCalibratedSets(const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const std::string key = s.substr(0, s.find('='));
    for (const CalibratedKey& k : kCalibratedKeys) {
      if (key == k.key) {
        throw UserError("'" + s + "' cannot be set with --calibrate: the calibration sets " + key +
                        " for every arm from its own flat-ground error");
      }
    }
  }
}

// the peaks of every arm, its walks made from plan[first_trial[a]], arms on `jobs` threads
// (each arm's result in its own slot: the same whatever the number of threads).
std::vector<StepPeaks> RunArms(const std::vector<SweepTrial>& plan, const std::vector<Arm>& arms,
                               const std::vector<std::size_t>& first_trial,
                               const std::string& robot_xml, int jobs) {
  std::vector<StepPeaks> peaks(arms.size());
  std::vector<std::exception_ptr> failed(arms.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t a; (a = next++) < arms.size();) {
      try {
        peaks[a] = ArmPeaks(plan[first_trial[a]].params, arms[a], robot_xml);
      } catch (...) {
        failed[a] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::min<int>(EffectiveJobs(jobs), static_cast<int>(arms.size()));
  for (int k = 0; k < n; ++k) threads.emplace_back(work);
  for (auto& t : threads) t.join();
  for (const auto& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  return peaks;
}

}  // namespace

StepPeaks PeaksFromSeries(const io::Table& series, double skip_s) {
  const int time = Column(series, "time_s", true);
  std::size_t first = 0;
  while (first < series.rows.size() && series.rows[first][time] < skip_s) ++first;
  StepPeaks out;
  for (const auto leg : kLegNames) LegPeaks(series, first, std::string(leg), out);
  return out;
}

std::vector<CalibratedThreshold> ThresholdsFromPeaks(const std::string& rule,
                                                     const StepPeaks& peaks, double q,
                                                     const TrialParams& params) {
  std::vector<CalibratedThreshold> out;
  TrialParams copy = params;
  for (const CalibratedKey& k : kCalibratedKeys) {
    if (k.rule != rule) continue;
    const std::vector<double>& v = Samples(peaks, k.quantity);
    if (v.empty()) throw std::logic_error("no samples to calibrate " + std::string(k.key));
    out.push_back(
        {std::string(k.key), Quantile(v, q), Field(copy, k.key), static_cast<int>(v.size())});
  }
  if (out.empty())
    throw std::logic_error("reflex rule " + rule + " has no thresholds to calibrate");
  return out;
}

void ApplyThresholds(const std::vector<CalibratedThreshold>& thresholds, TrialParams& params) {
  for (const CalibratedThreshold& t : thresholds) Field(params, t.key) = t.value;
  for (const FieldRef& f : Flatten(params)) f.Check();
}

nlohmann::json CalibratePlan(std::vector<SweepTrial>& plan, double q,
                             const std::vector<std::string>& sets, const std::string& robot_xml,
                             int jobs) {
  if (!(q > 0.0 && q < 1.0)) {
    throw UserError("--calibrate " + std::to_string(q) + " is not a quantile in (0, 1)");
  }
  RefuseCalibratedSets(sets);
  std::vector<Arm> arms;
  std::vector<std::size_t> first_trial, arm_of(plan.size(), SIZE_MAX);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const ResolvedTrial resolved = ResolveTrial(plan[i].params);  // once per trial
    if (!resolved.needs_models()) continue;
    const Arm arm = ArmOf(resolved);
    auto it = std::find(arms.begin(), arms.end(), arm);
    if (it == arms.end()) {
      arms.push_back(arm);
      first_trial.push_back(i);
      it = arms.end() - 1;
    }
    arm_of[i] = static_cast<std::size_t>(it - arms.begin());
  }
  const std::vector<StepPeaks> peaks = RunArms(plan, arms, first_trial, robot_xml, jobs);
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t a = 0; a < arms.size(); ++a) {
    const auto thresholds =
        ThresholdsFromPeaks(arms[a].rule, peaks[a], q, plan[first_trial[a]].params);
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (arm_of[i] == a) ApplyThresholds(thresholds, plan[i].params);
    }
    nlohmann::json values = nlohmann::json::object(), fixed = nlohmann::json::object();
    for (const auto& t : thresholds) values[t.key] = t.value, fixed[t.key] = t.fixed;
    std::vector<std::uint64_t> seeds(std::begin(kCalibrationSeeds), std::end(kCalibrationSeeds));
    out.push_back({{"forward_model", arms[a].forward_model},
                   {"reflex_rule", arms[a].rule},
                   {"gait", arms[a].gait},
                   {"quantile", q},
                   {"seeds", seeds},
                   {"duration_s", kCalibrationDuration},
                   {"skip_s", kCalibrationSkip},
                   {"stances", peaks[a].search.size()},
                   {"steps", peaks[a].elevate.size()},
                   {"thresholds", values},
                   {"fixed", fixed}});
  }
  return out;
}

std::string CalibrationText(const nlohmann::json& arms) {
  if (arms.is_null()) return "";
  std::string out = "\ncalibrated reflex thresholds (fixed value in brackets)\n";
  char buf[160];
  for (const auto& arm : arms) {
    std::snprintf(buf, sizeof buf,
                  "%-16s %-15s %-10s q %.2f:", arm["forward_model"].get<std::string>().c_str(),
                  arm["reflex_rule"].get<std::string>().c_str(),
                  arm["gait"].get<std::string>().c_str(), arm["quantile"].get<double>());
    out += buf;
    for (const auto& [key, value] : arm["thresholds"].items()) {
      std::snprintf(buf, sizeof buf, "  %s %.4g [%.4g]", key.c_str(), value.get<double>(),
                    arm["fixed"][key].get<double>());
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace sarnwalk::experiment
