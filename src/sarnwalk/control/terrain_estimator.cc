#include "sarnwalk/control/terrain_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sarnwalk::control {
namespace {

double Decay(double tau, double dt) { return std::exp(-dt / tau); }

}  // namespace

TerrainEstimator::TerrainEstimator(const TerrainParams& p, double dt)
    : p_(p),
      a_range_(Decay(p.range_tau, dt)),
      a_error_(Decay(p.error_tau, dt)),
      a_loss_(Decay(p.loss_tau, dt)),
      confirm_ticks_(p.confirm / dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("TerrainEstimator: dt must be > 0");
  hold_ticks_[static_cast<int>(Terrain::kStep)] = p.hold_step / dt;
  hold_ticks_[static_cast<int>(Terrain::kGap)] = p.hold_gap / dt;
  hold_ticks_[static_cast<int>(Terrain::kRough)] = p.hold_rough / dt;
  Reset();
}

void TerrainEstimator::Reset() {
  range_ = error_ = loss_ = 0;
  run_.fill(0);
  since_.fill(-1);  // never counted
  counted_.fill(false);
  state_ = Terrain::kFlat;
}

Terrain TerrainEstimator::Step(const ReflexInput& in) {
  double abs_error = 0;
  for (int i = 0; i < kNumLegs; ++i) abs_error += std::fabs(in.rf[i] - in.fc[i]);
  double front = 0, others = 0;
  for (Leg leg : {kR0, kL0}) front += std::max(in.rf[leg] - in.fc[leg], 0.0);
  for (Leg leg : {kR1, kL1, kR2, kL2}) others += std::fabs(in.rf[leg] - in.fc[leg]);
  range_ = std::max(std::max(in.front_range[0], in.front_range[1]), a_range_ * range_);
  error_ = a_error_ * error_ + (1.0 - a_error_) * abs_error / static_cast<double>(kNumLegs);
  loss_ = a_loss_ * loss_ + (1.0 - a_loss_) * (front / 2.0 - others / 4.0);

  std::array<bool, kKinds> evident{};
  evident[static_cast<int>(Terrain::kStep)] = range_ >= p_.step_on || in.pitch >= p_.climb_pitch;
  evident[static_cast<int>(Terrain::kGap)] = loss_ >= p_.gap_on;
  evident[static_cast<int>(Terrain::kRough)] = error_ >= p_.rough_on;
  state_ = Terrain::kFlat;
  for (int k = kKinds - 1; k >= 1; --k) {  // the last assigned is the first in priority
    run_[k] = evident[k] ? run_[k] + 1 : 0;
    counted_[k] = evident[k] && static_cast<double>(run_[k]) >= confirm_ticks_;
    if (counted_[k]) {
      since_[k] = 0;
    } else if (since_[k] >= 0) {
      ++since_[k];
    }
    if (since_[k] >= 0 && static_cast<double>(since_[k]) <= hold_ticks_[k]) {
      state_ = static_cast<Terrain>(k);
    }
  }
  return state_;
}

}  // namespace sarnwalk::control
