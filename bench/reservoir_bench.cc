// Google Benchmark of the SARN online path: one reservoir step (eq. 1-2) plus one 3-output RLS
// update (eq. 4-7), at N = 30 (the forward model) and N = 100; plus the pieces alone.
#include <cmath>

#include <benchmark/benchmark.h>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/rls.h"
#include "sarnwalk/reservoir/sarn.h"

namespace {

using sarnwalk::Rng;
using namespace sarnwalk::reservoir;

SarnParams Params(int units) {
  SarnParams p;
  p.reservoir.units = units;
  p.rls.forgetting = 0.99;  // as the AMOSII controller; bounded-trace guard active
  return p;
}

// reservoir step + 3-output RLS update (Sarn::Train), the forward model's online path.
void BM_StepAndRls3(benchmark::State& state) {
  Sarn sarn(Params(static_cast<int>(state.range(0))));
  Rng rng(1);
  Eigen::Vector3d d;
  long t = 0;
  for (auto _ : state) {
    const double u = std::sin(0.05 * static_cast<double>(t++));
    d << u, 0.5 * u, -u;
    benchmark::DoNotOptimize(sarn.Train(u, d).data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepAndRls3)->Arg(30)->Arg(100)->Unit(benchmark::kNanosecond);

void BM_ReservoirStep(benchmark::State& state) {
  ReservoirParams p;
  p.units = static_cast<int>(state.range(0));
  Reservoir res(p);
  long t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(res.Step(std::sin(0.05 * static_cast<double>(t++))).data());
  }
}
BENCHMARK(BM_ReservoirStep)->Arg(30)->Arg(100)->Unit(benchmark::kNanosecond);

void BM_Rls3Update(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  RlsParams p;
  p.forgetting = 0.99;
  RlsReadout rls(n, 3, p);
  Rng rng(2);
  Eigen::MatrixXd r(n, 64);
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < n; ++i) r(i, j) = rng.Uniform(-1.0, 1.0);
  }
  Eigen::Vector3d d(0.1, 0.2, 0.3);
  long t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rls.Update(r.col(t++ & 63), d).data());
  }
}
BENCHMARK(BM_Rls3Update)->Arg(30)->Arg(100)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
