#pragma once
// What the gap-width experiment concludes (experiments.h): for each forward-model kind, the widest
// gap it crossed in at least 80 % of its trials, also as a share of the robot's length.
//
//   widest(kind)   = max { w : successes(kind, w) >= 0.8 trials(kind, w) }   (none: null)
//   every_narrower = every width below widest(kind) reached 80 % too
//   share_of_trunk = widest / L_trunk,   share_of_leg_span = widest / L_span
//
// L_trunk = 0.43 m, the trunk's two boxes end to end in models/amos2.xml: the rear box spans
// x = -0.155..0.155 m, the front box (centre 0.215 m, half-length 0.06 m) 0.155..0.275 m.
// L_span = 0.34 m, front to hind leg: the front TC joints sit at x = 0.235 m, the hind ones at
// x = -0.105 m; with the TC joints at 0 (the standing robot) every foot lies straight out
// sideways from its TC joint (the CTr and FTi joints turn the leg in a plane across the body), so
// the front and hind feet are the same 0.34 m apart.
#include <nlohmann/json.hpp>
#include <vector>

#include "sarnwalk/experiment/experiments.h"

namespace sarnwalk::experiment {

inline constexpr double kGapWidthDuration = 90.0;  // s per trial, default
// the widths: kGapWidthFirst + k kGapWidthStep, k = 0 .. kGapWidthSteps (0.10 .. 0.30 m)
inline constexpr double kGapWidthFirst = 0.10;  // m
inline constexpr double kGapWidthStep = 0.02;   // m
inline constexpr int kGapWidthSteps = 10;
inline constexpr double kGapCrossedShare = 0.8;  // share of successes that counts as crossed
inline constexpr double kTrunkLength = 0.43;     // m
inline constexpr double kLegSpan = 0.34;         // m, front to hind feet, standing

// {"criterion", "trunk_length_m", "leg_span_m", "forward_models": [{"forward_model",
// "widest_width_m" (null if none), "every_narrower", "share_of_trunk", "share_of_leg_span"}]}
// from conditions labelled forward_model and width (m), kinds in their first order.
nlohmann::json GapWidthSummary(const std::vector<ConditionSummary>& conditions);
// the experiment's analysis for conditions.json (ExperimentEntry::analysis): {"summary": the
// above}.
nlohmann::json GapWidthAnalysis(const ExperimentResult& result);

}  // namespace sarnwalk::experiment
