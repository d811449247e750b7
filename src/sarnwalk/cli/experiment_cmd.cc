// `sarnwalk experiment NAME`: one of the paper's experiments as a sweep of trials (parallel,
// seeded, recorded per trial); prints the conditions and writes trials.csv, conditions.json, the
// per-trial records and a plot.
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/calibration.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::cli {
namespace {

struct ExperimentArgs {
  std::string name;
  experiment::ExperimentParams params;
  std::string out;
  std::string format = "text";
  std::string robot = "models/amos2.xml";
  std::vector<std::string> model_files;  // --model: trained forward models, one file per kind
  bool plot = true;
  const CLI::Option* trials = nullptr;  // --trials; when not given: the experiment's default
};

std::string ConditionsText(const experiment::ExperimentResult& r) {
  std::string out;
  char buf[256];
  for (const auto& c : r.conditions) {
    std::string label;
    for (const auto& [k, v] : c.labels) label += k + "=" + v + "  ";
    std::snprintf(buf, sizeof buf, "%-48s %3d / %-3d succeeded   mean time %8.1f s  sd %7.1f s%s\n",
                  label.c_str(), c.successes, c.trials, c.mean_time_s, c.sd_time_s,
                  c.errors ? ("   (" + std::to_string(c.errors) + " errors)").c_str() : "");
    out += buf;
  }
  const auto& entry = experiment::FindExperiment(r.name);
  if (entry.analysis_text != nullptr) out += entry.analysis_text(r);
  out += experiment::CalibrationText(r.calibration);
  return out;
}

// runs sarnwalk's tools/plot_experiment.py (beside the build folder; never one in the working
// directory) on `dir`, with no shell in between, if Python with matplotlib is there; says so if
// not.
void Plot(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path script = io::FindShippedFile("tools/plot_experiment.py");
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (!script.empty() &&
      io::RunProgramQuietly({python, script.string(), fs::absolute(dir).string()}) == 0) {
    std::cerr << "wrote " << (dir / "plot.png").string() << "\n";
  } else {
    std::cerr << "no plot: needs python3 with matplotlib (python3-matplotlib) and "
                 "tools/plot_experiment.py\n";
  }
}

void RunExperimentCmd(ExperimentArgs& args, Context& ctx) {
  const auto& entry = experiment::FindExperiment(args.name);
  if (args.trials->count() == 0) args.params.trials = entry.default_trials;
  Validate(args.params);
  const std::filesystem::path dir =
      args.out.empty() ? std::filesystem::path("runs") / ("experiment-" + args.name)
                       : std::filesystem::path(args.out);
  io::RequireCreatableDirectory(dir / "records");  // before any model is trained or trial run
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  std::map<std::string, std::shared_ptr<const forward_model::LegModels>> cache;
  for (const auto& file : args.model_files) {  // the given models replace the cached defaults
    auto given = std::make_shared<const forward_model::LegModels>(
        forward_model::DeserializeLegModels(io::ReadFile(file), file));
    const std::string kind((*given)[0]->name());
    if (cache.count(kind)) throw UserError("--model: two files of " + kind + " forward models");
    cache[kind] = given;
    std::cerr << "using " << kind << " forward models " << file << "\n";
  }
  const experiment::ModelProvider models = [&](const std::string& kind) {
    auto& m = cache[kind];
    if (!m) {
      m = experiment::LoadOrTrainModels(kind, "", robot_xml,
                                        [](const std::string& s) { std::cerr << s << "\n"; });
    }
    return m;
  };
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  std::function<void(int, int)> progress;
  if (tty) {
    progress = [](int done, int total) {
      std::fprintf(stderr, "\r  %d / %d trials", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  std::cerr << "running " << args.name << " on " << experiment::EffectiveJobs(args.params.jobs)
            << " threads; records in " << (dir / "records").string() << "\n";
  const auto result =
      experiment::RunExperiment(entry, args.params, models, robot_xml, {dir / "records", progress});
  const std::string json = experiment::ConditionsJson(result);
  io::WriteFileAtomic(dir / "trials.csv", experiment::TrialsCsv(result));
  io::WriteFileAtomic(dir / "conditions.json", json);
  std::cerr << "wrote " << (dir / "trials.csv").string() << ", "
            << (dir / "conditions.json").string() << "\n";
  if (args.plot) Plot(dir);
  std::cout << (args.format == "json" ? json : ConditionsText(result));
  std::string failed;
  int n_failed = 0;
  for (const auto& rec : result.records) {
    const experiment::TrialResult r = experiment::ResultFromJson(rec.summary);
    if (r.status == "ok") continue;
    ++n_failed;
    failed += "  " + rec.id + ": " + r.status + ": " + r.reason + "\n";
  }
  if (n_failed > 0) {
    std::cerr << "sarnwalk: " << n_failed << " of " << result.records.size()
              << " trials did not run to their end:\n"
              << failed;
  }
  ctx.exit_code = n_failed > 0 ? kExitUnstable : kExitDone;
}

}  // namespace

void AddExperimentCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ExperimentArgs>();
  CLI::App* sub =
      app.add_subcommand("experiment", "run one of the paper's experiments as a sweep of trials: " +
                                           experiment::ExperimentNames());
  sub->add_option("name", args->name, "experiment: " + experiment::ExperimentNames())->required();
  args->trials =
      sub->add_option(
             "--trials", args->params.trials,
             "trials per condition (seeds 1..N; default: behaviours 10, elastic-terrain 20)")
          ->transform(DecimalInteger(INT_MIN, INT_MAX));  // the range: ExperimentParams
  sub->add_option("--jobs", args->params.jobs, "worker threads (0 = all cores)")
      ->transform(DecimalInteger(INT_MIN, INT_MAX))
      ->capture_default_str();
  sub->add_option("--duration", args->params.duration,
                  "simulated time per trial, s (0 = the experiment's default)")
      ->capture_default_str();
  sub->add_option("--calibrate", args->params.calibrate,
                  "calibration protocol: each arm's reflex thresholds at this quantile of its "
                  "own flat-ground error peaks, e.g. 0.95 (docs/reflexes.md; 0 = the rules' "
                  "fixed thresholds)")
      ->capture_default_str();
  sub->add_option("--out", args->out, "output folder (default: runs/experiment-NAME)");
  sub->add_option("--format", args->format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub->add_option("--robot", args->robot, "robot model file (MJCF)")->capture_default_str();
  sub->add_option("--model", args->model_files,
                  "trained forward models (sarnwalk train) to use instead of the cached default "
                  "ones, one file per kind (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_flag("!--no-plot", args->plot, "do not write plot.png");
  // trial parameters of every trial, on top of each course's defaults (no --show-config: a full
  // dump of one course's parameters would override the others' defaults when loaded back)
  sub->add_option("--config", args->params.config_file,
                  "TOML file of trial parameters for every trial (keys as in `run COURSE "
                  "--show-config`), applied after each course's defaults");
  sub->add_option("--set", args->params.sets,
                  "override one trial parameter of every trial: section.key=value (repeatable), "
                  "e.g. reflex.rule=manoonpong2013")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--param", args->params.course_params,
                  "course parameter of every trial: name=value (repeatable, as `run --param`; "
                  "not one the experiment varies, e.g. friction=2)")
      ->allow_extra_args(false)
      ->take_all();
  sub->callback([args, &ctx] { RunExperimentCmd(*args, ctx); });
}

}  // namespace sarnwalk::cli
