#pragma once
// What every accepted set of forward models must do, for the model-file fuzz targets
// (model_file_fuzz.cc, legacy_model_file_fuzz.cc): save as a model file that loads back to the same
// text, and predict.
#include <string>

#include "fuzz/fuzz_util.h"
#include "sarnwalk/forward_model/model_file.h"

namespace sarnwalk::fuzz {

// aborts (libFuzzer keeps the input) if the models accepted from `text` do not save and load back,
// or load back to other models; then runs each model a few ticks in every gait slot.
inline void CheckAcceptedModels(forward_model::LegModels& models, const std::string& text) {
  std::string saved, again;
  if (!Accepts([&] {
        saved = forward_model::SerializeLegModels(models);
        again = forward_model::SerializeLegModels(forward_model::DeserializeLegModels(saved));
      })) {
    Fail("accepted models do not save as a model file that loads back", text);
  }
  if (saved != again) Fail("a saved model file loads back to other models", saved);
  for (auto& m : models) {
    m->ResetState();
    for (int slot = 0; slot < forward_model::kNumGaitSlots; ++slot) {
      m->SelectGait(slot);
      for (int t = 0; t < 3; ++t) (void)m->Predict(0.5 * t - 0.5);
    }
  }
}

}  // namespace sarnwalk::fuzz
