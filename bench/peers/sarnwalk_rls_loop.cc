// sarnwalk's side of the ReservoirPy comparison (bench/peers/README.md): one SARN (reservoir of
// N units, 1 input, eq. 1-2) trained online by a 3-output RLS readout (eq. 3-7) step by step for
// `steps` steps, the same task as reservoirpy_rls.py: u(t) = sin(0.05 t), targets (u, 0.5 u, -u),
// leak 0.1 (tau = 10), connectivity 0.2, input scaling 0.1, P(0) = I / 1e-4, no forgetting (as
// the peer script, whose RLS overflows with forgetting 0.99).
// Prints one JSON line; the best of `repeats` runs (each from a fresh model) is reported.
//
//   sarnwalk_rls_loop [units = 30] [steps = 22500] [repeats = 5] [baseline]
// ("baseline" pins the SSE2 kernels; otherwise the widest the CPU has, with the same results).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <Eigen/Dense>

#include "sarnwalk/reservoir/kernels.h"
#include "sarnwalk/reservoir/sarn.h"

int main(int argc, char** argv) {
  using namespace sarnwalk::reservoir;
  const int units = argc > 1 ? std::atoi(argv[1]) : 30;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 22500;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  if (units < 1 || steps < 1000 || repeats < 1) {
    std::fprintf(stderr, "usage: sarnwalk_rls_loop [units >= 1] [steps >= 1000] [repeats >= 1]\n");
    return 2;
  }
  if (argc > 4 && std::strcmp(argv[4], "baseline") == 0) {
    kernels::ForceSimd(kernels::SimdLevel::kBaseline);
  }
  SarnParams params;
  params.reservoir.units = units;
  params.reservoir.spectral_radius = 0.95;
  params.rls.delta = 1e-4;
  params.rls.forgetting = 1.0;
  double best = 1e300, mse = 0.0;
  for (int rep = 0; rep < repeats; ++rep) {
    Sarn sarn(params);
    Eigen::Vector3d d;
    double sq = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < steps; ++t) {
      const double u = std::sin(0.05 * t);
      d << u, 0.5 * u, -u;
      const Eigen::VectorXd& e = sarn.Train(u, d);
      if (t >= steps - 1000) sq += e.squaredNorm() / 3.0;
    }
    const std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
    best = std::min(best, s.count());
    mse = sq / 1000.0;
  }
  std::printf(
      "{\"impl\": \"sarnwalk (%s kernels)\", \"units\": %d, \"steps\": %d, "
      "\"seconds\": %.9g, \"ns_per_step\": %.6g, \"mse_last_1000\": %.6g}\n",
      kernels::SimdName(kernels::ActiveSimd()), units, steps, best, 1e9 * best / steps, mse);
  return 0;
}
