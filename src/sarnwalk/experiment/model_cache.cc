#include "sarnwalk/experiment/model_cache.h"

#include <cstdlib>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/version.h"

namespace sarnwalk::experiment {

std::filesystem::path CacheFolder() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "sarnwalk";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') {
    return std::filesystem::path(home) / ".cache" / "sarnwalk";
  }
  throw UserError(
      "no cache folder for the default forward models: set XDG_CACHE_HOME or HOME to an absolute "
      "path, or give the models with --model FILE");
}

TrainingParams DefaultTrainingParams(const std::string& kind) {
  TrainingParams p;
  p.forward_model = kind;
  return p;
}

std::filesystem::path DefaultModelPath(const std::string& kind, const std::string& robot_xml) {
  TrainingParams p = DefaultTrainingParams(kind);
  const std::string key_text = io::ToToml(Flatten(p)) + "\n" + robot_xml + "\n" + kVersion +
                               "\nmodel file version " +
                               std::to_string(forward_model::kModelFileVersion);
  return CacheFolder() / ("forward_models_" + kind + "_" + HexU64(Fnv1a64(key_text)) + ".json");
}

std::shared_ptr<const forward_model::LegModels> LoadOrTrainModels(
    const std::string& kind, const std::string& path, const std::string& robot_xml,
    const std::function<void(const std::string&)>& say, const TrainingProgress& progress) {
  auto tell = [&](const std::string& s) {
    if (say) say(s);
  };
  forward_model::FindForwardModel(kind);  // an unknown kind lists the valid ones
  std::filesystem::path file = path;
  if (file.empty()) {
    file = DefaultModelPath(kind, robot_xml);
    if (!std::filesystem::exists(file)) {
      tell("no cached " + kind + " forward models at " + file.string() +
           ": training them first (sarnwalk train)");
      TrainingResult r = TrainForwardModels(DefaultTrainingParams(kind), robot_xml, progress);
      if (r.status != "ok") throw UserError("training the forward models failed: " + r.reason);
      io::WriteFileAtomic(file, forward_model::SerializeLegModels(r.models));
      tell("wrote " + file.string());
    } else {
      tell("using cached " + kind + " forward models " + file.string());
    }
  }
  auto models = std::make_shared<forward_model::LegModels>(
      forward_model::DeserializeLegModels(io::ReadFile(file), file.string()));
  if ((*models)[0]->name() != kind) {
    throw UserError(file.string() + " holds '" + std::string((*models)[0]->name()) +
                    "' forward models, not '" + kind + "'");
  }
  return models;
}

}  // namespace sarnwalk::experiment
