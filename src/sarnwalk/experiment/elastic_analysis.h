#pragma once
// The arms of `experiment elastic-terrain` and its statistics (statistics.h has the math).
//
// Arms: every forward model of the registry with every reflex rule, the rule with the same
// parameters (gains, thresholds) for either model, so that a model is compared with the other
// under the same rule; the registry's own pairing (each model with its own rule, what
// reflex.rule = auto gives) is the cells (sarn, dead-band) and (adaptive-neuron, manoonpong2013).
// Plus the control condition: no forward model and no rule (reflex_rule "none").
//
// Each arm walks the rough course (seeds 1..N, up to 300 s or --duration, ending at the goal) and
// the flat course (seeds 1..min(N, kElasticFlatSeeds), kElasticFlatDuration s or a shorter
// --duration, no goal) at every
// elasticity. Seed s gives the same terrain and start pose to every arm (the course and the start
// are drawn from the seed alone), so arms are paired by seed.
//
// Per rough condition (fields added to conditions.json):
//   falls, timeouts (ran to the end without the goal), errors
//   median_success_time_s, q1_success_time_s, q3_success_time_s   over successes
//   rmst_s            restricted mean success time up to the trial duration tau (Kaplan-Meier,
//                     failures censored at their end time), tau_s
//   survival          [[t, S(t)], ...] the Kaplan-Meier steps, from [0, 1]
//   flat_speed_m_s    mean distance / time of the arm's flat trials at the same elasticity
//   relative_time     mean over successes of T_rough / (D / v_hard): the rough time relative to
//                     the time the arm needs for the same distance on hard flat ground, with D
//                     the goal's distance from the patch centre (goal_x_m, the shortest way out;
//                     the robot's own path is longer) and v_hard the arm's flat speed at
//                     elasticity 1 (on elastic flat ground some arms barely move, which would make
//                     the ratio meaningless)
//   registry_pairing  true for the model's own rule
// Per flat condition: flat_speed_m_s.
// Comparisons (conditions.json "comparisons"), per elasticity: sarn vs adaptive-neuron under each
// rule (reflex_rule = the rule), and under their own rules (reflex_rule "own": sarn dead-band vs
// adaptive-neuron manoonpong2013), paired by seed:
//   ratio_of_means, ratio_ci_lo, ratio_ci_hi   mean success time sarn / adaptive-neuron over
//                     successes, with a paired percentile bootstrap 95 % interval (10000
//                     resamples of the seeds, seed 1: deterministic)
//   wilcoxon_p (wilcoxon_n, wilcoxon_w_plus, wilcoxon_z)  signed-rank test of the times with a
//                     failure set to tau (a failure is slower than any success); normal
//                     approximation with tie correction, zero differences dropped
//   sign_test_p, sarn_faster, adaptive_neuron_faster   exact sign test on the same differences
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sarnwalk/experiment/experiments.h"

namespace sarnwalk::experiment {

inline constexpr int kElasticFlatSeeds = 3;
inline constexpr double kElasticFlatDuration = 60.0;  // s

struct ElasticArm {
  std::string forward_model;
  std::string reflex_rule;  // "none" without forward models
};

// every forward model with every rule, then the control condition.
std::vector<ElasticArm> ElasticArms();

// {"conditions": [...], "comparisons": [...]} (above), for ConditionsJson.
nlohmann::json ElasticAnalysisJson(const ExperimentResult& result);
// the comparison table of the command's text output.
std::string ElasticAnalysisText(const ExperimentResult& result);

}  // namespace sarnwalk::experiment
