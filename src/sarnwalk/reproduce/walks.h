#pragma once
// The single trials behind Figs. 6-8: a course walked with the SARN forward models (seed 1), its
// per-tick series written beside the report (series.csv, columns.csv, summary.json, as `run
// --out`), and frames of the robot at chosen times (a second, identical run that only renders:
// a trial's numbers do not depend on rendering).
#include <string>
#include <vector>

#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/reproduce/report.h"
#include "sarnwalk/sim/render.h"

namespace sarnwalk::reproduce {

struct FigureWalk {
  experiment::TrialResult result;
  nlohmann::json summary;  // SummaryJson
};

// the trial parameters of a figure's walk: the course's defaults, the adaptive controller with
// the SARN forward models of the context, seed 1, `duration` s, stopping at the goal.
experiment::TrialParams WalkParams(FigureContext& context, const std::string& course,
                                   double duration);

// runs `params`; with `write`, records the series and writes it into <figure>/<name>/.
FigureWalk RunWalk(FigureContext& context, const experiment::TrialParams& params,
                   const std::string& figure, const std::string& name, bool write);

struct Frame {
  double time_s;
  std::string label;
};

// renders `params` again from `view` with a snapshot at each frame's time (at least a tick
// apart); with `plot_signals` (series columns, experiment/recording.h) also an MP4 of every
// fourth tick, without shadows, with live plots of them. Writes <figure>/<name>_frame<k>.png,
// <figure>/<name>_frames.csv (file, time_s, label) and <figure>/<name>.mp4; returns the video's
// path relative to the report
// ("" without video).
std::string RenderWalk(FigureContext& context, experiment::TrialParams params,
                       const std::string& figure, const std::string& name,
                       const std::vector<Frame>& frames,
                       const std::vector<std::string>& plot_signals = {},
                       const sim::CameraView& view = sim::kThreeQuarterView);

// the value of series column `name` in each row; throws std::logic_error if there is none.
std::vector<double> SeriesColumn(const experiment::TrialResult& result, const std::string& name);

}  // namespace sarnwalk::reproduce
