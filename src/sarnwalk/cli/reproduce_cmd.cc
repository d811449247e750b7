// `sarnwalk reproduce`: every figure of the paper remade from its experiment, as a report
// (reproduce/report.h): DIR/report.json, the data and PNG figures of each figure, and
// DIR/index.html (drawn by tools/report/plots.py and tools/report/page.py).
#include <chrono>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/experiment/sweep.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/reproduce/report.h"

namespace sarnwalk::cli {
namespace {

struct ReproduceArgs {
  reproduce::ReproduceParams params;
  std::string only;
  std::string out = "runs/report";
  std::string robot = "models/amos2.xml";
  bool page = true;
};

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// runs a shipped tools/report script on `dir`; its output goes to the log. Throws UserError if it
// fails.
void RunTool(const std::string& script, const std::filesystem::path& dir,
             const std::filesystem::path& log) {
  namespace fs = std::filesystem;
  const fs::path path = io::FindShippedFile("tools/report/" + script);
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (path.empty()) throw UserError("tools/report/" + script + " is missing");
  if (io::RunProgram({python, path.string(), fs::absolute(dir).string()}, log) != 0) {
    throw UserError("tools/report/" + script +
                    " failed (needs python3 with matplotlib, "
                    "scripts/install-deps.sh installs it); its output is in " +
                    log.string());
  }
}

void Reproduce(ReproduceArgs& args, Context& ctx) {
  args.params.only = SplitComma(args.only);
  reproduce::ValidateReproduce(args.params);  // bad input fails before anything is written
  const std::filesystem::path dir(args.out);
  io::RequireCreatableDirectory(dir);
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  std::filesystem::create_directories(dir);
  const auto log_path = dir / "reproduce.log";
  std::ofstream log_file(log_path, std::ios::trunc);
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex mutex;
  const auto log = [&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(mutex);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%6.1f s] ", s);
    std::cerr << stamp << line << std::endl;
    log_file << stamp << line << std::endl;
  };
  log(std::string("sarnwalk reproduce") + (args.params.quick ? " --quick" : "") + " into " +
      dir.string() + " on " + std::to_string(experiment::EffectiveJobs(args.params.jobs)) +
      " threads");
  reproduce::RunReproduce(dir, args.params, robot_xml, log);
  log("wrote " + (dir / "report.json").string());
  if (args.page) {
    log_file.flush();
    RunTool("plots.py", dir, log_path);
    RunTool("page.py", dir, log_path);
    log("wrote the figures and " + (dir / "index.html").string());
  }
  std::cout << "report: "
            << std::filesystem::absolute(dir / (args.page ? "index.html" : "report.json")).string()
            << "\n";
  ctx.exit_code = kExitDone;
}

}  // namespace

void AddReproduceCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "remake every figure of the paper from its experiment: DIR/index.html (paper and "
      "reproduction side by side, with verdicts) and DIR/report.json (every number)");
  sub->add_option("--out", args->out, "report folder")->capture_default_str();
  sub->add_option("--jobs", args->params.jobs, "worker threads of the sweeps (0 = all cores)")
      ->transform(DecimalInteger(INT_MIN, INT_MAX))  // the range: ValidateReproduce
      ->capture_default_str();
  sub->add_flag("--quick", args->params.quick,
                "fewer seeds and trials, no videos (a check of the whole pipeline)");
  sub->add_option("--only", args->only,
                  "comma-separated figures to run: " + reproduce::FigureIds());
  sub->add_option("--robot", args->robot, "robot model file (MJCF)")->capture_default_str();
  sub->add_flag("!--no-page", args->page,
                "write report.json and the data only (no plots, no page)");
  sub->callback([args, &ctx] { Reproduce(*args, ctx); });
}

}  // namespace sarnwalk::cli
