#include "sarnwalk/experiment/recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sarnwalk/common/error.h"

namespace sarnwalk::experiment {

std::vector<double> ParseTimes(const std::string& text) {
  std::vector<double> times;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double t = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(t >= 0.0) || !std::isfinite(t)) {
      throw UserError("snapshot times must be comma-separated seconds >= 0, got '" + item + "'");
    }
    times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  return times;
}

TrialRecorder::TrialRecorder(RecordingParams params) : params_(std::move(params)) {
  if (params_.width < 16 || params_.width > 1280 || params_.height < 16 || params_.height > 720) {
    throw UserError("image size must be within 16..1280 x 16..720 pixels, got " +
                    std::to_string(params_.width) + " x " + std::to_string(params_.height));
  }
  if (!(params_.snapshot_every >= 0.0)) {
    throw UserError("snapshot interval must be >= 0 s, got " +
                    FormatNumber(params_.snapshot_every));
  }
  if (params_.video_every < 1) params_.video_every = 1;
  pending_ = params_.snapshot_times;
  std::sort(pending_.begin(), pending_.end());
  if (!params_.snapshot_dir.empty() && pending_.empty() && params_.snapshot_every <= 0.0) {
    throw UserError("--snapshots needs --snapshot-times T1,T2,... or --snapshot-every S");
  }
}

TrialRecorder::~TrialRecorder() = default;

void TrialRecorder::OnTick(const sim::Simulation& sim) {
  if (!active()) return;
  const double t = sim.time();
  const double half_tick = 0.5 * sim.params().control_period;
  bool snap = false;
  while (!pending_.empty() && pending_.front() <= t + half_tick) {
    pending_.erase(pending_.begin());
    snap = true;
  }
  if (params_.snapshot_every > 0.0 && t + half_tick >= next_every_) {
    snap = true;
    next_every_ += params_.snapshot_every;
  }
  snap = snap && !params_.snapshot_dir.empty();
  const bool frame = !params_.video.empty() && ticks_ % params_.video_every == 0;
  ++ticks_;
  if (!snap && !frame) return;

  if (!renderer_) {
    renderer_ = std::make_unique<sim::Renderer>(sim.model(), params_.width, params_.height);
    if (!params_.video.empty()) {
      video_ = std::make_unique<sim::VideoWriter>(
          params_.video, params_.width, params_.height,
          1.0 / (sim.params().control_period * params_.video_every));
    }
  }
  char overlay[160];
  const auto& p = sim.sensors().body_position;
  std::snprintf(overlay, sizeof overlay, "%s  t = %.2f s  x = %.2f m", params_.label.c_str(), t,
                p[0]);
  const auto& rgb = renderer_->Render(sim.data(), sim.rear_body_id(), params_.view, overlay);
  if (frame) video_->AddFrame(rgb);
  if (snap) {
    char name[64];
    std::snprintf(name, sizeof name, "t%07.2f.png", t);
    const auto path = params_.snapshot_dir / name;
    sim::WritePng(path, rgb, params_.width, params_.height);
    written_.push_back(path);
  }
}

std::vector<std::filesystem::path> TrialRecorder::Finish() {
  if (video_) {
    video_->Finish();
    written_.push_back(params_.video);
    video_.reset();
  }
  return written_;
}

}  // namespace sarnwalk::experiment
