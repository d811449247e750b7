#include "sarnwalk/experiment/generalization.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "sarnwalk/common/names.h"
#include "sarnwalk/forward_model/registry.h"

namespace sarnwalk::experiment {
namespace {

// 0.04, 0.06, ..., up to `last` (inclusive, to the rounding of two decimals).
std::vector<double> Steps(double first, double step, double last) {
  std::vector<double> out;
  for (int k = 0; first + step * k <= last + 1e-9; ++k) {
    out.push_back(std::round((first + step * k) * 100.0) / 100.0);
  }
  return out;
}

CourseFamily Rough(std::string_view name, std::string_view elasticity) {
  return {.name = name,
          .course = "rough",
          .parameter = "max_height",
          .unit = "m",
          .values = Steps(0.02, 0.02, 0.12),
          .fixed = {elasticity},
          .paper_value = 0.08,
          .target_lo = 0.02,
          .target_hi = 0.08,
          .harder = +1,
          .duration = 300};
}

// a family's checks from its SARN and control rates by value.
nlohmann::json FamilyChecks(const CourseFamily& f, const std::map<double, double>& sarn,
                            const std::map<double, double>& control) {
  nlohmann::json failing = nlohmann::json::array(), below = nlohmann::json::array(),
                 rates = nlohmann::json::array();
  for (const auto& [v, rate] : sarn) {
    rates.push_back({v, rate});
    const bool in_target = v >= f.target_lo - 1e-9 && v <= f.target_hi + 1e-9;
    if (in_target && rate < kFamilyCriterion - 1e-12) failing.push_back(v);
    const auto c = control.find(v);
    if (c != control.end() && rate < c->second - 1e-12) below.push_back(v);
  }
  std::vector<std::pair<double, double>> easy_to_hard(sarn.begin(), sarn.end());
  if (f.harder < 0) std::reverse(easy_to_hard.begin(), easy_to_hard.end());
  double dip = 0.0;
  nlohmann::json dip_at = nullptr;
  for (size_t i = 0; i + 1 < easy_to_hard.size(); ++i) {
    double rise = easy_to_hard[i + 1].second - easy_to_hard[i].second;
    if (f.harder == 0) rise = std::abs(rise);
    if (rise > dip + 1e-12) {
      dip = rise;
      dip_at = easy_to_hard[i].first;
    }
  }
  return {{"sarn_rates", rates},
          {"failing_values", failing},
          {"largest_dip", dip},
          {"largest_dip_at", dip_at},
          {"below_control_at", below},
          {"met", failing.empty() && dip <= kFamilyLargestDip + 1e-12 && below.empty()}};
}

}  // namespace

const std::vector<CourseFamily>& CourseFamilies() {
  static const std::vector<CourseFamily> kFamilies = [] {
    std::vector<double> heights = Steps(0.04, 0.02, 0.20);
    heights.push_back(0.15);
    std::sort(heights.begin(), heights.end());
    return std::vector<CourseFamily>{
        {.name = "obstacle-height",
         .course = "obstacle",
         .parameter = "height",
         .unit = "m",
         .values = heights,
         .paper_value = 0.15,
         .target_lo = 0.04,
         .target_hi = 0.15,
         .harder = +1,
         .duration = 300},
        {.name = "gap-width",
         .course = "gap",
         .parameter = "width",
         .unit = "m",
         .values = Steps(0.08, 0.02, 0.30),
         .fixed = {"width2=0"},
         .paper_value = 0.15,
         .target_lo = 0.08,
         .target_hi = kGapTarget,
         .harder = +1,
         .duration = 90},
        {.name = "two-gap",
         .course = "gap",
         .parameter = "width2",
         .unit = "m",
         .values = Steps(0.05, 0.02, 0.15),
         .paper_value = 0.11,
         .target_lo = 0.05,
         .target_hi = 0.11,
         .harder = +1,
         .duration = 120},
        Rough("rough-e1", "elasticity=1"),
        Rough("rough-e2.5", "elasticity=2.5"),
        Rough("rough-e5", "elasticity=5"),
        Rough("rough-e7.5", "elasticity=7.5"),
        Rough("rough-e10", "elasticity=10"),
        {.name = "stairs-riser",
         .course = "stairs",
         .parameter = "riser",
         .unit = "m",
         .values = Steps(0.04, 0.02, 0.12),
         .paper_value = 0.08,
         .target_lo = 0.04,
         .target_hi = 0.10,
         .harder = +1,
         .duration = 400},
        {.name = "stairs-tread",
         .course = "stairs",
         .parameter = "tread",
         .unit = "m",
         .values = Steps(0.15, 0.05, 0.40),
         .paper_value = 0.43,
         .target_lo = 0.15,
         .target_hi = 0.43,
         .harder = -1,
         .duration = 400},
        // on the rough course at its default max_height (0.08 m)
        {.name = "friction",
         .course = "rough",
         .parameter = "friction",
         .unit = "",
         .values = {0.5, 1.0, 1.5, 2.0, 3.0},
         .paper_value = 1.0,
         .target_lo = 0.5,
         .target_hi = 1.0,
         .harder = 0,
         .duration = 300},
    };
  }();
  return kFamilies;
}

std::string FamilyNames() { return JoinNames(CourseFamilies()); }

std::string FamilyValueText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

std::vector<SweepTrial> PlanGeneralization(const ExperimentParams& e, const ModelProvider& models) {
  std::vector<std::string> kinds;
  for (const auto& kind : forward_model::ForwardModelRegistry()) kinds.emplace_back(kind.name);
  kinds.emplace_back(forward_model::kNoForwardModel);
  std::vector<bool> chosen(CourseFamilies().size(), e.families.empty());
  for (const std::string& name : e.families)
    chosen[IndexOfName(CourseFamilies(), name, "family")] = true;
  std::vector<SweepTrial> out;
  for (std::size_t i = 0; i < CourseFamilies().size(); ++i) {
    if (!chosen[i]) continue;
    const CourseFamily& f = CourseFamilies()[i];
    for (double v : f.values) {
      const std::string value = FamilyValueText(v);
      std::vector<std::string> condition(f.fixed.begin(), f.fixed.end());
      condition.push_back(std::string(f.parameter) + "=" + value);
      const std::vector<std::string> course_params = WithCourseParams(condition, e);
      for (const std::string& fm : kinds) {
        for (int seed : TrialSeeds(e)) {
          SweepTrial t;
          t.id = std::string(f.name) + "_" + value + "_" + fm + "_" + std::to_string(seed);
          t.labels = {{"family", std::string(f.name)}, {"value", value}, {"forward_model", fm}};
          t.params = AdaptiveTrial(std::string(f.course), fm, seed, f.duration, e);
          if (fm != forward_model::kNoForwardModel) t.params.models = models(fm);
          t.params.course_params = course_params;
          out.push_back(std::move(t));
        }
      }
    }
  }
  return out;
}

nlohmann::json GeneralizationSummary(const std::vector<ConditionSummary>& conditions) {
  // family -> forward model -> value -> success rate
  std::map<std::string, std::map<std::string, std::map<double, double>>> rates;
  for (const ConditionSummary& c : conditions) {
    rates[c.label("family")][c.label("forward_model")][std::stod(c.label("value"))] =
        c.trials > 0 ? static_cast<double>(c.successes) / c.trials : 0.0;
  }
  nlohmann::json families = nlohmann::json::array();
  int met = 0;
  for (const CourseFamily& f : CourseFamilies()) {
    const auto it = rates.find(std::string(f.name));
    if (it == rates.end()) continue;
    const std::string sarn(forward_model::kDefaultForwardModel);
    const std::string none(forward_model::kNoForwardModel);
    nlohmann::json j = FamilyChecks(f, it->second[sarn], it->second[none]);
    j["family"] = f.name;
    j["course"] = f.course;
    j["parameter"] = f.parameter;
    j["unit"] = f.unit;
    j["fixed"] = std::vector<std::string>(f.fixed.begin(), f.fixed.end());
    j["paper_value"] = f.paper_value;
    j["target"] = {f.target_lo, f.target_hi};
    met += j["met"].get<bool>();
    families.push_back(std::move(j));
  }
  return {{"criterion", kFamilyCriterion},
          {"largest_dip_allowed", kFamilyLargestDip},
          {"tuning_seeds_from", kTuningSeedFirst},
          {"families", families},
          {"families_met", met},
          {"families_total", families.size()}};
}

nlohmann::json GeneralizationAnalysis(const ExperimentResult& result) {
  return {{"summary", GeneralizationSummary(result.conditions)}};
}

std::string GeneralizationText(const ExperimentResult& result) {
  const nlohmann::json s = GeneralizationSummary(result.conditions);
  std::string out =
      "SARN against the targets (>= 80 % in the target range, no dip over 20 "
      "points, never below the control condition):\n";
  for (const auto& f : s["families"]) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "  %-16s %-5s failing %s, largest dip %.2f, below control %s\n",
                  f["family"].get<std::string>().c_str(), f["met"].get<bool>() ? "met" : "NOT",
                  f["failing_values"].dump().c_str(), f["largest_dip"].get<double>(),
                  f["below_control_at"].dump().c_str());
    out += line;
  }
  out += "families meeting every target: " + std::to_string(s["families_met"].get<int>()) + " of " +
         std::to_string(s["families_total"].get<int>()) + "\n";
  return out;
}

}  // namespace sarnwalk::experiment
