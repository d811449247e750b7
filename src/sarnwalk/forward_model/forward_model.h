#pragma once
// Forward models of a leg (Dasgupta et al. 2015 section 3; Manoonpong et al. 2013): each maps the
// efference copy of its leg's CTr premotor signal m_C (neural/locomotion_network.h, [-1, 1]) to the
// foot contact it expects. The controller compares that expectation with the real foot contact
// (paper eq. 7: Delta = RF - FC) and adapts the leg.
//
// Conventions shared by every model:
//   - prediction and actual contact in [0, 1], 1 = ground contact (SensorFrame::foot_contact);
//   - one learned mapping per gait slot (paper: readouts z1 wave, z2 tetrapod, z3 caterpillar);
//     SelectGait() chooses the slot that predicts and, while training, learns;
//   - StoreGait() at the end of a training block keeps what was learned for the current slot
//     ("at the end of each gait, all weights are stored", paper section 4.1);
//   - nothing allocates in Predict() or Train().
//
// Models are made, and read from files, by name from one list (registry.h): the reservoir forward
// model (sarn_forward_model.h) and the baseline (adaptive_neuron.h). Each saves what it learned as
// JSON (ToJson; the file around it is model_file.h).
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/amos2.h"

namespace sarnwalk::forward_model {

inline constexpr int kNumGaitSlots = 3;
// the gait of each slot (the paper's readouts z1, z2, z3): what a slot is trained on and the gait
// that selects it.
inline constexpr std::array<std::string_view, kNumGaitSlots> kGaitSlotNames = {"wave", "tetrapod",
                                                                               "caterpillar"};

class ForwardModel {
 public:
  virtual ~ForwardModel() = default;

  virtual std::string_view name() const = 0;
  // an independent copy (learned weights and dynamic state), e.g. one per parallel trial.
  virtual std::unique_ptr<ForwardModel> Clone() const = 0;
  // unsupervised preparation on a recorded efference copy (T steps) before supervised training;
  // a model without such a stage ignores it.
  virtual void Prepare(const Eigen::VectorXd& efference_series) = 0;
  // selects the gait slot in [0, kNumGaitSlots).
  virtual void SelectGait(int slot) = 0;
  virtual int gait() const = 0;
  // one tick without learning: the expected contact, [0, 1] (may overshoot slightly).
  virtual double Predict(double efference) = 0;
  // one tick with learning toward `actual_contact`; returns the prediction before the update.
  virtual double Train(double efference, double actual_contact) = 0;
  // keeps what was learned for the current slot; Predict uses the stored mapping from then on.
  virtual void StoreGait() = 0;
  // clears the dynamic state (before a trial); keeps what was learned.
  virtual void ResetState() = 0;
  // the norm of the learned weights of a slot (for convergence plots).
  virtual double WeightNorm(int slot) const = 0;
  // a numerical failure (diverged learning); "" when fine.
  virtual std::string failure() const = 0;
  // what the model has learned (and the parameters it predicts with), exactly, as JSON; its
  // registry entry (registry.h) reads it back.
  virtual nlohmann::json ToJson() const = 0;
};

// the forward models of the six legs, in the order R0, R1, R2, L0, L1, L2.
using LegModels = std::array<std::unique_ptr<ForwardModel>, kNumLegs>;

}  // namespace sarnwalk::forward_model
