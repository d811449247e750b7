#pragma once
// The generalization experiment (experiments.h): each course family swept over one of its course
// parameters, with the SARN forward models, the adaptive neuron and none (the control condition),
// N seeds (1..N) per value. A family is one course kind with one parameter set: its gait and
// backbone mode are the course's defaults, and nothing changes with the swept value.
//
//   obstacle-height   obstacle height 0.04-0.20 m (step 0.02) and the paper's 0.15 m
//   gap-width         one deep gap (platforms 0.40 m high, no second gap) 0.08-0.30 m
//   two-gap           the paper's two-gap course, the second gap 0.05-0.15 m
//   rough-eE          rough terrain max_height 0.02-0.12 m at elasticity E = 1, 2.5, 5, 7.5, 10
//   stairs-riser      stair riser 0.04-0.12 m
//   stairs-tread      stair tread 0.15-0.40 m
//   friction          terrain friction 0.5-3 on the rough course at its default 0.08 m
//
// The targets (GeneralizationSummary), for SARN in each family:
//   up_to_target   successes >= 80 % of the trials at every value of the family's target range:
//                  from its first value up to the paper's value (stair risers: up to 0.10 m; the
//                  deep gap: up to the widest gap SARN crossed in the gap-width experiment,
//                  kGapTarget)
//   largest_dip    the largest rise of the success rate from a value to its harder neighbour,
//                  max_i rate(h_{i+1}) - rate(h_i) with h the values ordered from easy to hard
//                  (a harder value that succeeds more often: the easier one dipped); for a
//                  family without a known direction (friction: slipping when low, stubbing and
//                  sticking when high) the largest |difference| between neighbours. Target
//                  <= 0.20.
//   below_control  the values where SARN's rate is below the control condition's
// A family meets its targets when all three hold.
//
// Seeds: the trials run seeds 1..N, the evaluation seeds. The controller's parameters are tuned on
// the tuning seeds (--tuning: kTuningSeedFirst and up, experiments.h), which no experiment reports
// (docs/generalization.md).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/experiment/experiments.h"

namespace sarnwalk::experiment {

inline constexpr double kFamilyCriterion = 0.8;   // SARN's least success rate inside the target
inline constexpr double kFamilyLargestDip = 0.2;  // largest allowed drop to the next harder value
// the widest single deep gap SARN crossed in at least 80 % of its trials in the gap-width
// experiment (10 seeds per width: 0.22 m; README, the gap comparison)
inline constexpr double kGapTarget = 0.22;  // m

struct CourseFamily {
  std::string_view name;                // the label "family"
  std::string_view course;              // sim/course.h
  std::string_view parameter;           // the swept course parameter
  std::string_view unit;                // its unit ("m", or "" for friction)
  std::vector<double> values;           // ascending
  std::vector<std::string_view> fixed;  // the family's other course parameters, "name=value"
  double paper_value;                   // the paper's (or the course's default) value
  double target_lo, target_hi;          // SARN's target range (inclusive)
  int harder;                           // +1: harder with the value, -1: with less, 0: unknown
  double duration;                      // s per trial, default
};

// the families, in the order they are run and reported (one list, looked up by name).
const std::vector<CourseFamily>& CourseFamilies();

// "obstacle-height, gap-width, ...": the families' names (ExperimentEntry::family_names).
std::string FamilyNames();

// the swept value as its label and course parameter ("0.14"): two decimals.
std::string FamilyValueText(double value);

// the plan (ExperimentEntry::plan): family x value x forward model (sarn, adaptive-neuron, none)
// x seed; only the families e.families names, if it names any (in the list's order; throws
// UserError "unknown family ..." listing the names for one that is not in the list).
std::vector<SweepTrial> PlanGeneralization(const ExperimentParams& e, const ModelProvider& models);

// {"criterion", "largest_dip_allowed", "tuning_seeds_from", "families": [{"family", "course",
// "parameter", "unit", "fixed", "paper_value", "target": [lo, hi], "sarn_rates": [[value, rate],
// ...], "failing_values": values in the target range under the criterion, "largest_dip",
// "largest_dip_at": the easier value of that pair (null without a dip), "below_control_at",
// "met"}], "families_met", "families_total"} from conditions labelled family, value and
// forward_model.
nlohmann::json GeneralizationSummary(const std::vector<ConditionSummary>& conditions);
// ExperimentEntry::analysis: {"summary": the above}.
nlohmann::json GeneralizationAnalysis(const ExperimentResult& result);
// ExperimentEntry::analysis_text: a line per family.
std::string GeneralizationText(const ExperimentResult& result);

}  // namespace sarnwalk::experiment
