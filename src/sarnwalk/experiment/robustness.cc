#include "sarnwalk/experiment/robustness.h"

#include <algorithm>
#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"

namespace sarnwalk::experiment {

PerturbationResult RunPerturbation(const forward_model::ForwardModel& model, int slot,
                                   const std::vector<double>& u, const std::vector<double>& fc,
                                   const PerturbationParams& p) {
  const int n = static_cast<int>(u.size());
  if (p.kind != "noise" && p.kind != "missing") {
    throw UserError("perturbation kind must be noise or missing, got '" + p.kind + "'");
  }
  if (p.start < 0 || p.length < 1 || p.start + p.length > n || fc.size() != u.size()) {
    throw UserError("perturbation [" + std::to_string(p.start) + ", " +
                    std::to_string(p.start + p.length) + ") must lie within the " +
                    std::to_string(n) + " recorded ticks");
  }
  const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
  const double sd = p.noise_fraction * (*hi - *lo);
  Rng rng(p.seed);
  auto clean = model.Clone(), corrupted = model.Clone();
  clean->SelectGait(slot);
  corrupted->SelectGait(slot);
  clean->ResetState();
  corrupted->ResetState();
  PerturbationResult r;
  r.clean.resize(n);
  r.corrupted.resize(n);
  r.input.resize(n);
  for (int t = 0; t < n; ++t) {
    double x = u[t];
    if (t >= p.start && t < p.start + p.length) x = p.kind == "noise" ? x + rng.Normal(0.0, sd) : 0.0;
    r.input[t] = x;
    r.clean[t] = clean->Predict(u[t]);
    r.corrupted[t] = corrupted->Predict(x);
    r.mse_clean += (r.clean[t] - fc[t]) * (r.clean[t] - fc[t]) / n;
    r.mse_corrupted += (r.corrupted[t] - fc[t]) * (r.corrupted[t] - fc[t]) / n;
    r.max_deviation = std::max(r.max_deviation, std::fabs(r.corrupted[t] - r.clean[t]));
  }
  const int end = p.start + p.length;
  auto window_mse = [&](const std::vector<double>& pred, int from) {
    double sum = 0;
    for (int t = from; t < from + p.window; ++t) sum += (pred[t] - fc[t]) * (pred[t] - fc[t]);
    return sum / p.window;
  };
  for (int t = end; t + p.window <= n; ++t) {
    if (window_mse(r.corrupted, t) - window_mse(r.clean, t) <= p.tolerance) {
      r.recovery_ticks = t - end;
      break;
    }
  }
  return r;
}

}  // namespace sarnwalk::experiment
