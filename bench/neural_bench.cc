// One full tick of the CPG-based locomotion network (CPG, PCPG, PSN, VRNs, premotor neurons, delay
// lines, motor mapping), ns per tick.
#include <benchmark/benchmark.h>

#include "sarnwalk/neural/locomotion_network.h"

namespace {

void BM_LocomotionNetworkStep(benchmark::State& state) {
  sarnwalk::neural::LocomotionParams p;
  p.mi = 0.06;
  sarnwalk::neural::LocomotionNetwork net(p);
  for (auto _ : state) {
    const auto& cmd = net.Step();
    benchmark::DoNotOptimize(cmd.data());
  }
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LocomotionNetworkStep);

}  // namespace

BENCHMARK_MAIN();
