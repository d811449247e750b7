// `sarnwalk train`: trains the six forward models on flat ground (paper section 4.1) and writes the
// model file, the per-tick training series and a summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/provenance.h"
#include "sarnwalk/experiment/training.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::cli {
namespace {

constexpr std::string_view kModelFileName = "forward_models.json";  // forward_model/model_file.h

struct TrainArgs {
  std::string out = "runs/train";
  std::string forward_model{forward_model::kDefaultForwardModel};
  std::string robot = "models/amos2.xml";
  ConfigArgs config;
};

void Train(const TrainArgs& args, Context& ctx) {
  experiment::TrainingParams p;
  io::Configure(p, args.config.file, EffectiveSets(args.config));
  if (ShowConfig(args.config, p)) return;
  experiment::ValidateTraining(p);
  io::RequireCreatableDirectory(args.out);  // before the walk, not after it
  const std::string robot_xml = experiment::ReadRobotModel(args.robot);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  experiment::TrainingProgress progress;
  if (tty) {
    progress = [](std::string_view stage, long done, long total) {
      std::fprintf(stderr, "\r  %-8.*s %7ld / %ld", static_cast<int>(stage.size()), stage.data(),
                   done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  const experiment::TrainingResult r = experiment::TrainForwardModels(p, robot_xml, progress);
  nlohmann::json j;
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["forward_model"] = p.forward_model;
  j["ticks"] = r.series.rows.size();
  j["walk_wall_s"] = r.walk_wall_s;
  j["train_wall_s"] = r.train_wall_s;
  nlohmann::json legs = nlohmann::json::object();
  for (int l = 0; l < kNumLegs; ++l) {
    nlohmann::json leg;
    for (int g = 0; g < forward_model::kNumGaitSlots; ++g) {
      leg[std::string(experiment::kTrainingGaits[g])] = {{"mse", r.mse[l][g]},
                                                         {"weight_change", r.weight_change[l][g]}};
    }
    legs[std::string(kLegNames[l])] = leg;
  }
  j["legs"] = legs;
  j["params"] = io::ToJson(Flatten(p));
  j["provenance"] = experiment::Provenance();
  const std::filesystem::path dir(args.out);
  std::string wrote;
  if (r.status == "ok") {
    io::WriteFileAtomic(dir / kModelFileName, forward_model::SerializeLegModels(r.models));
    wrote = (dir / kModelFileName).string() + ", ";
  }
  io::WriteFileAtomic(dir / "training.csv", r.series.ToCsv());
  io::WriteFileAtomic(dir / "summary.json", j.dump(2) + "\n");
  std::cerr << "wrote " << wrote << (dir / "training.csv").string() << ", "
            << (dir / "summary.json").string() << "\n";
  std::cout << j.dump(2) << "\n";
  ctx.exit_code = r.status == "ok" ? 0 : 1;
}

}  // namespace

void AddTrainCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* sub = app.add_subcommand(
      "train",
      "train the six forward models on flat ground (wave, tetrapod, caterpillar, 2500 ticks each, "
      "3 cycles); writes " +
          std::string(kModelFileName) + ", training.csv and summary.json");
  sub->add_option("--out", args->out, "output folder")->capture_default_str();
  Shorthand(args->config,
            sub->add_option("--forward-model", args->forward_model, "forward model to train")
                ->check(CLI::IsMember(forward_model::ForwardModelNameList()))
                ->capture_default_str(),
            "forward_model");
  sub->add_option("--robot", args->robot, "robot model file (MJCF)")->capture_default_str();
  AddConfigOptions(sub, args->config);
  sub->callback([args, &ctx] { Train(*args, ctx); });
}

}  // namespace sarnwalk::cli
