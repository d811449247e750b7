// Physics cost of a closed-loop trial against bare MuJoCo, side by side in one run.
//
// For each course (flat, rough, obstacle, stairs; the course's default gait and backbone mode, the
// adaptive controller with the SARN forward models, seed 1) the benchmark
//   1. runs the closed-loop trial (RunTrial: locomotion network, six SARN forward models,
//      reflexes, backbone control, sensor mapping, state checks, trial metrics) and records,
//      through the on_tick hook, the model and state at the start, and the motor command and the
//      sensor frame of every tick;
//   2. replays those commands in a bare MuJoCo loop on copies of that model and state: per physics
//      step only mj_step1, the servo law (sim/servo.h) and mj_step2, nothing else;
//   3. checks that the bare loop ends in the same state, bit for bit (else the run is an error);
//   4. replays the recorded sensor frames through a new controller of the same configuration,
//      alone (no physics), and checks that it sends the recorded commands, bit for bit.
// Counters (wall-clock time; the machine may be shared, so read the ratio, measured in one run):
//   rtf_trial  simulated s / wall s of the whole trial (compile, settle, loop)
//   rtf_loop   simulated s / wall s of the closed loop alone (first to last tick)
//   rtf_bare   simulated s / wall s of the bare MuJoCo loop
//   overhead   rtf_bare / rtf_loop - 1: what the controller, reservoirs and bookkeeping add
//              (and the recording hook's copies of qpos and the frame: it errs on the high side).
//              A difference of two long times, so on a shared machine it drifts by points
//   controller_pct  100 x controller replay wall / bare loop wall: the controller's own cost
//              (network, six SARN forward models, reflexes, backbone) against the physics,
//              both timed directly, so it does not drift with the difference above
//   dist_m     how far the trial walked (a change of the physics shows here)
// Each arm is timed `repeats` times, alternating, and its fastest time kept.
// Targets: flat rtf_trial >= 150, stairs >= 120, overhead <= 3 %, controller_pct <= 3 %
// (docs/mujoco.md has the results).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "sarnwalk/control/controller.h"
#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/servo.h"

