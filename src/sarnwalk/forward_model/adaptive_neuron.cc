#include "sarnwalk/forward_model/adaptive_neuron.h"

#include <cassert>
#include <cmath>

#include "sarnwalk/common/params.h"

namespace sarnwalk::forward_model {

AdaptiveNeuronModel::AdaptiveNeuronModel(const AdaptiveNeuronParams& params) : params_(params) {
  Validate(params_);
  for (auto& w : slots_) w = Weights{params_.initial_weight, params_.initial_weight,
                                     params_.initial_weight};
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

}  // namespace sarnwalk::forward_model
