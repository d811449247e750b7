#include "sarnwalk/experiment/recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"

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

TrialRecorder::TrialRecorder(RecordingParams params, const ResolvedTrial& trial)
    : params_(std::move(params)) {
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
  CheckPlots(trial);
}

TrialRecorder::~TrialRecorder() = default;

void TrialRecorder::CheckPlots(const ResolvedTrial& trial) {
  const auto& entries = params_.plot_signals;
  if (entries.empty()) return;
  if (!(params_.plot_window > 0.0 && params_.plot_window <= 600.0)) {
    throw UserError("plot window must be in (0, 600] s, got " + FormatNumber(params_.plot_window));
  }
  if (entries.size() > static_cast<size_t>(kMaxPlotPanels)) {
    throw UserError("at most " + std::to_string(kMaxPlotPanels) + " plot panels, got " +
                    std::to_string(entries.size()) + " (" + JoinNames(entries) +
                    "); put signals on one panel with '+'");
  }
  const std::vector<std::string> columns = SeriesColumns(trial);
  column_count_ = columns.size();
  time_column_ = IndexOfName(columns, "time_s", "series column");
  for (const std::string& entry : entries) {
    std::vector<int>& lines = plot_columns_.emplace_back();
    sim::PlotPanel& panel = panels_.emplace_back();
    panel.x_label = "t (s)";
    std::stringstream in(entry);
    std::string name;
    while (std::getline(in, name, '+')) {
      lines.push_back(IndexOfName(columns, name, "plot signal (a series column)"));
      panel.lines.push_back({.name = name});
    }
    if (lines.empty() || lines.size() > static_cast<size_t>(sim::kMaxPlotLines)) {
      throw UserError("a plot panel has 1 to " + std::to_string(sim::kMaxPlotLines) +
                      " signals, got '" + entry + "'");
    }
    plot_values_.resize(plot_values_.size() + lines.size());
  }
}

void TrialRecorder::Attach(TrialHooks& hooks) {
  if (!active()) return;
  hooks.on_tick = [this](const sim::Simulation& s, const control::Controller& c) {
    OnTick(s, c.Status());
  };
  if (!plot_columns_.empty()) {
    hooks.on_row = [this](const std::vector<std::string>& columns, const std::vector<double>& row) {
      OnRow(columns, row);
    };
  }
}

void TrialRecorder::OnRow(const std::vector<std::string>& columns, const std::vector<double>& row) {
  if (plot_columns_.empty()) return;
  if (columns.size() != column_count_ || row.size() != column_count_) {
    throw std::logic_error("TrialRecorder: the trial's series columns are not the checked ones");
  }
  const double t = row[time_column_];
  plot_times_.push_back(t);
  size_t k = 0;
  for (const auto& lines : plot_columns_) {
    for (int c : lines) plot_values_[k++].push_back(static_cast<float>(row[c]));
  }
  while (plot_times_.front() < t - params_.plot_window) {
    plot_times_.pop_front();
    for (auto& values : plot_values_) values.pop_front();
  }
}

const std::vector<sim::PlotPanel>& TrialRecorder::Plots(double now) {
  const double x_min = std::max(0.0, now - params_.plot_window);
  size_t k = 0;
  for (sim::PlotPanel& panel : panels_) {
    panel.x_min = static_cast<float>(x_min);
    panel.x_max = static_cast<float>(x_min + params_.plot_window);
    for (sim::PlotLine& line : panel.lines) {
      line.x.assign(plot_times_.begin(), plot_times_.end());
      line.y.assign(plot_values_[k].begin(), plot_values_[k].end());
      ++k;
    }
  }
  return panels_;
}

void TrialRecorder::OnTick(const sim::Simulation& sim, const std::string& status) {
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
    renderer_ =
        std::make_unique<sim::Renderer>(sim.model(), params_.width, params_.height, params_.render);
    if (!params_.video.empty()) {
      video_ = std::make_unique<sim::VideoWriter>(
          params_.video, params_.width, params_.height,
          1.0 / (sim.params().control_period * params_.video_every));
    }
  }
  char overlay[240];
  const auto& p = sim.sensors().body_position;
  std::snprintf(overlay, sizeof overlay, "%s  t = %.2f s  x = %.2f m%s%s", params_.label.c_str(), t,
                p[0], status.empty() ? "" : "\n", status.c_str());
  const auto& rgb =
      renderer_->Render(sim.data(), sim.rear_body_id(), params_.view, overlay, Plots(t));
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
