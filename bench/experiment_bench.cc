// Trial throughput: a 60 s `run flat` with the open-loop controller in the tetrapod gait.
// Counter realtime_factor = simulated s / wall s of the whole trial (compile, settle, 60 s walk).
// Target: >= 200x on one core.
#include <benchmark/benchmark.h>

#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/files.h"

namespace {

void BM_RunFlatOpenLoopTetrapod60s(benchmark::State& state) {
  const std::string robot =
      sarnwalk::io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  sarnwalk::experiment::TrialParams p;
  p.course = "flat";
  p.course_params = {"length=100"};
  p.gait = "tetrapod";
  p.duration = 60.0;
  double sim_time = 0, wall_time = 0, distance = 0;
  for (auto _ : state) {
    const auto r = sarnwalk::experiment::RunTrial(p, robot);
    sim_time += r.sim_time_s;
    wall_time += r.wall_time_s;
    distance = r.distance_m;
    benchmark::DoNotOptimize(r.distance_m);
  }
  state.counters["realtime_factor"] = wall_time > 0 ? sim_time / wall_time : 0;
  state.counters["distance_m"] = distance;
}
BENCHMARK(BM_RunFlatOpenLoopTetrapod60s)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
