#include "sarnwalk/forward_model/sarn_forward_model.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_read.h"
#include "sarnwalk/reservoir/serialize.h"

namespace sarnwalk::forward_model {
namespace {

reservoir::SarnParams Seeded(reservoir::SarnParams p, std::uint64_t seed) {
  p.reservoir.seed = seed;
  return p;
}

// one input (the efference copy) and one output per gait slot.
void CheckSarnShape(const reservoir::SarnParams& p) {
  if (p.outputs != kNumGaitSlots || p.reservoir.inputs != 1) {
    throw UserError("the SARN forward model needs 1 input and " + std::to_string(kNumGaitSlots) +
                    " outputs, got " + std::to_string(p.reservoir.inputs) + " and " +
                    std::to_string(p.outputs));
  }
}

}  // namespace

SarnForwardModel::SarnForwardModel(const SarnModelParams& params, std::uint64_t seed)
    : params_(params), sarn_(Seeded(params.sarn, seed)) {
  CheckSarnShape(params_.sarn);
  stored_ = Eigen::MatrixXd::Constant(sarn_.reservoir.units(), kNumGaitSlots,
                                      std::numeric_limits<double>::quiet_NaN());
  target_ = Eigen::VectorXd::Zero(kNumGaitSlots);
}

SarnForwardModel::SarnForwardModel(const SarnModelParams& params, reservoir::Sarn sarn,
                                   Eigen::MatrixXd stored)
    : params_(params), sarn_(std::move(sarn)), stored_(std::move(stored)) {
  CheckSarnShape(sarn_.params);
  if (stored_.rows() != sarn_.reservoir.units() || stored_.cols() != kNumGaitSlots) {
    throw UserError("stored gait weights must be " + std::to_string(sarn_.reservoir.units()) +
                    " x " + std::to_string(kNumGaitSlots));
  }
  target_ = Eigen::VectorXd::Zero(kNumGaitSlots);
}

void SarnForwardModel::Prepare(const Eigen::VectorXd& efference_series) {
  if (!params_.pretrain.ip && !params_.pretrain.timescale) return;
  report_ = reservoir::Pretrain(params_.pretrain, efference_series, sarn_.reservoir);
}

void SarnForwardModel::SelectGait(int slot) {
  assert(slot >= 0 && slot < kNumGaitSlots);
  slot_ = slot;
}

double SarnForwardModel::Predict(double efference) {
  const Eigen::VectorXd& r = sarn_.reservoir.Step(efference);
  if (!std::isnan(stored_(0, slot_))) return stored_.col(slot_).dot(r);
  return sarn_.readout.weights().col(slot_).dot(r);
}

double SarnForwardModel::Train(double efference, double actual_contact) {
  target_.setZero();
  target_[slot_] = actual_contact;
  const Eigen::VectorXd& e = sarn_.Train(efference, target_);
  return e[slot_] + actual_contact;  // a-priori prediction
}

void SarnForwardModel::StoreGait() { stored_.col(slot_) = sarn_.readout.weights().col(slot_); }

double SarnForwardModel::WeightNorm(int slot) const {
  return sarn_.readout.weights().col(slot).norm();
}

std::string SarnForwardModel::failure() const {
  return sarn_.readout.diverged() ? std::string("RLS diverged: ") + sarn_.readout.reason() : "";
}

nlohmann::json SarnForwardModel::ToJson() const {
  nlohmann::json stored = nlohmann::json::array();
  for (int g = 0; g < kNumGaitSlots; ++g) {
    stored.push_back(std::isnan(stored_(0, g)) ? nlohmann::json(nullptr)
                                               : reservoir::VectorToJson(stored_.col(g)));
  }
  return {{"sarn", reservoir::SarnToJson(sarn_)}, {"stored", std::move(stored)}};
}

std::unique_ptr<ForwardModel> SarnForwardModel::FromJson(const nlohmann::json& j,
                                                         const std::string& where) {
  ExpectKeys(j, {"sarn", "stored"}, where);
  reservoir::Sarn sarn = reservoir::SarnFromJson(j["sarn"], where + ".sarn");
  const nlohmann::json& slots = j["stored"];
  if (!slots.is_array() || slots.size() != kNumGaitSlots) {
    throw UserError(where + ".stored: expected " + std::to_string(kNumGaitSlots) +
                    " gait slots (each null or N numbers), got " + DescribeJson(slots));
  }
  const int n = sarn.reservoir.units();
  Eigen::MatrixXd stored(n, kNumGaitSlots);
  for (int g = 0; g < kNumGaitSlots; ++g) {
    const std::string at = where + ".stored[" + std::to_string(g) + "]";
    stored.col(g) = slots[g].is_null() ? Eigen::VectorXd::Constant(n, std::nan(""))
                                       : reservoir::VectorFromJson(slots[g], n, at);
  }
  return Loaded(std::move(sarn), std::move(stored), where);
}

std::unique_ptr<ForwardModel> SarnForwardModel::Loaded(reservoir::Sarn sarn, Eigen::MatrixXd stored,
                                                       const std::string& where) {
  SarnModelParams params;
  params.sarn = sarn.params;
  try {
    return std::make_unique<SarnForwardModel>(params, std::move(sarn), std::move(stored));
  } catch (const UserError& e) {
    throw UserError(where + ": " + e.what());
  }
}

}  // namespace sarnwalk::forward_model
