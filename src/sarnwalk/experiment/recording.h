#pragma once
// Pictures of a running trial: an MP4 from a camera that follows the robot, and PNG snapshots at
// chosen times, optionally with live plots of chosen series columns over the last plot_window
// seconds in a band along the bottom (sim/render.h PlotPanel). Plugs into TrialHooks (trial.h:
// on_tick renders, on_row feeds the plots); the drawing itself is sim/render.h. The renderer is
// created at the first tick (it needs the compiled model) on the trial's thread.
//
// Use: TrialRecorder recorder(params, trial); recorder.Attach(hooks); RunTrial(trial, xml, hooks);
// recorder.Finish().
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/sim/render.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::experiment {

struct RecordingParams {
  std::filesystem::path video;         // MP4 file ("" = no video)
  std::filesystem::path snapshot_dir;  // PNG folder ("" = no snapshots)
  std::vector<double> snapshot_times;  // s, a snapshot at the first tick at or after each
  double snapshot_every = 0.0;         // s, also one every this many seconds (0 = off)
  int width = 640;                     // pixels
  int height = 480;                    // pixels
  int video_every = 1;                 // render every n-th control tick into the video
  std::string label;                   // overlay text (course, gait)
  sim::CameraView view = sim::kThreeQuarterView;
  sim::RenderOptions render;  // shadows (about 40 % of a frame's cost), rays, contacts
  // live plots, one panel per entry, side by side: a series column ("S_R0"; the names of
  // SeriesColumns, as in --out's columns.csv) or several on one panel joined by '+'
  // ("rf_R0+fc_R0"); at most kMaxPlotPanels panels of sim::kMaxPlotLines columns. Empty = none.
  std::vector<std::string> plot_signals;
  double plot_window = 10.0;  // s of history the plots show, (0, 600]
};

inline constexpr int kMaxPlotPanels = 4;

class TrialRecorder {
 public:
  // checks the parameters for `trial` (UserError for a bad size, a negative time, a bad plot
  // window, or a plot signal that is not one of the trial's series columns: names it and lists
  // them); nothing is opened yet. With plot signals it makes the trial's controller once
  // (SeriesColumns: a trial that needs forward models must have them).
  TrialRecorder(RecordingParams params, const ResolvedTrial& trial);
  ~TrialRecorder();

  // sets hooks.on_tick (and hooks.on_row if there are plots) to this recorder, if active(); the
  // recorder must outlive the trial.
  void Attach(TrialHooks& hooks);
  // keeps the plotted columns of a row (TrialHooks::on_row).
  void OnRow(const std::vector<std::string>& columns, const std::vector<double>& row);
  // renders what this tick needs (a video frame, a snapshot); `status` (the controller's
  // Controller::Status, "" = none) is a second line of the overlay.
  void OnTick(const sim::Simulation& sim, const std::string& status = {});
  // closes the video (renamed into place) and returns the files written.
  std::vector<std::filesystem::path> Finish();

  bool active() const { return !params_.video.empty() || !params_.snapshot_dir.empty(); }

 private:
  void CheckPlots(const ResolvedTrial& trial);
  const std::vector<sim::PlotPanel>& Plots(double now);

  RecordingParams params_;
  // the plots: per panel the column indices of its lines; the history of the window
  size_t column_count_ = 0;
  int time_column_ = 0;
  std::vector<std::vector<int>> plot_columns_;
  std::deque<double> plot_times_;
  std::vector<std::deque<float>> plot_values_;  // per plotted column, in panel order
  std::vector<sim::PlotPanel> panels_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<sim::VideoWriter> video_;
  std::vector<double> pending_;  // snapshot times not yet taken, ascending
  double next_every_ = 0.0;
  long ticks_ = 0;
  std::vector<std::filesystem::path> written_;
};

// parses "1,5,10" into times (s); throws UserError naming the bad entry.
std::vector<double> ParseTimes(const std::string& text);

}  // namespace sarnwalk::experiment
