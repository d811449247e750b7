#include "sarnwalk/reproduce/walks.h"

#include <algorithm>

#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/recording.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/reproduce/figures.h"

namespace sarnwalk::reproduce {

experiment::TrialParams WalkParams(FigureContext& c, const std::string& course, double duration) {
  experiment::TrialParams p = experiment::TrialDefaultsFor(course);
  p.controller = "adaptive";
  p.forward_model = "sarn";
  p.seed = 1;
  p.duration = duration;
  p.stop_at_goal = true;
  p.models = c.Models("sarn");
  return p;
}

FigureWalk RunWalk(FigureContext& c, const experiment::TrialParams& params,
                   const std::string& figure, const std::string& name, bool write) {
  experiment::TrialParams p = params;
  p.record_series = write;
  experiment::ResolvedTrial trial = experiment::ResolveTrial(p);
  if (trial.needs_models()) trial.UseModels(p.models);
  FigureWalk w;
  w.result = experiment::RunTrial(trial, c.robot_xml());
  const std::string summary = experiment::SummaryJson(trial, w.result);
  w.summary = nlohmann::json::parse(summary);
  if (write) {
    const auto dir = c.Dir(figure) / name;
    std::filesystem::create_directories(dir);
    io::WriteFileAtomic(dir / "series.csv", w.result.series.ToCsv());
    io::WriteFileAtomic(dir / "columns.csv", experiment::DictionaryCsv(w.result.series_dictionary));
    io::WriteFileAtomic(dir / "summary.json", summary);
  }
  return w;
}

std::string RenderWalk(FigureContext& c, experiment::TrialParams params, const std::string& figure,
                       const std::string& name, const std::vector<Frame>& frames,
                       const std::vector<std::string>& plot_signals, const sim::CameraView& view) {
  const auto dir = c.Dir(figure);
  const auto shots = dir / (name + "_shots");
  std::filesystem::remove_all(shots);
  experiment::RecordingParams rec;
  rec.snapshot_dir = shots;
  for (const auto& f : frames) rec.snapshot_times.push_back(f.time_s);
  std::sort(rec.snapshot_times.begin(), rec.snapshot_times.end());
  rec.width = 640;
  rec.height = 360;
  rec.view = view;
  rec.label =
      params.course + " / " + params.forward_model + " / seed " + std::to_string(params.seed);
  if (!plot_signals.empty()) {  // a video: every 4th tick (9 frames/s), no shadows, to be cheap
    rec.video = dir / (name + ".mp4");
    rec.video_every = 4;
    rec.render.shadows = false;
    rec.plot_signals = plot_signals;
  }
  std::filesystem::create_directories(shots);
  params.record_series = false;
  params.duration = std::min(params.duration, rec.snapshot_times.back() + 0.5);
  experiment::ResolvedTrial trial = experiment::ResolveTrial(params);
  if (trial.needs_models()) trial.UseModels(params.models);
  experiment::TrialRecorder recorder(rec, trial);
  experiment::TrialHooks hooks;
  recorder.Attach(hooks);
  experiment::RunTrial(trial, c.robot_xml(), hooks);
  std::vector<std::filesystem::path> pngs;
  for (const auto& path : recorder.Finish()) {
    if (path.extension() == ".png") pngs.push_back(path);
  }
  std::sort(pngs.begin(), pngs.end());  // names t<time>.png: in time order
  std::string csv = "file,time_s,label\n";
  std::vector<Frame> ordered = frames;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const Frame& a, const Frame& b) { return a.time_s < b.time_s; });
  for (std::size_t k = 0; k < pngs.size() && k < ordered.size(); ++k) {
    const std::string file = name + "_frame" + std::to_string(k + 1) + ".png";
    std::filesystem::rename(pngs[k], dir / file);
    csv += file + "," + FormatNumber(ordered[k].time_s) + "," + ordered[k].label + "\n";
  }
  std::filesystem::remove_all(shots);
  io::WriteFileAtomic(dir / (name + "_frames.csv"), csv);
  return plot_signals.empty() ? "" : figure + "/" + name + ".mp4";
}

std::vector<double> SeriesColumn(const experiment::TrialResult& r, const std::string& name) {
  const auto& cols = r.series.columns;
  const auto it = std::find(cols.begin(), cols.end(), name);
  if (it == cols.end()) throw std::logic_error("no series column " + name);
  const auto i = static_cast<std::size_t>(it - cols.begin());
  std::vector<double> v;
  v.reserve(r.series.rows.size());
  for (const auto& row : r.series.rows) v.push_back(row[i]);
  return v;
}

}  // namespace sarnwalk::reproduce
