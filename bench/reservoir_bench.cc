// Google Benchmark of the SARN online path: one reservoir step (eq. 1-2) plus one 3-output RLS
// update (eq. 4-7), at N = 30 (the forward model) and N = 100; plus the pieces alone. The second
// argument picks the kernels (kernels.h): 0 = baseline (SSE2, any x86-64), 1 = AVX2 (the default
// on a CPU that has it; the same results bit for bit). The label names the level actually used.
#include <cmath>

#include <benchmark/benchmark.h>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/kernels.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/rls.h"
#include "sarnwalk/reservoir/sarn.h"

namespace {

using sarnwalk::Rng;
using namespace sarnwalk::reservoir;

// pins the kernels of state.range(1) for one benchmark and labels it.
class PinSimd {
 public:
  explicit PinSimd(benchmark::State& state) : previous_(kernels::ActiveSimd()) {
    const auto level =
        state.range(1) == 0 ? kernels::SimdLevel::kBaseline : kernels::SimdLevel::kAvx2;
    state.SetLabel(kernels::SimdName(kernels::ForceSimd(level)));
  }
  ~PinSimd() { kernels::ForceSimd(previous_); }

 private:
  kernels::SimdLevel previous_;
};

void Sizes(benchmark::internal::Benchmark* b) {
  for (int simd : {0, 1}) {
    for (int units : {30, 100}) b->Args({units, simd});
  }
}

SarnParams Params(int units) {
  SarnParams p;
  p.reservoir.units = units;
  p.rls.forgetting = 0.99;  // as the AMOSII controller; bounded-trace guard active
  return p;
}

// reservoir step + 3-output RLS update (Sarn::Train), the forward model's online path.
void BM_StepAndRls3(benchmark::State& state) {
  PinSimd pin(state);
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
BENCHMARK(BM_StepAndRls3)->Apply(Sizes)->Unit(benchmark::kNanosecond);

void BM_ReservoirStep(benchmark::State& state) {
  PinSimd pin(state);
  ReservoirParams p;
  p.units = static_cast<int>(state.range(0));
  Reservoir res(p);
  long t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(res.Step(std::sin(0.05 * static_cast<double>(t++))).data());
  }
}
BENCHMARK(BM_ReservoirStep)->Apply(Sizes)->Unit(benchmark::kNanosecond);

void BM_Rls3Update(benchmark::State& state) {
  PinSimd pin(state);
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
BENCHMARK(BM_Rls3Update)->Apply(Sizes)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
