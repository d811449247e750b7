#include "sarnwalk/experiment/training.h"

#include <gtest/gtest.h>

#include "sarnwalk/experiment/robustness.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/forward_model/model_file.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

// The paper's protocol (2500 ticks per gait, 3 cycles) walked once in simulation for all tests.
class Training : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new std::string(testing::RobotXml());
    walk_ = new WalkRecord(RecordTrainingWalk(TrainingParams{}, *robot_));
    result_ = new TrainingResult(LearnFromWalk(TrainingParams{}, *walk_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete walk_;
    delete robot_;
  }
  static std::string* robot_;
  static WalkRecord* walk_;
  static TrainingResult* result_;
};
std::string* Training::robot_ = nullptr;
WalkRecord* Training::walk_ = nullptr;
TrainingResult* Training::result_ = nullptr;

TEST_F(Training, WalkFollowsTheProtocol) {
  ASSERT_EQ(walk_->status, "ok") << walk_->reason;
  ASSERT_EQ(walk_->ctr.size(), 22500u);
  EXPECT_EQ(walk_->slot[2499], 0);
  EXPECT_EQ(walk_->slot[2500], 1);
  EXPECT_EQ(walk_->slot[5000], 2);
  EXPECT_EQ(walk_->slot[7500], 0);
  // every foot is on the ground most of the time and lifts in every gait block
  for (int l = 0; l < kNumLegs; ++l) {
    for (int block = 0; block < 9; ++block) {
      int lifted = 0, loaded = 0;
      for (int t = block * 2500; t < (block + 1) * 2500; ++t) {
        lifted += walk_->fc[t][l] < 0.1;
        loaded += walk_->fc[t][l] > 0.5;
      }
      EXPECT_GT(lifted, 100) << kLegNames[l] << " block " << block;
      EXPECT_GT(loaded, 1250) << kLegNames[l] << " block " << block;
    }
  }
}

// Threshold: MSE of the a-priori prediction over the last 500 ticks of each gait's last block
// below 0.08 (the contact is in [0, 1]; predicting its mean would give 0.1 - 0.2).
TEST_F(Training, EveryLegPredictsEveryGait) {
  ASSERT_EQ(result_->status, "ok") << result_->reason;
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < 3; ++g) {
      EXPECT_LT(result_->mse[l][g], 0.08) << kLegNames[l] << " " << kTrainingGaits[g];
      // and it beats predicting the block's mean contact by a wide margin
      double mean = 0, var = 0;
      const int from = 15000 + g * 2500 + 2000, to = from + 500;
      for (int t = from; t < to; ++t) mean += walk_->fc[t][l] / 500;
      for (int t = from; t < to; ++t)
        var += (walk_->fc[t][l] - mean) * (walk_->fc[t][l] - mean) / 500;
      EXPECT_LT(result_->mse[l][g], 0.5 * var) << kLegNames[l] << " " << kTrainingGaits[g];
    }
  }
}

// Convergence: the readout-weight norm of each gait changes by less than 25 % over the last 500
// ticks of its block (RLS with forgetting 0.999 keeps small fluctuations, as the paper notes).
TEST_F(Training, ReadoutWeightsConvergeWithinABlock) {
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < 3; ++g) {
      EXPECT_LT(result_->weight_change[l][g], 0.25) << kLegNames[l] << " " << kTrainingGaits[g];
    }
  }
}

TEST_F(Training, SavedModelsReloadToTheSamePredictions) {
  const std::string text = forward_model::SerializeLegModels(result_->models);
  auto loaded = forward_model::DeserializeLegModels(text);
  EXPECT_EQ(forward_model::SerializeLegModels(loaded), text);
}

// Fig. 5 j-k: 2 % noise on the efference copy for 50 ticks, and no input for 40 ticks, on the
// tetrapod stretch of the last cycle. The error returns to its undisturbed level within 150 ticks
// after the noise and within 600 ticks after the missing input (measured: 193-484 ticks; the
// reservoir's slowest modes, spectral radius 0.95 with leak 1/5, fade over ~100 ticks each).
TEST_F(Training, PredictionRecoversFromNoiseAndMissingInput) {
  for (int l = 0; l < kNumLegs; ++l) {
    std::vector<double> u, fc;
    for (int t = 17500; t < 17500 + 1500; ++t) {
      u.push_back(walk_->ctr[t][l]);
      fc.push_back(walk_->fc[t][l]);
    }
    PerturbationParams noise;
    const auto rn = RunPerturbation(*result_->models[l], 1, u, fc, noise);
    EXPECT_GE(rn.recovery_ticks, 0) << kLegNames[l];
    EXPECT_LE(rn.recovery_ticks, 150) << kLegNames[l];
    EXPECT_LT(rn.mse_corrupted, rn.mse_clean + 0.02) << kLegNames[l];
    PerturbationParams missing;
    missing.kind = "missing";
    missing.start = 280;
    missing.length = 40;
    const auto rm = RunPerturbation(*result_->models[l], 1, u, fc, missing);
    EXPECT_GE(rm.recovery_ticks, 0) << kLegNames[l];
    EXPECT_LE(rm.recovery_ticks, 600) << kLegNames[l] << " missing";
    EXPECT_GT(rm.max_deviation, 0.0) << kLegNames[l];  // the missing input does disturb it
  }
}

TEST(TrainingShort, SameSeedSameModelsBitForBit) {
  const std::string& robot = testing::RobotXml();
  TrainingParams p;
  p.gait_block = 400;
  p.cycles = 1;
  p.eval_ticks = 100;
  p.models.sarn.pretrain.epochs = 2;
  p.models.sarn.pretrain.window = 300;
  const auto a = TrainForwardModels(p, robot);
  const auto b = TrainForwardModels(p, robot);
  ASSERT_EQ(a.status, "ok") << a.reason;
  EXPECT_EQ(forward_model::SerializeLegModels(a.models),
            forward_model::SerializeLegModels(b.models));
  EXPECT_EQ(a.series.ToCsv(), b.series.ToCsv());
  // the reservoir seed of the field list is the one the legs draw from (leg i: seed + i)
  p.models.sarn.sarn.reservoir.seed = 7;
  const auto c = TrainForwardModels(p, robot);
  ASSERT_EQ(c.status, "ok") << c.reason;
  EXPECT_NE(forward_model::SerializeLegModels(c.models),
            forward_model::SerializeLegModels(a.models));
}

}  // namespace
}  // namespace sarnwalk::experiment
