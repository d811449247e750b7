#pragma once
// Where a trial's forward models come from: a file the user names, or the cached default training
// run, trained first when there is none (so `sarnwalk run COURSE --controller adaptive` works out of
// the box and says what it did).
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "sarnwalk/experiment/training.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::experiment {

// the cache file of the default training run of a model kind: runs/cache/forward_models_<kind>.txt.
std::filesystem::path DefaultModelPath(const std::string& kind);

// loads `path`; if `path` is empty, loads the default cache file of `kind`, training and writing it
// first (with default TrainingParams) if it does not exist. `say` receives one line per action
// ("training ... (no cached models)", "using cached ..."). Throws UserError for a missing, corrupt or
// mismatched file, or a failed training.
std::shared_ptr<const forward_model::LegModels> LoadOrTrainModels(
    const std::string& kind, const std::string& path, const std::string& robot_xml,
    const std::function<void(const std::string&)>& say = {}, const TrainingProgress& progress = {});

}  // namespace sarnwalk::experiment
