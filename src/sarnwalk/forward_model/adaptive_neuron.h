#pragma once
// The adaptive-neuron forward model of Manoonpong et al. 2013 (the baseline of Dasgupta et al.
// 2015, Fig. 9). One recurrent tanh neuron per leg and gait:
//
//   a(t) = w_in m_C(t) + w_rec o(t-1) + b,    o(t) = tanh(a(t))
//   o_f(t) = tanh(50 o(t))                                 (output post-processing, a hard step)
//   f(t) = 0.2 (1 - 2 FC(t)) + 0.8 f(t-1)                   (foot signal: -1 contact, +1 swing)
//   e_L = f - o                                             (learning error)
//   w_rec += eta e_L (1 - o^2) o(t-1),  w_in += eta e_L (1 - o^2) m_C(t),  b += eta e_L (1 - o^2)
//   w_in = w_rec = b = 1 at start, eta = 0.01
//   stop rule: e_bar = 0.9 e_bar + 0.1 (f - o_f); after more than 300 consecutive ticks with
//   |e_bar| < 0.2 the slot has converged and learning stops (eta = 0).
//
// The prediction in the shared convention is the expected contact (1 - o_f) / 2 in [0, 1].
//
// Saved as JSON (ToJson): {"params": AdaptiveNeuronParams by field name, "slots": one object per
// gait slot {"w_in", "w_rec", "b", "converged", "calm_ticks", "e_bar"}}.
#include <array>
#include <memory>
#include <string>

#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::forward_model {

// the original foot-signal preprocessing of Manoonpong et al. 2013: contact FC in [0, 1] to
// f in [-1, 1] (-1 = contact), low-passed with weight `a` on the new sample:
// f(t) = a (1 - 2 FC(t)) + (1 - a) f(t-1).
inline double LowPassFootSignal(double f_prev, double contact, double a) {
  return a * (1.0 - 2.0 * contact) + (1.0 - a) * f_prev;
}

struct AdaptiveNeuronParams {
  double learning_rate = 0.01;  // eta
  double output_gain = 50.0;    // gain of the output post-processing tanh
  double foot_filter = 0.2;     // weight of the new foot sample in the low-pass of f
  double stop_error = 0.2;      // |e_bar| below this counts toward convergence
  int stop_ticks = 300;         // ticks below stop_error that end learning
  double initial_weight = 1.0;  // w_in, w_rec and b at start

  template <class V>
  void Visit(V& v) {
    v("learning_rate", learning_rate, {.lo = 0.0, .hi = 1.0, .doc = "gradient step eta"});
    v("output_gain", output_gain,
      {.lo = 0.0, .hi = 1000.0, .lo_open = true, .doc = "gain of the output step tanh(g o)"});
    v("foot_filter", foot_filter,
      {.lo = 0.0, .hi = 1.0, .lo_open = true, .doc = "low-pass weight of the new foot sample"});
    v("stop_error", stop_error,
      {.lo = 0.0, .hi = 2.0, .doc = "error level that counts as converged"});
    v("stop_ticks", stop_ticks,
      {.unit = "ticks", .lo = 1, .hi = 1000000, .doc = "converged ticks that stop learning"});
    v("initial_weight", initial_weight,
      {.lo = -10.0, .hi = 10.0, .doc = "w_in = w_rec = b at start"});
  }
};

class AdaptiveNeuronModel final : public ForwardModel {
 public:
  static constexpr std::string_view kName = "adaptive-neuron";

  explicit AdaptiveNeuronModel(const AdaptiveNeuronParams& params = {});
  // from ToJson()'s JSON; throws UserError naming `where` (file and place) and the problem.
  static std::unique_ptr<ForwardModel> FromJson(const nlohmann::json& j, const std::string& where);

  std::string_view name() const override { return kName; }
  std::unique_ptr<ForwardModel> Clone() const override {
    return std::make_unique<AdaptiveNeuronModel>(*this);
  }
  void Prepare(const Eigen::VectorXd&) override {}
  void SelectGait(int slot) override;
  int gait() const override { return slot_; }
  double Predict(double efference) override;
  double Train(double efference, double actual_contact) override;
  void StoreGait() override {}
  void ResetState() override;
  double WeightNorm(int slot) const override;
  std::string failure() const override { return ""; }
  nlohmann::json ToJson() const override;

  struct Weights {
    double w_in = 1, w_rec = 1, b = 1;
    bool converged = false;  // the stop rule has fired
    int calm_ticks = 0;      // consecutive ticks with |e_bar| < stop_error
    double e_bar = 0;        // low-passed reflex error
  };
  const Weights& weights(int slot) const { return slots_[slot]; }
  const AdaptiveNeuronParams& params() const { return params_; }
  // restores a slot (from a saved file).
  void SetWeights(int slot, const Weights& w) { slots_[slot] = w; }

 private:
  double Forward(double efference);

  AdaptiveNeuronParams params_;
  std::array<Weights, kNumGaitSlots> slots_;
  int slot_ = 0;
  double o_ = 0;       // o(t), neuron output
  double o_prev_ = 0;  // o(t-1)
  double f_ = -1;      // low-passed foot signal
};

}  // namespace sarnwalk::forward_model
