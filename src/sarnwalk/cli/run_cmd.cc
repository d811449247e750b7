// `sarnwalk run COURSE`: one trial of a controller on a course; prints the summary, optionally
// writes the time series, its column dictionary and the summary into a folder, a video and
// snapshots.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/control/controller.h"
#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/recording.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/neural/gaits.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::cli {
namespace {

struct RunArgs {
  std::string course;
  std::string controller = "open-loop";
  std::string gait;
  double duration = 20.0;
  std::vector<std::string> params;
  std::uint64_t seed = 1;
  std::string out;
  std::string format = "json";
  std::string video;
  std::string snapshots;
  std::string snapshot_times;
  double snapshot_every = 0.0;
  std::vector<std::string> video_plot;
  double video_plot_window = experiment::RecordingParams{}.plot_window;
  int width = 640, height = 480;
  std::string view = "three-quarter";
  std::string robot = "models/amos2.xml";
  std::string model;
  std::string forward_model = std::string(forward_model::kDefaultForwardModel);
  ConfigArgs config;
};

std::string SummaryText(const std::string& json_text) {
  const auto j = nlohmann::json::parse(json_text);
  std::string out;
  for (const auto& [key, value] : j.items()) {
    if (key == "course_params") continue;
    out += key + std::string(key.size() < 20 ? 20 - key.size() : 1, ' ') +
           (value.is_string() ? value.get<std::string>() : value.dump()) + "\n";
  }
  return out;
}

// "flat tetrapod, gap caterpillar, ...": each course's default gait.
std::string CourseGaits() {
  std::string s;
  for (const auto& c : sim::CourseRegistry()) {
    s += (s.empty() ? "" : ", ") + std::string(c.name) + " " + std::string(c.defaults.gait);
  }
  return s;
}

void Run(const RunArgs& args, Context& ctx) {
  experiment::TrialParams p = experiment::TrialDefaultsFor(args.course);
  io::Configure(p, args.config.file, EffectiveSets(args.config));
  if (ShowConfig(args.config, p)) return;
  if (!args.out.empty()) io::RequireCreatableDirectory(args.out);
  if (!args.video_plot.empty() && args.video.empty() && args.snapshots.empty()) {
    throw UserError(
        "--video-plot draws into the video or the snapshots: give --video or --snapshots");
  }
  p.course = args.course;
  p.course_params = args.params;
  p.record_series = !args.out.empty();
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  // bad input fails here, before any model is trained or written
  experiment::ResolvedTrial trial = experiment::ResolveTrial(p);
  if (trial.needs_models()) {
    trial.UseModels(
        experiment::LoadOrTrainModels(p.forward_model, args.model, robot_xml,
                                      [](const std::string& s) { std::cerr << s << "\n"; }));
  }

  experiment::RecordingParams rec;
  rec.video = args.video;
  rec.snapshot_dir = args.snapshots;
  if (!args.snapshot_times.empty())
    rec.snapshot_times = experiment::ParseTimes(args.snapshot_times);
  rec.snapshot_every = args.snapshot_every;
  rec.width = args.width;
  rec.height = args.height;
  rec.view = args.view == "side"    ? sim::kSideView
             : args.view == "front" ? sim::kFrontView
                                    : sim::kThreeQuarterView;
  rec.label = p.course + " / " + p.controller;
  if (!control::FindController(p.controller).own_gait) rec.label += " / " + trial.gait();
  rec.plot_signals = args.video_plot;
  rec.plot_window = args.video_plot_window;
  experiment::TrialRecorder recorder(rec, trial);

  experiment::TrialHooks hooks;
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  if (tty) {
    hooks.progress = [](double t, double duration) {
      std::fprintf(stderr, "\r  %6.1f / %.1f s simulated", t, duration);
      std::fflush(stderr);
    };
  }
  recorder.Attach(hooks);
  const experiment::TrialResult result = experiment::RunTrial(trial, robot_xml, hooks);
  if (tty) std::fprintf(stderr, "\n");
  for (const auto& path : recorder.Finish()) std::cerr << "wrote " << path.string() << "\n";

  const std::string summary = experiment::SummaryJson(trial, result);
  if (!args.out.empty()) {
    const std::filesystem::path dir(args.out);
    std::string rerun = "sarnwalk run " + p.course + " --config params.toml";
    for (const auto& cp : p.course_params) rerun += " --param " + cp;
    experiment::TrialParams effective = p;
    io::WriteFileAtomic(dir / "series.csv", result.series.ToCsv());
    io::WriteFileAtomic(dir / "columns.csv", experiment::DictionaryCsv(result.series_dictionary));
    io::WriteFileAtomic(dir / "summary.json", summary);
    io::WriteFileAtomic(dir / "params.toml", "# every trial parameter of this run; the same run: " +
                                                 rerun + "\n" + io::ToToml(Flatten(effective)));
    std::cerr << "wrote " << (dir / "series.csv").string() << ", " << (dir / "columns.csv").string()
              << ", " << (dir / "summary.json").string() << ", " << (dir / "params.toml").string()
              << "\n";
  }
  Emit(args.format == "json" ? summary : SummaryText(summary), "");
  ctx.exit_code = result.status == "ok" ? kExitDone : kExitUnstable;
  if (result.status != "ok")
    std::cerr << "sarnwalk: unstable simulation: " << result.reason << "\n";
}

}  // namespace

void AddRunCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "run one trial: a controller walks the robot over a course; prints a JSON summary "
      "(success, traverse_time_s, distance_m, fell, mean_speed_m_s, warnings, ...)");
  sub->add_option("course", args->course,
                  "course: " + sim::CourseNames() + " (parameters: sarnwalk courses)")
      ->required();
  Shorthand(
      args->config,
      sub->add_option("--controller", args->controller, "controller: " + control::ControllerNames())
          ->capture_default_str(),
      "controller");
  Shorthand(args->config,
            sub->add_option(
                "--gait", args->gait,
                "gait: " + neural::GaitNames() + " (default: the course's: " + CourseGaits() + ")"),
            "gait");
  Shorthand(args->config,
            sub->add_option("--duration", args->duration, "simulated time, s (0, 3600]")
                ->capture_default_str(),
            "duration");
  sub->add_option("--param", args->params, "course parameter name=value (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  Shorthand(args->config,
            sub->add_option("--seed", args->seed, "seed of the random terrain")
                ->transform(DecimalInteger(0, std::numeric_limits<long long>::max()))
                ->capture_default_str(),
            "seed");
  sub->add_option("--out", args->out,
                  "folder for series.csv (per tick: sensors, motor commands and every signal of "
                  "the controller), columns.csv (each column's unit and meaning), summary.json "
                  "and params.toml");
  sub->add_option("--format", args->format, "summary format on standard output")
      ->check(CLI::IsMember({"json", "text"}))
      ->capture_default_str();
  sub->add_option("--video", args->video,
                  "render the run into this MP4 (camera follows the robot)");
  sub->add_option("--snapshots", args->snapshots, "folder for PNG snapshots");
  sub->add_option("--snapshot-times", args->snapshot_times, "snapshot times, s, e.g. 1,5,10");
  sub->add_option("--snapshot-every", args->snapshot_every, "a snapshot every S seconds (0 = off)")
      ->capture_default_str();
  auto* plot = sub->add_option("--video-plot", args->video_plot,
                               "live plots in the video and snapshots: series columns (as in "
                               "--out's columns.csv), one panel each, a+b on one panel; e.g. "
                               "rf_R0+fc_R0,S_R0 (repeatable, at most 4 panels)")
                   ->delimiter(',');
  sub->add_option("--video-plot-window", args->video_plot_window,
                  "seconds of history the live plots show, (0, 600]")
      ->needs(plot)
      ->capture_default_str();
  sub->add_option("--width", args->width, "image width, pixels")
      ->transform(DecimalInteger(1, 100000))  // the renderer checks the model's offscreen size
      ->capture_default_str();
  sub->add_option("--height", args->height, "image height, pixels")
      ->transform(DecimalInteger(1, 100000))
      ->capture_default_str();
  sub->add_option("--view", args->view, "camera view")
      ->check(CLI::IsMember({"three-quarter", "side", "front"}))
      ->capture_default_str();
  sub->add_option("--robot", args->robot, "robot model file (MJCF)")->capture_default_str();
  sub->add_option("--model", args->model,
                  "trained forward models (sarnwalk train); default: the cached default training "
                  "run, trained first if there is none");
  Shorthand(
      args->config,
      sub->add_option("--forward-model", args->forward_model,
                      "forward model of the adaptive controller; none = the control condition")
          ->check(CLI::IsMember(
              std::vector<std::string_view>(forward_model::kForwardModelOrNoneChoices)))
          ->capture_default_str(),
      "forward_model");
  AddConfigOptions(sub, args->config);
  sub->callback([args, &ctx] { Run(*args, ctx); });
}

}  // namespace sarnwalk::cli
