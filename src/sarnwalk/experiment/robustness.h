#pragma once
// Robustness of a trained forward model to a corrupted efference copy (Dasgupta et al. 2015,
// Fig. 5 j-k): the model is run twice over the same recorded stretch of walking with one gait, once
// clean and once with the input corrupted over [start, start + length):
//
//   noise:   u(t) + N(0, (noise_fraction * range)^2), range = max - min of the clean input
//            (paper: 2 % Gaussian noise for 50 ticks, steps 300-350);
//   missing: u(t) = 0 (no signal) (paper: missing input for 40 ticks, steps 280-320).
//
// Recovery: ticks after the corruption ends until the prediction error is back at its undisturbed
// level, i.e. the first t >= end with  MSE_corrupted[t, t + window) - MSE_clean[t, t + window)
// <= tolerance  (errors against the recorded contact; window about one gait period).
#include <cstdint>
#include <string>
#include <vector>

#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::experiment {

struct PerturbationParams {
  std::string kind = "noise";     // noise or missing
  int start = 300;                // tick of the stretch where the corruption begins
  int length = 50;                // ticks of corruption
  double noise_fraction = 0.02;   // sd of the noise as a fraction of the input range
  double tolerance = 0.01;        // excess windowed MSE that counts as recovered
  int window = 60;                // ticks of the windowed MSE (about one tetrapod period)
  std::uint64_t seed = 1;         // noise seed
};

struct PerturbationResult {
  std::vector<double> clean, corrupted, input;  // predictions and the corrupted input per tick
  double mse_clean = 0;       // vs the contact, over the whole stretch
  double mse_corrupted = 0;
  double max_deviation = 0;   // largest |corrupted - clean| prediction
  int recovery_ticks = -1;    // after the corruption ends; -1 = did not recover in the stretch
};

// runs `model` (cloned twice, gait `slot`) over efference copies `u` with contacts `fc`.
PerturbationResult RunPerturbation(const forward_model::ForwardModel& model, int slot,
                                   const std::vector<double>& u, const std::vector<double>& fc,
                                   const PerturbationParams& params);

}  // namespace sarnwalk::experiment
