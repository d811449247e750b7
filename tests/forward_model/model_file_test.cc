#include "sarnwalk/forward_model/model_file.h"

#include <gtest/gtest.h>

#include "sarnwalk/common/serial.h"

#include "support/user_error.h"

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"

namespace sarnwalk::forward_model {
namespace {

// six small models, each trained a little on a square wave (gaits 0 and 1 stored, 2 not).
LegModels Trained(bool sarn) {
  LegModels models;
  for (int l = 0; l < kNumLegs; ++l) {
    if (sarn) {
      SarnModelParams p;
      p.sarn.reservoir.units = 8;
      p.pretrain.ip = p.pretrain.timescale = false;
      models[l] = std::make_unique<SarnForwardModel>(p, 10 + l);
    } else {
      models[l] = std::make_unique<AdaptiveNeuronModel>();
    }
    for (int g = 0; g < 2; ++g) {
      models[l]->SelectGait(g);
      for (int t = 0; t < 300; ++t) {
        const bool swing = (t + 7 * l) % (40 + 10 * g) < 6;
        models[l]->Train(swing ? 0.8 : -1.0, swing ? 0.0 : 1.0);
      }
      models[l]->StoreGait();
    }
    models[l]->ResetState();
  }
  return models;
}

void ExpectSamePredictions(LegModels& a, LegModels& b) {
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < kNumGaitSlots; ++g) {
      a[l]->SelectGait(g);
      b[l]->SelectGait(g);
      a[l]->ResetState();
      b[l]->ResetState();
      for (int t = 0; t < 100; ++t) {
        const double u = t % 30 < 5 ? 0.9 : -1.0;
        ASSERT_EQ(a[l]->Predict(u), b[l]->Predict(u)) << "leg " << l << " gait " << g;
      }
    }
  }
}

TEST(ModelFile, SarnRoundTripIsExact) {
  LegModels models = Trained(true);
  const std::string text = SerializeLegModels(models);
  LegModels loaded = DeserializeLegModels(text, "t.models");
  EXPECT_EQ(SerializeLegModels(loaded), text);
  ExpectSamePredictions(models, loaded);
}

TEST(ModelFile, AdaptiveNeuronRoundTripIsExact) {
  LegModels models = Trained(false);
  const std::string text = SerializeLegModels(models);
  LegModels loaded = DeserializeLegModels(text);
  EXPECT_EQ(SerializeLegModels(loaded), text);
  ExpectSamePredictions(models, loaded);
}

std::string ErrorOf(std::string_view text) {
  return testing::ErrorOf([&] { DeserializeLegModels(text, "m.txt"); });
}

TEST(ModelFile, CorruptTruncatedAndForeignFilesAreClearErrors) {
  const std::string text = SerializeLegModels(Trained(false));
  std::string flipped = text;
  flipped[text.size() / 2] ^= 1;
  EXPECT_EQ(ErrorOf(flipped), "m.txt: checksum mismatch: the file is corrupt");
  EXPECT_EQ(ErrorOf(text.substr(0, text.size() / 2)), "m.txt: checksum line missing (truncated file?)");
  EXPECT_NE(ErrorOf("sarnwalk-forward-models 7\n").find("format version 7 is not supported"),
            std::string::npos);
  EXPECT_NE(ErrorOf("hello\n").find("not a sarnwalk forward-model file"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("empty file"), std::string::npos);
}

// a model whose weights are not finite is refused even with a valid checksum (it used to load and
// predict NaN).
TEST(ModelFile, NonFiniteAdaptiveNeuronWeightsAreRefused) {
  const std::string text = SerializeLegModels(Trained(false));
  const size_t slot = text.find("\nslot 0 ");
  ASSERT_NE(slot, std::string::npos);
  const size_t w_in = slot + std::string("\nslot 0 ").size();
  const size_t end = text.find(' ', w_in);
  std::string bad = text.substr(0, w_in) + "nan" + text.substr(end);
  bad = bad.substr(0, bad.rfind("checksum "));
  bad += "checksum " + HexU64(Fnv1a64(bad)) + "\n";
  EXPECT_NE(ErrorOf(bad).find("slot 0 has a non-finite weight"), std::string::npos) << ErrorOf(bad);
}

}  // namespace
}  // namespace sarnwalk::forward_model
