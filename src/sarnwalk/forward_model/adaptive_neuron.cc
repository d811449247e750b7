#include "sarnwalk/forward_model/adaptive_neuron.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_read.h"
#include "sarnwalk/common/params.h"

namespace sarnwalk::forward_model {

AdaptiveNeuronModel::AdaptiveNeuronModel(const AdaptiveNeuronParams& params) : params_(params) {
  Validate(params_);
  for (auto& w : slots_)
    w = Weights{params_.initial_weight, params_.initial_weight, params_.initial_weight};
}

void AdaptiveNeuronModel::SelectGait(int slot) {
  assert(slot >= 0 && slot < kNumGaitSlots);
  slot_ = slot;
}

void AdaptiveNeuronModel::ResetState() {
  o_ = 0;
  o_prev_ = 0;
  f_ = -1;
}

double AdaptiveNeuronModel::Forward(double efference) {
  const Weights& w = slots_[slot_];
  o_prev_ = o_;
  o_ = std::tanh(w.w_in * efference + w.w_rec * o_prev_ + w.b);
  const double o_f = std::tanh(params_.output_gain * o_);
  return 0.5 * (1.0 - o_f);
}

double AdaptiveNeuronModel::Predict(double efference) { return Forward(efference); }

double AdaptiveNeuronModel::Train(double efference, double actual_contact) {
  const double prediction = Forward(efference);
  f_ = LowPassFootSignal(f_, actual_contact, params_.foot_filter);
  Weights& w = slots_[slot_];
  if (!w.converged) {
    const double o_f = 1.0 - 2.0 * prediction;
    w.e_bar = 0.9 * w.e_bar + 0.1 * (f_ - o_f);
    w.calm_ticks = std::fabs(w.e_bar) < params_.stop_error ? w.calm_ticks + 1 : 0;
    if (w.calm_ticks > params_.stop_ticks) {
      w.converged = true;
    } else {
      const double grad = params_.learning_rate * (f_ - o_) * (1.0 - o_ * o_);
      w.w_rec += grad * o_prev_;
      w.w_in += grad * efference;
      w.b += grad;
    }
  }
  return prediction;
}

double AdaptiveNeuronModel::WeightNorm(int slot) const {
  const Weights& w = slots_[slot];
  return std::sqrt(w.w_in * w.w_in + w.w_rec * w.w_rec + w.b * w.b);
}

nlohmann::json AdaptiveNeuronModel::ToJson() const {
  AdaptiveNeuronParams params = params_;
  nlohmann::json slots = nlohmann::json::array();
  for (const Weights& w : slots_) {
    slots.push_back({{"w_in", w.w_in},
                     {"w_rec", w.w_rec},
                     {"b", w.b},
                     {"converged", w.converged},
                     {"calm_ticks", w.calm_ticks},
                     {"e_bar", w.e_bar}});
  }
  return {{"params", FieldsToJson(Flatten(params))}, {"slots", std::move(slots)}};
}

std::unique_ptr<ForwardModel> AdaptiveNeuronModel::FromJson(const nlohmann::json& j,
                                                            const std::string& where) {
  ExpectKeys(j, {"params", "slots"}, where);
  AdaptiveNeuronParams params;
  FieldsFromJson(j["params"], Flatten(params), where + ".params");
  auto model = std::make_unique<AdaptiveNeuronModel>(params);
  const nlohmann::json& slots = j["slots"];
  if (!slots.is_array() || slots.size() != kNumGaitSlots) {
    throw UserError(where + ".slots: expected " + std::to_string(kNumGaitSlots) +
                    " gait slots, got " + DescribeJson(slots));
  }
  for (int g = 0; g < kNumGaitSlots; ++g) {
    const nlohmann::json& s = slots[g];
    const std::string at = where + ".slots[" + std::to_string(g) + "]";
    ExpectKeys(s, {"w_in", "w_rec", "b", "converged", "calm_ticks", "e_bar"}, at);
    Weights w;
    w.w_in = JsonNumber(s["w_in"], at + ".w_in");
    w.w_rec = JsonNumber(s["w_rec"], at + ".w_rec");
    w.b = JsonNumber(s["b"], at + ".b");
    w.converged = JsonBool(s["converged"], at + ".converged");
    w.calm_ticks = static_cast<int>(
        JsonInteger(s["calm_ticks"], 0, std::numeric_limits<int>::max(), at + ".calm_ticks"));
    w.e_bar = JsonNumber(s["e_bar"], at + ".e_bar");
    model->SetWeights(g, w);
  }
  return model;
}

}  // namespace sarnwalk::forward_model
