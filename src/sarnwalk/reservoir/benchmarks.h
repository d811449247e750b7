#pragma once
// Standard reservoir benchmarks for the SARN reservoir, with the protocols of the literature
// (docs/model.md; the measured results are in README.md).
//
//  * "narma10" (Atiya & Parlos 2000): u(t) ~ U[0, 0.5] i.i.d.,
//      y(t+1) = 0.3 y(t) + 0.05 y(t) sum_{i=0}^{9} y(t-i) + 1.5 u(t-9) u(t) + 0.1,
//    the reservoir sees u(t) and predicts y(t+1). Protocol: washout 200, train 2000, test 2000.
//  * "mackey-glass": dx/dt = 0.2 x(t-17) / (1 + x(t-17)^10) - 0.1 x(t), integrated with our own
//    RK4 (h = 0.1, delayed values linearly interpolated), sampled every 1 time unit after 1000
//    units of transient; input x(t) - 1, target x(t + mg_horizon) - 1.
//  * "memory-capacity" (Jaeger 2001): u(t) ~ U[-0.8, 0.8] i.i.d.; one linear output per delay
//    k = 1..K (K = 2N unless mc_max_delay > 0) trained on u(t-k);
//      MC = sum_k rho^2(y_k, u(t-k)) on the test set, which is <= N in theory.
//
// Readout features are [r(t+1); 1] (the rates plus a constant for a bias). NRMSE = RMSE / std of
// the target on the test set (not ReservoirPy's max-min default), averaged over outputs.
//
// Benchmark defaults (BenchmarkReservoirDefaults) differ from the forward-model defaults of
// ReservoirParams: spectral-radius scaling of g W^rec instead of the paper's variance rule, and
// tau = dt (leak 1). They were chosen by a small grid on NARMA-10 (10 seeds; spectral radius
// {0.8, 0.9, 0.95, 1.0, 1.1}, input scaling {0.05, 0.1, 0.2, 0.5}, bias {0, 0.1, 0.2, 0.5}):
//   spectral_radius 0.9, input_scaling 0.2 (W^in ~ U[-0.2, 0.2]), bias_scale 0.2, p_c 0.2,
//   tau = dt = 1 (tau may adapt within [1, 20]), ridge regularization = RLS delta_c = 1e-6 (so the
//   two readouts solve the same problem), lambda = 1.
// The benchmark IP target is Gaussian N(0, 0.1^2) (Schrauwen et al. 2008, the ReservoirPy example),
// not the exponential target of the forward model: the exponential (max-entropy) target drives
// tanh units toward saturation and raises NARMA-10 NRMSE (about 0.87 at N = 30).
//
// us_per_step: wall time per step of the online path, i.e. reservoir Step + building the feature
// vector + RLS Update of all outputs, measured with std::chrono over the training phase (for
// --readout ridge a separate RLS pass over the same data is timed).
//
// "adapt": none | ip | ip+tau runs pretraining.h on the washout + train inputs before training.
// Series seed = reservoir seed + 4096, so --seed changes both weights and data.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/pretraining.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/rls.h"

namespace sarnwalk::reservoir {

// reservoir hyperparameters used by the benchmarks (not the paper's forward-model defaults).
ReservoirParams BenchmarkReservoirDefaults();
// RLS parameters used by the benchmarks (delta 1e-6, lambda 1).
RlsParams BenchmarkRlsDefaults();
// pre-training parameters used by the benchmarks.
PretrainParams BenchmarkPretrainDefaults();

struct BenchmarkParams {
  std::string task = "narma10";  // narma10 | mackey-glass | memory-capacity
  std::string readout = "rls";   // rls | ridge
  std::string adapt = "none";    // none | ip | ip+tau
  int washout = 200;             // steps
  int train = 2000;              // steps
  int test = 2000;               // steps
  double ridge = 1e-6;           // ridge regularization
  int mc_max_delay = 0;          // K of memory capacity, 0 = 2N
  int mg_horizon = 1;            // Mackey-Glass prediction horizon, samples
  ReservoirParams reservoir = BenchmarkReservoirDefaults();
  RlsParams rls = BenchmarkRlsDefaults();
  PretrainParams pretrain = BenchmarkPretrainDefaults();

  template <class V>
  void Visit(V& v) {
    v("task", task,
      {.unit = "",
       .doc = "benchmark task",
       .choices = {"narma10", "mackey-glass", "memory-capacity"}});
    v("readout", readout, {.unit = "", .doc = "readout training", .choices = {"rls", "ridge"}});
    v("adapt", adapt,
      {.unit = "", .doc = "unsupervised pre-training", .choices = {"none", "ip", "ip+tau"}});
    v("washout", washout, {.unit = "steps", .lo = 0, .hi = 100000000, .doc = "washout steps"});
    v("train", train, {.unit = "steps", .lo = 1, .hi = 100000000, .doc = "training steps"});
    v("test", test, {.unit = "steps", .lo = 2, .hi = 100000000, .doc = "test steps"});
    v("ridge", ridge, {.unit = "", .lo = 0.0, .hi = 1e12, .doc = "ridge regularization"});
    v("mc_max_delay", mc_max_delay,
      {.unit = "", .lo = 0, .hi = 100000, .doc = "memory-capacity delays (0 = 2N)"});
    v("mg_horizon", mg_horizon,
      {.unit = "", .lo = 1, .hi = 100000, .doc = "Mackey-Glass horizon, samples"});
    v.Section("reservoir", reservoir);
    v.Section("rls", rls);
    v.Section("pretrain", pretrain);
  }
};

struct BenchmarkResult {
  std::string task;
  int units = 0;
  std::uint64_t seed = 0;
  std::string readout, adapt;
  bool has_nrmse = false;
  double nrmse = 0;  // RMSE / std(target), test set
  bool has_memory_capacity = false;
  double memory_capacity = 0;  // sum_k rho_k^2
  double us_per_step = 0;      // online path, microseconds per step
  double spectral_radius = 0;  // of g W^rec
  PretrainReport pretrain;     // zeros when adapt = none
  std::string status = "ok";   // "ok" or "diverged" (RLS)
  std::string reason;          // why, when not ok
};

// the input and target series of a benchmark task (washout + train + test steps).
struct BenchmarkData {
  Eigen::VectorXd u;  // input per step (T)
  Eigen::MatrixXd y;  // target for the state after step t (T x M)
};
// the series of params.task drawn from `data_seed` (RunBenchmark uses BenchmarkDataSeed);
// throws UserError for a memory-capacity washout shorter than its largest delay.
BenchmarkData MakeBenchmarkData(const BenchmarkParams& params, std::uint64_t data_seed);
// the data seed of a benchmark: the reservoir's seed + 4096.
inline std::uint64_t BenchmarkDataSeed(const BenchmarkParams& params) {
  return params.reservoir.seed + 4096;
}

// the result as `reservoir-bench --format json` writes it: task, units, seed, nrmse or
// memory_capacity (when finite), us_per_step, readout, adapt, status, reason (when not ok).
nlohmann::json BenchmarkJson(const BenchmarkResult& result);

// runs one benchmark; throws UserError for bad params.
BenchmarkResult RunBenchmark(const BenchmarkParams& params);

// the NARMA-10 series for inputs u (T): y (T + 1) with y(0..9) = 0; returns false if it diverged.
bool Narma10(const Eigen::VectorXd& u, Eigen::VectorXd& y);
// the Mackey-Glass series (tau 17), `samples` values at unit spacing after the transient, from an
// initial history x0 (constant).
Eigen::VectorXd MackeyGlass(int samples, double x0 = 1.2);

}  // namespace sarnwalk::reservoir
