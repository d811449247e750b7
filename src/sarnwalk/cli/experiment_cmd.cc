// `sarnwalk experiment NAME`: one of the paper's experiments as a sweep of trials (parallel,
// seeded, recorded per trial); prints the conditions and writes trials.csv, conditions.json, the
// per-trial records and a plot. With --shard (or in a Slurm job array) it runs one shard and
// writes its records only; --aggregate writes the tables from the records (docs/cluster.md).
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/calibration.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/generalization.h"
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
  std::string shard;                    // --shard K/N ("" = the Slurm job array's task, if any)
  bool aggregate = false;               // --aggregate: the tables from the records alone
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
    std::cerr << "no plot: " << python << " tools/plot_experiment.py " << dir.string()
              << " did not succeed (it needs python3 with matplotlib, python3-matplotlib; run it "
                 "to see why)\n";
  }
}

// the forward models of a kind: the --model files, else the cached default ones, trained first if
// `may_train` (a shard or an aggregation never trains: every task of an array would train its own).
experiment::ModelProvider Models(const ExperimentArgs& args, const std::string& robot_xml,
                                 bool may_train) {
  auto cache =
      std::make_shared<std::map<std::string, std::shared_ptr<const forward_model::LegModels>>>();
  for (const auto& file : args.model_files) {  // the given models replace the cached defaults
    auto given = std::make_shared<const forward_model::LegModels>(
        forward_model::DeserializeLegModels(io::ReadFile(file), file));
    const std::string kind((*given)[0]->name());
    if (cache->count(kind)) throw UserError("--model: two files of " + kind + " forward models");
    (*cache)[kind] = given;
    std::cerr << "using " << kind << " forward models " << file << "\n";
  }
  return [cache, &robot_xml, may_train](const std::string& kind) {
    auto& m = (*cache)[kind];
    if (!m) {
      const auto file = experiment::DefaultModelPath(kind, robot_xml);
      if (!may_train && !std::filesystem::exists(file)) {
        throw UserError("no " + kind + " forward models: a shard or --aggregate trains none; " +
                        "train them once (sarnwalk train --forward-model " + kind +
                        " --out DIR) and pass --model DIR/forward_models.json (not cached at " +
                        file.string() + ")");
      }
      m = experiment::LoadOrTrainModels(kind, "", robot_xml,
                                        [](const std::string& s) { std::cerr << s << "\n"; });
    }
    return m;
  };
}

// "N s" under a minute, else "N min".
std::string Elapsed(double seconds) {
  const long s = static_cast<long>(seconds);
  return s < 60 ? std::to_string(s) + " s" : std::to_string(s / 60) + " min";
}

