// Realtime factor of the simulation core: 60 s of simulated walking (a sine tripod generated here)
// on a flat plane, reported as simulated seconds per wall second ("rtf").
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::sim {
namespace {

CourseWorld FlatPlane() {
  CourseWorld w;
  w.worldbody_xml =
      R"(<geom name="floor" type="plane" size="50 50 0.1" priority="1" friction="1.5 0.005 0.0001"/>)";
  w.goal_x = 100.0;
  return w;
}

// a tripod {R0, R2, L1} / {R1, L0, L2}, 1.2 s period: TC swings, CTr lifts in the swing half.
MotorCommand Tripod(double t) {
  MotorCommand c = StandingCommand();
  constexpr double kPeriod = 1.2;  // s
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Leg l = static_cast<Leg>(leg);
    const bool group_a = (leg == kR0 || leg == kR2 || leg == kL1);
    const double phase = 2.0 * M_PI * t / kPeriod + (group_a ? 0.0 : M_PI);
    c[TcMotor(l)] = 0.3 * std::sin(phase);
    c[CtrMotor(l)] = 0.6 + 0.35 * std::max(0.0, std::cos(phase));
  }
  return c;
}

void BM_Walk60s(benchmark::State& state) {
  const std::string robot = io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  SimParams params;
  params.substeps = static_cast<int>(state.range(0));
  double simulated = 0.0, distance = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulation sim(robot, FlatPlane(), params);
    state.ResumeTiming();
    const int ticks = static_cast<int>(std::lround(60.0 / params.control_period));
    for (int t = 0; t < ticks; ++t) sim.Step(Tripod(sim.time()));
    if (sim.status() != SimStatus::kOk) state.SkipWithError(sim.status_reason().c_str());
    simulated += sim.time();
    distance = sim.sensors().body_position[0];
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["dist_m"] = distance;  // how far the tripod walked in 60 s
}
// rtf uses CPU time (the machine may be shared); wall time is printed too.
BENCHMARK(BM_Walk60s)->Arg(8)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sarnwalk::sim

BENCHMARK_MAIN();