namespace sarnwalk {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDuration = 60.0;  // s simulated per trial
constexpr int kRepeats = 2;

const std::string& RobotXml() {
  static const std::string xml =
      io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  return xml;
}

std::shared_ptr<const forward_model::LegModels> SarnModels() {
  static const auto models = experiment::LoadOrTrainModels("sarn", "", RobotXml());
  return models;
}

// what the closed-loop trial leaves for the bare replay.
struct Recording {
  sim::UniqueMjModel model;  // the trial's model and state after its reset (servo damping included)
  sim::UniqueMjData data;
  std::vector<MotorCommand> commands;  // the clipped command of every tick
  std::vector<SensorFrame> frames;     // the controller's input of every tick (and one more)
  std::vector<mjtNum> final_qpos;
  Clock::time_point first, last;  // the first and the last on_tick
  int substeps = 0;
  std::array<int, kNumMotors> qpos{}, dof{}, actuator{};
  experiment::TrialResult result;
};

Recording RunClosedLoop(const experiment::ResolvedTrial& trial) {
  Recording rec;
  experiment::TrialHooks hooks;
  hooks.on_tick = [&rec](const sim::Simulation& sim, const control::Controller&) {
    rec.last = Clock::now();
    rec.frames.push_back(sim.sensors());  // the next controller step's input
    if (!rec.model) {
      rec.model.reset(mj_copyModel(nullptr, sim.model()));
      rec.data.reset(mj_copyData(nullptr, rec.model.get(), sim.data()));
      rec.substeps = sim.params().substeps;
      for (int i = 0; i < kNumMotors; ++i) {
        const int joint = sim.joint_id(static_cast<Motor>(i));
        rec.qpos[i] = sim.model()->jnt_qposadr[joint];
        rec.dof[i] = sim.model()->jnt_dofadr[joint];
        rec.actuator[i] = mj_name2id(sim.model(), mjOBJ_ACTUATOR, kMotorNames[i].data());
      }
      rec.first = Clock::now();  // the loop starts after these copies
    } else {
      rec.commands.push_back(sim.command());
    }
    rec.final_qpos.assign(sim.data()->qpos, sim.data()->qpos + sim.model()->nq);
  };
  rec.result = experiment::RunTrial(trial, RobotXml(), hooks);
  return rec;
}

// the bare loop on copies of the recorded start; returns its wall time (s) and the end state.
double RunBare(const Recording& rec, std::vector<mjtNum>* final_qpos) {
  sim::UniqueMjModel m(mj_copyModel(nullptr, rec.model.get()));
  sim::UniqueMjData d(mj_copyData(nullptr, m.get(), rec.data.get()));
  std::array<sim::JointSpec, kNumMotors> spec;
  for (int i = 0; i < kNumMotors; ++i) spec[i] = sim::SpecOf(static_cast<Motor>(i));
  const auto start = Clock::now();
  for (const MotorCommand& command : rec.commands) {
    for (int s = 0; s < rec.substeps; ++s) {
      mj_step1(m.get(), d.get());
      for (int i = 0; i < kNumMotors; ++i) {
        sim::ApplyServo(m.get(), d.get(), rec.qpos[i], rec.dof[i], rec.actuator[i], spec[i],
                        spec[i].ToAngle(command[i]));
      }
      mj_step2(m.get(), d.get());
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  final_qpos->assign(d->qpos, d->qpos + m->nq);
  return wall;
}

// the controller alone on the recorded sensor frames: returns its wall time (s); false in
// `*same` if a command differs from the recorded one (the simulation clips to [-1, 1]).
double RunControllerAlone(const experiment::ResolvedTrial& trial, const Recording& rec,
                          bool* same) {
  const auto controller = control::MakeController(trial.params.controller, trial.controller);
  *same = true;
  const auto start = Clock::now();
  for (size_t k = 0; k < rec.commands.size(); ++k) {
    const MotorCommand& command = controller->Step(rec.frames[k]);
    for (int i = 0; i < kNumMotors; ++i) {
      *same = *same && std::clamp(command[i], -1.0, 1.0) == rec.commands[k][i];
    }
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void BM_ClosedLoopVsBareMujoco(benchmark::State& state, const std::string& course) {
  experiment::TrialParams params = experiment::TrialDefaultsFor(course);
  params.controller = "adaptive";
  params.duration = kDuration;
  params.models = SarnModels();
  const experiment::ResolvedTrial trial = experiment::ResolveTrial(params);
  for (auto _ : state) {
    double trial_wall = 1e300, loop_wall = 1e300, bare_wall = 1e300, controller_wall = 1e300;
    double sim_time = 0.0, dist = 0.0;
    bool identical = true, same_commands = true;
    for (int r = 0; r < kRepeats; ++r) {
      const Recording rec = RunClosedLoop(trial);
      sim_time = rec.result.sim_time_s;
      dist = rec.result.distance_m;
      trial_wall = std::min(trial_wall, rec.result.wall_time_s);
      loop_wall = std::min(loop_wall, std::chrono::duration<double>(rec.last - rec.first).count());
      std::vector<mjtNum> bare_qpos;
      bare_wall = std::min(bare_wall, RunBare(rec, &bare_qpos));
      identical = identical && bare_qpos == rec.final_qpos;
      bool same = true;
      controller_wall = std::min(controller_wall, RunControllerAlone(trial, rec, &same));
      same_commands = same_commands && same;
    }
    if (!identical) {
      state.SkipWithError("the bare loop did not end in the closed loop's state");
      break;
    }
    if (!same_commands) {
      state.SkipWithError("the controller alone did not send the closed loop's commands");
      break;
    }
    state.counters["sim_s"] = sim_time;
    state.counters["dist_m"] = dist;
    state.counters["rtf_trial"] = sim_time / trial_wall;
    state.counters["rtf_loop"] = sim_time / loop_wall;
    state.counters["rtf_bare"] = sim_time / bare_wall;
    state.counters["overhead_pct"] = 100.0 * (loop_wall / bare_wall - 1.0);
    state.counters["controller_pct"] = 100.0 * controller_wall / bare_wall;
  }
}

const bool registered = [] {
  for (const char* course : {"flat", "rough", "obstacle", "stairs"}) {
    benchmark::RegisterBenchmark(("BM_ClosedLoopVsBareMujoco/" + std::string(course)).c_str(),
                                 BM_ClosedLoopVsBareMujoco, std::string(course))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
}  // namespace sarnwalk

BENCHMARK_MAIN();
