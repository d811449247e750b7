#pragma once
// Pictures of a running trial: an MP4 from a camera that follows the robot, and PNG snapshots at
// chosen times. Plugs into TrialHooks::on_tick (trial.h); the drawing itself is sim/render.h.
// The renderer is created at the first tick (it needs the compiled model) on the trial's thread.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
};

class TrialRecorder {
 public:
  // checks the parameters (UserError for a bad size or negative time); nothing is opened yet.
  explicit TrialRecorder(RecordingParams params);
  ~TrialRecorder();

  // renders what this tick needs (a video frame, a snapshot).
  void OnTick(const sim::Simulation& sim);
  // closes the video (renamed into place) and returns the files written.
  std::vector<std::filesystem::path> Finish();

  bool active() const { return !params_.video.empty() || !params_.snapshot_dir.empty(); }

 private:
  RecordingParams params_;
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
