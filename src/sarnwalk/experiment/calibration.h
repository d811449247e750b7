#pragma once
// The calibration protocol: reflex thresholds that treat every forward model alike.
//
// A rule's fixed thresholds were chosen for one model; another model's error has other statistics
// (the adaptive neuron's 0/1 template errs more than SARN's graded prediction), so under the same
// fixed thresholds one model searches on flat ground and the other does not. The protocol gives
// every arm (forward model x reflex rule x gait) the same false-alarm rate instead: each threshold
// is the q-quantile of the quantity it is compared with, measured on flat ground with that arm's
// own model, so that on flat ground it is crossed in a share 1 - q of the steps.
//
// Calibration walks: the arm's trial on the hard flat course (its defaults, no course
// parameters), its gait, backbone none, seeds kCalibrationSeeds (tuning seeds that no reported
// trial uses), kCalibrationDuration s each, with reflex.listen_only: the rule accumulates its
// errors but acts on nothing, so the walk is the CPG's own and does not depend on the thresholds
// being calibrated. The first kCalibrationSkip s of each walk (the start) are left out.
//
// Per leg the series is cut into steps at each swing onset (swing 0 -> 1); only steps with a
// swing onset on both sides count. Per complete stance (the ticks with swing = 0 before an onset)
// and per complete step (onset to onset):
//   search peak   max S over the stance                 (S = the `search` column)
//   elevate peak  max E over the step                   (E = the `elevate` column)
//   error peak    max |ebar| over the stance            (ebar = `rule_error_lp`, dasgupta2015)
// pooled over the six legs and the seeds. The thresholds (the rule acts where the quantity
// exceeds them):
//   dead-band       search_threshold     <- Q_q(search peaks)   (S > theta_s searches)
//                   elevate_threshold    <- Q_q(elevate peaks)  (E > theta_e elevates)
//   manoonpong2013  an_search_threshold  <- Q_q(search peaks)   (a = max(S - theta, 0))
//                   an_elevate_threshold <- Q_q(elevate peaks)
//   dasgupta2015    rc_search_threshold  <- Q_q(error peaks)    (|ebar| > theta drives A)
//                   an_elevate_threshold <- Q_q(elevate peaks)
// Q_q is statistics.h's Quantile. Gains, caps and the dead band stay the rule's own, the same for
// every model. Trials without forward models are not calibrated (they have no prediction error).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sarnwalk/experiment/sweep.h"
#include "sarnwalk/experiment/trial.h"

namespace sarnwalk::experiment {

inline constexpr std::uint64_t kCalibrationSeeds[] = {1001, 1002, 1003};
inline constexpr double kCalibrationDuration = 60.0;  // s per walk
inline constexpr double kCalibrationSkip = 5.0;       // s left out at the start of each walk

// the per-step peaks of one walk (or several, appended).
struct StepPeaks {
  std::vector<double> search, elevate, error;
};

// the peaks (above) of a listening walk's series (columns swing_<leg>, search_<leg>,
// elevate_<leg>, and rule_error_lp_<leg> if present), leaving out rows with time_s < skip_s.
// Throws std::logic_error if a needed column is missing.
StepPeaks PeaksFromSeries(const io::Table& series, double skip_s);

// one calibrated threshold: its key in the trial parameters, the value, the samples behind it.
struct CalibratedThreshold {
  std::string key;  // e.g. "reflex.search_threshold"
  double value = 0;
  double fixed = 0;  // the value the arm had before (the rule's fixed threshold)
  int samples = 0;
};

// the thresholds of reflex rule `rule` (kReflexRuleNames) at quantile q of `peaks`, with the
// arm's fixed values read from `params`; throws std::logic_error for a rule without thresholds
// to calibrate or a quantity without samples.
std::vector<CalibratedThreshold> ThresholdsFromPeaks(const std::string& rule,
                                                     const StepPeaks& peaks, double q,
                                                     const TrialParams& params);

// sets `thresholds` in `params` (throws UserError if a value is outside its key's range).
void ApplyThresholds(const std::vector<CalibratedThreshold>& thresholds, TrialParams& params);

// calibrates every arm of `plan` (the distinct forward model, resolved rule and resolved gait of
// its trials with forward models, in plan order) at quantile q, running the calibration walks
// on `jobs` threads (results do not depend on it), and sets each arm's thresholds in its trials.
// Throws UserError if q is not in (0, 1) or a trial's `sets` already name a calibrated key.
// Returns [{"forward_model", "reflex_rule", "gait", "quantile", "seeds", "duration_s", "skip_s",
// "stances", "steps", "thresholds": {key: value}, "fixed": {key: value}}].
nlohmann::json CalibratePlan(std::vector<SweepTrial>& plan, double q,
                             const std::vector<std::string>& sets, const std::string& robot_xml,
                             int jobs);

// CalibratePlan's arms as a table for the command's text output ("" for null).
std::string CalibrationText(const nlohmann::json& arms);

}  // namespace sarnwalk::experiment
