// Realtime factor of the simulation core: simulated walking (a sine tripod generated here),
// reported as simulated seconds per wall second ("rtf").
//   BM_Walk60s       60 s on a flat plane, at 8, 4 and 16 substeps.
//   BM_Options/C     15 s on course C (rough, obstacle, stairs; seed 1, the course's defaults),
//                    four arms timed side by side in one run, alternating, the fastest of
//                    `kRepeats` kept:
//                      defaults    MuJoCo's defaults: constraint islands on
//                                  (models/amos2.xml without its <flag island="disable"/>) and
//                                  the collision midphase on, every sensor cast;
//                      no_islands  the model (islands off), the midphase on, every sensor cast;
//                      model       the model as it is: islands off, the midphase by
//                                  sim::MidphasePaysOff (off on the rough course), every sensor;
//                      bare        the model as it is without the leg IR rays, as in an
//                                  experiment's trials (sim::SensorOptions).
//                    Counters: rtf_* per arm; islands_off = no_islands / defaults, midphase_rule =
//                    model / no_islands and bare / defaults as ratios of the rtf. The run is an
//                    error unless the four end in the same state, bit for bit (qpos, qvel): no
//                    option may change the physics.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/course.h"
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

constexpr char kIslandOff[] = "<flag island=\"disable\"/>";

// the robot model text with MuJoCo's constraint islands on (its island flag removed).
std::string WithIslands(std::string robot) {
  const auto at = robot.find(kIslandOff);
  if (at != std::string::npos) robot.erase(at, std::strlen(kIslandOff));
  return robot;
}

constexpr double kWalk = 15.0;  // s simulated per arm and repeat

struct ArmRun {
  double seconds = 0.0;       // wall time of the stepping loop
  std::vector<double> state;  // qpos and qvel at the end
};

// `midphase_on`: the collision midphase on; false: as Simulation chose it (MidphasePaysOff).
ArmRun Walk(const std::string& robot, const CourseWorld& world, const SensorOptions& sensors,
            bool midphase_on = false) {
  using Clock = std::chrono::steady_clock;
  Simulation sim(robot, world, SimParams{}, sensors);
  if (midphase_on) {
    sim.SetMidphase(true);
    sim.Reset();
  }
  const int ticks = static_cast<int>(std::lround(kWalk / sim.params().control_period));
  const auto start = Clock::now();
  for (int t = 0; t < ticks; ++t) sim.Step(Tripod(sim.time()));
  ArmRun run;
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  run.state.assign(d->qpos, d->qpos + m->nq);
  run.state.insert(run.state.end(), d->qvel, d->qvel + m->nv);
  if (sim.status() != SimStatus::kOk) run.state.clear();
  return run;
}

void BM_Options(benchmark::State& state, const char* course) {
  constexpr int kRepeats = 7;
  constexpr int kArms = 4;  // defaults, no_islands, model, bare
  const std::string robot = io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  if (robot.find(kIslandOff) == std::string::npos) {
    state.SkipWithError("models/amos2.xml has no island flag to compare against");
    return;
  }
  const std::string islands = WithIslands(robot);
  const CourseWorld world = MakeCourse(course)->Build(1);
  double best[kArms] = {1e300, 1e300, 1e300, 1e300};
  for (auto _ : state) {
    for (int r = 0; r < kRepeats; ++r) {
      const ArmRun runs[kArms] = {Walk(islands, world, {}, true), Walk(robot, world, {}, true),
                                  Walk(robot, world, {}), Walk(robot, world, {.leg_ir = false})};
      for (const ArmRun& run : runs) {
        if (run.state.empty() || run.state != runs[0].state) {
          state.SkipWithError("the arms do not end in the same state, bit for bit");
          return;
        }
      }
      for (int a = 0; a < kArms; ++a) best[a] = std::min(best[a], runs[a].seconds);
    }
  }
  state.counters["rtf_defaults"] = kWalk / best[0];
  state.counters["rtf_no_islands"] = kWalk / best[1];
  state.counters["rtf_model"] = kWalk / best[2];
  state.counters["rtf_bare"] = kWalk / best[3];
  state.counters["islands_off"] = best[0] / best[1];
  state.counters["midphase_rule"] = best[1] / best[2];
  state.counters["bare/defaults"] = best[0] / best[3];
}
BENCHMARK_CAPTURE(BM_Options, rough, "rough")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Options, obstacle, "obstacle")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Options, stairs, "stairs")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace sarnwalk::sim

BENCHMARK_MAIN();