// the progress of a sweep on standard error: on a terminal one line redrawn in place; otherwise
// (a log file) plain lines "<what>: D/T trials (P%), E elapsed", one whenever a further 5 % of the
// trials are done or 10 s have passed since the last line, and one at the end.
std::function<void(int, int)> Progress(const std::string& what) {
  if (::isatty(STDERR_FILENO) != 0) {
    return [](int done, int total) {
      std::fprintf(stderr, "\r  %d / %d trials", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  using Clock = std::chrono::steady_clock;
  struct State {
    Clock::time_point start = Clock::now(), last = start;
    int step = 0;  // the last 5 % step printed
  };
  auto state = std::make_shared<State>();
  return [state, what](int done, int total) {
    const auto now = Clock::now();
    const int step = done * 20 / std::max(1, total);
    if (done < total && step == state->step && now - state->last < std::chrono::seconds(10)) return;
    state->step = step;
    state->last = now;
    const double elapsed = std::chrono::duration<double>(now - state->start).count();
    std::fprintf(stderr, "%s: %d/%d trials (%d%%), %s elapsed\n", what.c_str(), done, total,
                 done * 100 / std::max(1, total), Elapsed(elapsed).c_str());
    std::fflush(stderr);
  };
}

// lists the trials that did not run to their end; exit 3 if there are any.
void ReportFailures(const std::vector<experiment::SweepRecord>& records, Context& ctx) {
  std::string failed;
  int n_failed = 0;
  for (const auto& rec : records) {
    const experiment::TrialResult r = experiment::ResultFromJson(rec.summary);
    if (r.status == "ok") continue;
    ++n_failed;
    failed += "  " + rec.id + ": " + r.status + ": " + r.reason + "\n";
  }
  if (n_failed > 0) {
    std::cerr << "sarnwalk: " << n_failed << " of " << records.size()
              << " trials did not run to their end:\n"
              << failed;
  }
  ctx.exit_code = n_failed > 0 ? kExitUnstable : kExitDone;
}

// writes the tables (and the plot) of a whole experiment and prints its conditions.
void WriteTables(const experiment::ExperimentResult& result, const std::filesystem::path& dir,
                 const ExperimentArgs& args, Context& ctx) {
  const std::string json = experiment::ConditionsJson(result);
  io::WriteFileAtomic(dir / "trials.csv", experiment::TrialsCsv(result));
  io::WriteFileAtomic(dir / "conditions.json", json);
  std::cerr << "wrote " << (dir / "trials.csv").string() << ", "
            << (dir / "conditions.json").string() << "\n";
  if (args.plot) Plot(dir);
  std::cout << (args.format == "json" ? json : ConditionsText(result));
  ReportFailures(result.records, ctx);
}

// `--aggregate`: the tables from the records folder alone; exit 4 and nothing written if a trial
// has no record made with these parameters.
void Aggregate(const experiment::ExperimentEntry& entry, const ExperimentArgs& args,
               const std::filesystem::path& dir, Context& ctx) {
  if (!std::filesystem::is_directory(dir / "records")) {
    throw UserError("--aggregate: no records folder '" + (dir / "records").string() + "'");
  }
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  const auto a = experiment::AggregateExperiment(entry, args.params, Models(args, robot_xml, false),
                                                 robot_xml, dir / "records");
  if (a.missing.empty() && a.foreign.empty()) return WriteTables(a.result, dir, args, ctx);
  const auto list = [](const std::vector<std::string>& ids) {
    std::string s;
    for (const auto& id : ids) s += "  " + id + "\n";
    return s;
  };
  if (!a.missing.empty()) {
    std::cerr << "sarnwalk: " << a.missing.size() << " trials have no record in "
              << (dir / "records").string() << ":\n"
              << list(a.missing);
  }
  if (!a.foreign.empty()) {
    std::cerr << "sarnwalk: " << a.foreign.size()
              << " records were made with other parameters (another --trials, --duration, --set, "
                 "--param, models or sarnwalk commit) or are damaged; refused:\n"
              << list(a.foreign);
  }
  std::cerr << "sarnwalk: no tables written: run the missing trials (their shards again, or the "
               "experiment without --shard), then --aggregate\n";
  ctx.exit_code = kExitIncomplete;
}

// the shard this process runs: --shard, else the Slurm job array's task (none outside one).
std::optional<experiment::Shard> ShardOf(const ExperimentArgs& args) {
  if (args.aggregate) {
    if (!args.shard.empty()) throw UserError("--shard and --aggregate exclude each other");
    return std::nullopt;
  }
  if (!args.shard.empty()) return experiment::ParseShard(args.shard);
  return experiment::ShardFromEnvironment();
}

void RunExperimentCmd(ExperimentArgs& args, Context& ctx) {
  const auto& entry = experiment::FindExperiment(args.name);
  if (args.trials->count() == 0) args.params.trials = entry.default_trials;
  Validate(args.params);
  const std::optional<experiment::Shard> shard = ShardOf(args);
  const std::filesystem::path dir =
      args.out.empty() ? std::filesystem::path("runs") / ("experiment-" + args.name)
                       : std::filesystem::path(args.out);
  if (args.aggregate) return Aggregate(entry, args, dir, ctx);
  io::RequireCreatableDirectory(dir / "records");  // before any model is trained or trial run
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  const auto models = Models(args, robot_xml, !shard);
  const std::string what = "experiment " + args.name +
                           (shard ? " shard " + experiment::ShardText(*shard) : std::string());
  const auto started = [&] {  // once the plan is checked: no such line before a bad input's error
    std::cerr << "running " << what << " on " << experiment::EffectiveJobs(args.params.jobs)
              << " threads; records in " << (dir / "records").string() << "\n";
  };
  const auto result = experiment::RunExperiment(entry, args.params, models, robot_xml,
                                                {dir / "records", Progress(what), shard, started});
  if (!shard) return WriteTables(result, dir, args, ctx);
  int reused = 0;
  for (const auto& rec : result.records) reused += rec.reused ? 1 : 0;
  std::cerr << what << ": " << result.records.size() << " trials done (" << reused << " reused) in "
            << (dir / "records").string()
            << "; the tables: --aggregate once every shard has ended\n";
  ReportFailures(result.records, ctx);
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
             "trials per condition (seeds 1..N; default: elastic-terrain 20, the others 10)")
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
  sub->add_flag("--tuning", args->params.tuning,
                "run the tuning seeds 1000..999+N instead of the evaluation seeds 1..N (for "
                "tuning a parameter; docs/generalization.md)");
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
  sub->add_option("--shard", args->shard,
                  "run only shard K of N (K 0-based): the trials i (plan order) with i mod N = K; "
                  "writes records only (default in a Slurm job array: its task; docs/cluster.md)");
  sub->add_flag("--aggregate", args->aggregate,
                "write the tables from the records folder alone, running no trial (after the "
                "shards); lists the trials without a record and exits 4 if any");
  sub->add_option("--course", args->params.course, "experiment sweep: the course");
  sub->add_option("--grid", args->params.grid,
                  "experiment sweep: KEY=v1,v2,... (repeatable; a trial key as in --set, or "
                  "course.NAME for a course parameter as in --param); the cross product is swept")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--family", args->params.families,
                  "experiment generalization: run only these families (repeatable or "
                  "comma-separated; default: all of " +
                      experiment::FamilyNames() + ")")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->take_all();
  sub->callback([args, &ctx] { RunExperimentCmd(*args, ctx); });
}

}  // namespace sarnwalk::cli
