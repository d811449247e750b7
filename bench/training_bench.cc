// A full training run of the six SARN forward models (Dasgupta et al. 2015 section 4.1): the
// 22,500-tick walk in simulation, IP and tau pre-training (20 x 1000 ticks) and online RLS; wall
// seconds per run (the target: under 2 minutes on 2 cores). The walk and the learning are also
// reported as counters.
#include <benchmark/benchmark.h>

#include "sarnwalk/experiment/training.h"
#include "sarnwalk/io/files.h"

namespace {

void BM_FullTraining(benchmark::State& state) {
  const std::string robot =
      sarnwalk::io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  double walk = 0, learn = 0;
  for (auto _ : state) {
    const auto r = sarnwalk::experiment::TrainForwardModels(sarnwalk::experiment::TrainingParams{}, robot);
    if (r.status != "ok") state.SkipWithError(r.reason.c_str());
    walk = r.walk_wall_s;
    learn = r.train_wall_s;
  }
  state.counters["walk_s"] = walk;
  state.counters["learn_s"] = learn;
}
BENCHMARK(BM_FullTraining)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
