#pragma once
// The reservoir forward model of a leg (Dasgupta et al. 2015 section 3, Fig. 2b): a SARN with one
// input (the CTr efference copy m_C), N = 30 neurons and three linear readouts z1..z3, one per gait
// (reservoir/sarn.h, eq. 1-6).
//
//   Prepare(): intrinsic plasticity and time-constant adaptation on the recorded efference copy
//              (20 epochs of 1000-step windows, reservoir/pretraining.h), then a, b, tau frozen;
//   Train():   one reservoir step and one RLS update of all readouts; the readout of the selected
//              gait learns the foot contact, the others learn 0 ("at any given point in time only
//              one of the readout neurons is active", section 4.1);
//   StoreGait(): the selected readout's weights are stored; Predict() for that gait uses them.
//
// Saved as JSON (ToJson): {"sarn": the SARN (reservoir/serialize.h), "stored": one entry per gait
// slot, the stored readout weights (N numbers) or null while that gait is not stored}.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "sarnwalk/common/params.h"
#include "sarnwalk/forward_model/forward_model.h"
#include "sarnwalk/reservoir/pretraining.h"
#include "sarnwalk/reservoir/sarn.h"

namespace sarnwalk::forward_model {

// Defaults of the forward model where the paper's text does not work as written (measured on the
// lagged-contact task of tests/forward_model, mean MSE over 3 seeds x 3 gaits):
//   - RLS forgetting 0.999 instead of the paper's 1: with lambda = 1 the readout of a later gait is
//     the least-squares fit over all earlier gaits too (where its target was 0); MSE 0.18 vs 0.006;
//   - input scaling 2 (W^in ~ U[-2, 2]) instead of U[-0.1, 0.1], spectral radius of g W^rec scaled
//   to 0.95 instead of
//     the literal variance g^2 / sqrt(p_c N) (radius ~1.4 at N = 30): the weak input drives the
//     reservoir too little to carry the timing (MSE 0.21 with the literal values);
//   - tau_init 5 steps, tau_max 20: a stance is a long constant input (m_C = -1 for ~85 % of a
//     period), so predicting a contact change within it needs memory; on the simulated training
//     walk (experiment/training.h, IP + tau pre-training) the mean MSE over legs and gaits is 0.029
//     with tau_init 5 against 0.041 with 2 and 0.041 with 10; tau_max 20 gives the same (0.027) as
//     100 (0.029) and forgets a corrupted input faster (experiment/robustness.h).
inline reservoir::SarnParams DefaultForwardModelSarn() {
  reservoir::SarnParams p;
  p.reservoir.units = 30;
  p.reservoir.inputs = 1;
  p.reservoir.spectral_radius = 0.95;
  p.reservoir.input_scaling = 2.0;
  p.reservoir.tau_init = 5.0;
  p.reservoir.tau_min = 1.0;
  p.reservoir.tau_max = 20.0;
  p.rls.forgetting = 0.999;
  p.outputs = 3;
  return p;
}

struct SarnModelParams {
  reservoir::SarnParams sarn = DefaultForwardModelSarn();  // N = 30, K = 1, M = 3
  reservoir::PretrainParams pretrain;                      // 20 epochs x 1000 steps

  template <class V>
  void Visit(V& v) {
    v.Section("sarn", sarn);
    v.Section("pretrain", pretrain);
  }
};

class SarnForwardModel final : public ForwardModel {
 public:
  static constexpr std::string_view kName = "sarn";

  // draws the reservoir with `seed` (one per leg); throws UserError for bad params or M != 3.
  SarnForwardModel(const SarnModelParams& params, std::uint64_t seed);
  // from a loaded SARN and its stored gait weights (N x 3; a column of NaN = not stored).
  SarnForwardModel(const SarnModelParams& params, reservoir::Sarn sarn, Eigen::MatrixXd stored);
  // from ToJson()'s JSON; throws UserError naming `where` (file and place) and the problem.
  static std::unique_ptr<ForwardModel> FromJson(const nlohmann::json& j, const std::string& where);
  // a saved model from its SARN and stored gait weights (as the second constructor, the params
  // taken from the SARN); throws UserError "<where>: <problem>".
  static std::unique_ptr<ForwardModel> Loaded(reservoir::Sarn sarn, Eigen::MatrixXd stored,
                                              const std::string& where);

  std::string_view name() const override { return kName; }
  std::unique_ptr<ForwardModel> Clone() const override {
    return std::make_unique<SarnForwardModel>(*this);
  }
  void Prepare(const Eigen::VectorXd& efference_series) override;
  void SelectGait(int slot) override;
  int gait() const override { return slot_; }
  double Predict(double efference) override;
  double Train(double efference, double actual_contact) override;
  void StoreGait() override;
  void ResetState() override { sarn_.reservoir.Reset(); }
  double WeightNorm(int slot) const override;
  std::string failure() const override;
  nlohmann::json ToJson() const override;

  const reservoir::Sarn& sarn() const { return sarn_; }
  const Eigen::MatrixXd& stored_weights() const { return stored_; }  // (N x 3)
  const reservoir::PretrainReport& pretrain_report() const { return report_; }

 private:
  SarnModelParams params_;
  reservoir::Sarn sarn_;
  Eigen::MatrixXd stored_;  // stored readout weights per gait (N x 3), NaN = not stored
  Eigen::VectorXd target_;  // training target (3)
  reservoir::PretrainReport report_;
  int slot_ = 0;
};

}  // namespace sarnwalk::forward_model
