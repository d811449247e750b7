#pragma once
// Training of the six forward models (Dasgupta et al. 2015 section 4.1, Figs. 4-5):
//
//   1. walk: the robot walks on flat ground with the open-loop CPG network, switching the gait
//   every
//      `gait_block` ticks (wave -> tetrapod -> caterpillar), `cycles` times (paper: 2500 ticks,
//      3 cycles = 22,500 ticks); each tick records every leg's CTr efference copy m_C(t) and the
//      foot contact FC(t) measured after that tick's motion;
//   2. pre-train: each leg's model prepares on its recorded efference copy (SARN: intrinsic
//      plasticity and time-constant adaptation, 20 epochs of 1000-tick windows), then freezes it;
//   3. learn online: the same walking protocol again, tick by tick, each model learning FC from m_C
//      for the current gait and storing that gait's weights at the end of its block. The walk is
//      open loop, so its sensor stream does not depend on the models; the recorded walk of step 1
//      is replayed tick by tick instead of simulating it a second time (the data are identical).
//
// Result: the trained models, a per-tick table (efference copy, contact, prediction, error and
// readout-weight norm of every leg) and per leg and gait the prediction MSE over the last
// `eval_ticks` ticks of that gait's last block and the relative change of the weight norm over
// them.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::experiment {

// the longest training walk: 1,000,000 ticks (44 x the paper's 22,500; about 10 hours of walking),
// whose per-tick series takes a few hundred MB
inline constexpr long long kMaxTrainingTicks = 1'000'000;

struct TrainingParams {
  // the kind to train, a name of forward_model/registry.h
  std::string forward_model{forward_model::kDefaultForwardModel};
  int gait_block = 2500;  // ticks per gait (paper: 2500)
  int cycles = 3;         // wave-tetrapod-caterpillar cycles (paper: 3)
  int eval_ticks = 500;   // ticks at the end of each block for the MSE
  // the parameters of each kind: sections "sarn" and "adaptive_neuron"
  forward_model::ForwardModelParams models;
  sim::SimParams sim;

  template <class V>
  void Visit(V& v) {
    v("forward_model", forward_model,
      {.doc = "forward model to train", .choices = forward_model::kForwardModelChoices});
    v("gait_block", gait_block,
      {.unit = "ticks", .lo = 100, .hi = 1000000, .doc = "ticks per gait"});
    v("cycles", cycles, {.lo = 1, .hi = 100, .doc = "wave-tetrapod-caterpillar cycles"});
    v("eval_ticks", eval_ticks,
      {.unit = "ticks",
       .lo = 10,
       .hi = 1000000,
       .doc = "ticks at the end of each block for the MSE"});
    models.Visit(v);
    v.Section("sim", sim);
  }
};

// the gaits of the training walk, one block per gait slot.
inline constexpr const auto& kTrainingGaits = forward_model::kGaitSlotNames;

struct TrainingResult {
  std::string status = "ok";  // "ok", or "failed" with a reason (simulation or learning trouble)
  std::string reason;
  control::LegModels models;
  // per leg and gait slot: MSE of the a-priori prediction over the last eval_ticks of the gait's
  // last block, and |norm(end) - norm(end - eval_ticks)| / norm(end) of its readout weights.
  std::array<std::array<double, forward_model::kNumGaitSlots>, kNumLegs> mse{};
  std::array<std::array<double, forward_model::kNumGaitSlots>, kNumLegs> weight_change{};
  io::Table series;         // tick, gait, ctr_<leg>, fc_<leg>, rf_<leg>, err_<leg>, wnorm_<leg>
  double walk_wall_s = 0;   // s, simulating the walk
  double train_wall_s = 0;  // s, pre-training and online learning
};

// observers (called from the training thread): stage name, done and total units of that stage.
using TrainingProgress = std::function<void(std::string_view stage, long done, long total)>;

// runs the protocol; throws UserError for bad parameters; simulation trouble is a result status.
TrainingResult TrainForwardModels(const TrainingParams& params, const std::string& robot_xml,
                                  const TrainingProgress& progress = {});

// the walk of step 1 (efference copies and contacts per tick): recorded in simulation here, or on
// the real robot by other means.
struct WalkRecord {
  std::vector<std::array<double, kNumLegs>> ctr, fc;  // per tick
  std::vector<int> slot;                              // gait slot per tick
  std::string status = "ok", reason;
  double wall_s = 0;  // s, simulating it
};
WalkRecord RecordTrainingWalk(const TrainingParams& params, const std::string& robot_xml,
                              const TrainingProgress& progress = {});

// checks the fields' ranges, eval_ticks <= gait_block and the walk's length against
// kMaxTrainingTicks; throws UserError naming the value. The functions below call it first.
void ValidateTraining(const TrainingParams& params);

// called after each tick of the online learning (step 3) with the tick and the six models (e.g.
// to record their readout weights); only reads.
using TrainingObserver = std::function<void(long tick, const control::LegModels& models)>;

// steps 2 and 3 on a recorded walk (its ticks must follow params' gait_block and cycles).
TrainingResult LearnFromWalk(const TrainingParams& params, const WalkRecord& walk,
                             const TrainingProgress& progress = {},
                             const TrainingObserver& observer = {});

}  // namespace sarnwalk::experiment
