#include "sarnwalk/experiment/model_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/io/files.h"
#include "support/robot.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

// the cache file is a JSON model file whose name carries the kind and a key of the training setup
TEST(ModelCache, DefaultFilesAreJsonKeyedByKindAndRobot) {
  const std::string& robot = testing::RobotXml();
  const auto sarn = DefaultModelPath("sarn", robot),
             an = DefaultModelPath("adaptive-neuron", robot);
  EXPECT_EQ(sarn.extension(), ".json");
  EXPECT_EQ(sarn.filename().string().rfind("forward_models_sarn_", 0), 0u) << sarn;
  EXPECT_EQ(an.filename().string().rfind("forward_models_adaptive-neuron_", 0), 0u) << an;
  EXPECT_NE(sarn.filename().string().substr(20), an.filename().string().substr(31));
  EXPECT_NE(DefaultModelPath("sarn", robot + " "), sarn);
  EXPECT_EQ(DefaultModelPath("sarn", robot), sarn);
}

// the training's parameter keys (the cache key's text and the --set names) keep their names
TEST(ModelCache, TrainingParametersKeepTheirKeys) {
  TrainingParams p = DefaultTrainingParams("adaptive-neuron");
  EXPECT_EQ(p.forward_model, "adaptive-neuron");
  const auto fields = Flatten(p);
  EXPECT_NO_THROW(FindField(fields, "sarn.sarn.reservoir.units"));
  EXPECT_NO_THROW(FindField(fields, "sarn.pretrain.epochs"));
  EXPECT_NO_THROW(FindField(fields, "adaptive_neuron.output_gain"));
  EXPECT_NO_THROW(FindField(fields, "sim.substeps"));
  p.forward_model = "lstm";
  EXPECT_EQ(testing::ErrorOf([&] { ValidateTraining(p); }),
            "forward_model must be one of: sarn, adaptive-neuron, got lstm");
}

TEST(ModelCache, GivenFilesAreCheckedForTheirKindAndFormat) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_model_cache_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  forward_model::LegModels models;
  for (auto& m : models) m = std::make_unique<forward_model::AdaptiveNeuronModel>();
  const auto file = (dir / "an.json").string();
  io::WriteFileAtomic(file, forward_model::SerializeLegModels(models));
  const std::string& robot = testing::RobotXml();
  const auto loaded = LoadOrTrainModels("adaptive-neuron", file, robot);
  EXPECT_EQ((*loaded)[5]->name(), "adaptive-neuron");
  EXPECT_EQ(testing::ErrorOf([&] { LoadOrTrainModels("sarn", file, robot); }),
            file + " holds 'adaptive-neuron' forward models, not 'sarn'");
  EXPECT_EQ(testing::ErrorOf([&] { LoadOrTrainModels("lstm", file, robot); }),
            "unknown forward model 'lstm'; valid: sarn, adaptive-neuron");
  const auto old = (dir / "old.txt").string();
  io::WriteFileAtomic(old, "sarnwalk-forward-models 1\nkind adaptive-neuron\n");
  EXPECT_NE(testing::ErrorOf([&] {
              LoadOrTrainModels("adaptive-neuron", old, robot);
            }).find("convert them with: sarnwalk convert-model " + old + " NEW.json"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk::experiment
