#pragma once
// Where a trial's forward models come from: a file the user names, or the cached default training
// run, trained first when there is none (so `sarnwalk run COURSE --controller adaptive` works out
// of the box and says what it did).
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "sarnwalk/experiment/training.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::experiment {

// the folder of the cached default models: $XDG_CACHE_HOME/sarnwalk, else ~/.cache/sarnwalk
// (both must be absolute); throws UserError if neither is set.
std::filesystem::path CacheFolder();

// the parameters of the default training run of a model kind: the defaults, forward_model = kind.
TrainingParams DefaultTrainingParams(const std::string& kind);

// the cache file of the default training run of a model kind for the robot model `robot_xml`:
// CacheFolder()/forward_models_<kind>_<key>.json (forward_model/model_file.h), key = the FNV-1a
// hash of the default training parameters (as TOML), the robot model text, the sarnwalk version
// and the model file version, so that another training setup, robot, release or file format never
// reuses old models.
std::filesystem::path DefaultModelPath(const std::string& kind, const std::string& robot_xml);

// loads `path`; if `path` is empty, loads the default cache file of `kind`, training and writing it
// first (with default TrainingParams) if it does not exist. `say` receives one line per action
// ("training ... (no cached models)", "using cached ..."). Throws UserError for a missing, corrupt
// or mismatched file, or a failed training.
std::shared_ptr<const forward_model::LegModels> LoadOrTrainModels(
    const std::string& kind, const std::string& path, const std::string& robot_xml,
    const std::function<void(const std::string&)>& say = {}, const TrainingProgress& progress = {});

}  // namespace sarnwalk::experiment
