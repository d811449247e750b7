#include "sarnwalk/experiment/training.h"

#include <chrono>
#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/control/open_loop_controller.h"
#include "sarnwalk/neural/gaits.h"
#include "sarnwalk/neural/locomotion_network.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::experiment {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void ValidateTraining(const TrainingParams& params) {
  TrainingParams p = params;
  Validate(p);
  if (p.eval_ticks > p.gait_block) {
    throw UserError("eval_ticks must be <= gait_block (" + std::to_string(p.gait_block) +
                    "), got " + std::to_string(p.eval_ticks));
  }
  const long long ticks = 1LL * forward_model::kNumGaitSlots * p.gait_block * p.cycles;
  if (ticks > kMaxTrainingTicks) {
    throw UserError("the training walk of 3 gaits x gait_block " + std::to_string(p.gait_block) +
                    " x cycles " + std::to_string(p.cycles) + " = " + std::to_string(ticks) +
                    " ticks is longer than the " + std::to_string(kMaxTrainingTicks) +
                    " ticks it may have (its series is kept in memory)");
  }
}

WalkRecord RecordTrainingWalk(const TrainingParams& training, const std::string& robot_xml,
                              const TrainingProgress& progress) {
  TrainingParams params = training;
  ValidateTraining(params);
  auto course = sim::MakeCourse("flat");
  sim::Simulation sim(robot_xml, course->Build(1), params.sim);  // flat: no random terrain
  neural::LocomotionParams lp;
  lp.control_period = params.sim.control_period;
  lp.mi = neural::GaitMi(kTrainingGaits[0]);
  neural::LocomotionNetwork net(lp);
  const auto t0 = std::chrono::steady_clock::now();
  WalkRecord rec;
  const long total =
      static_cast<long>(params.gait_block) * forward_model::kNumGaitSlots * params.cycles;
  rec.ctr.reserve(total);
  rec.fc.reserve(total);
  rec.slot.reserve(total);
  for (long t = 0; t < total; ++t) {
    const int slot = static_cast<int>((t / params.gait_block) % forward_model::kNumGaitSlots);
    if (t % params.gait_block == 0) net.SetMi(neural::GaitMi(kTrainingGaits[slot]));
    const MotorCommand& cmd = net.Step();
    const SensorFrame& s = sim.Step(cmd);
    if (sim.status() != sim::SimStatus::kOk) {
      rec.status = "failed";
      rec.reason = "simulation unstable at tick " + std::to_string(t) + ": " + sim.status_reason();
      return rec;
    }
    std::array<double, kNumLegs> ctr;
    for (int l = 0; l < kNumLegs; ++l) ctr[l] = net.ctr_premotor(static_cast<Leg>(l));
    rec.ctr.push_back(ctr);
    rec.fc.push_back(s.foot_contact);
    rec.slot.push_back(slot);
    if (progress && t % 500 == 0) progress("walk", t, total);
  }
  if (progress) progress("walk", total, total);
  rec.wall_s = Seconds(t0);
  return rec;
}

TrainingResult TrainForwardModels(const TrainingParams& params, const std::string& robot_xml,
                                  const TrainingProgress& progress) {
  TrainingParams p = params;
  ValidateTraining(p);
  const WalkRecord walk = RecordTrainingWalk(p, robot_xml, progress);
  TrainingResult result = LearnFromWalk(p, walk, progress);
  result.walk_wall_s = walk.wall_s;
  return result;
}

namespace {

// the six models of the kind of `p`, made and pre-trained (the kind's unsupervised stage, e.g. IP
// and time-constant adaptation) on their leg's recorded efference copy.
void MakeAndPrepare(const TrainingParams& p, const WalkRecord& walk, TrainingResult& result,
                    const TrainingProgress& progress) {
  const long total = static_cast<long>(walk.ctr.size());
  const auto& kind = forward_model::FindForwardModel(p.forward_model);
  for (int l = 0; l < kNumLegs; ++l) result.models[l] = kind.make(p.models, l);
  for (int l = 0; l < kNumLegs; ++l) {
    Eigen::VectorXd series(total);
    for (long t = 0; t < total; ++t) series[t] = walk.ctr[t][l];
    result.models[l]->Prepare(series);
    result.models[l]->ResetState();
    if (progress) progress("pretrain", l + 1, kNumLegs);
  }
}

// tick, gait, then per leg: efference copy, contact, prediction, error, weight norm.
std::vector<std::string> TrainingColumns() {
  std::vector<std::string> columns = {"tick", "gait"};
  for (const char* what : {"ctr_", "fc_", "rf_", "err_", "wnorm_"}) {
    for (auto leg : kLegNames) columns.push_back(what + std::string(leg));
  }
  return columns;
}

// the online (supervised) learning over the walk: each gait block trains its slot and stores it at
// the end; the last cycle's evaluation windows give the MSE and the weight change per slot.
void LearnOnline(const TrainingParams& p, const WalkRecord& walk, TrainingResult& result,
                 const TrainingProgress& progress, const TrainingObserver& observer) {
  const long total = static_cast<long>(walk.ctr.size());
  auto& table = result.series;
  table.columns = TrainingColumns();
  table.rows.reserve(total);
  // weight norms at the start of each block's evaluation window
  std::array<double, kNumLegs> norm_at_eval{};
  std::array<std::array<double, forward_model::kNumGaitSlots>, kNumLegs> sq{};
  const long last_cycle_start =
      total - static_cast<long>(p.gait_block) * forward_model::kNumGaitSlots;
  for (long t = 0; t < total; ++t) {
    const int slot = walk.slot[t];
    const long in_block = t % p.gait_block;
    const bool eval = t >= last_cycle_start && in_block >= p.gait_block - p.eval_ticks;
    std::vector<double> row(table.columns.size());
    row[0] = static_cast<double>(t);
    row[1] = slot;
    for (int l = 0; l < kNumLegs; ++l) {
      auto& m = *result.models[l];
      if (in_block == 0) m.SelectGait(slot);
      if (eval && in_block == p.gait_block - p.eval_ticks) norm_at_eval[l] = m.WeightNorm(slot);
      const double rf = m.Train(walk.ctr[t][l], walk.fc[t][l]);
      const double err = rf - walk.fc[t][l];
      if (eval) sq[l][slot] += err * err;
      for (int k = 0; const double v : {walk.ctr[t][l], walk.fc[t][l], rf, err, m.WeightNorm(slot)})
        row[2 + (k++) * kNumLegs + l] = v;
      if (in_block == p.gait_block - 1) {
        m.StoreGait();
        if (t >= last_cycle_start) {
          const double n = m.WeightNorm(slot);
          result.weight_change[l][slot] = n > 0 ? std::fabs(n - norm_at_eval[l]) / n : 0.0;
        }
      }
      if (const std::string f = m.failure(); !f.empty() && result.status == "ok") {
        result.status = "failed";
        result.reason = std::string(kLegNames[l]) + ": " + f;
      }
    }
    table.rows.push_back(std::move(row));
    if (observer) observer(t, result.models);
    if (progress && t % 1000 == 0) progress("learn", t, total);
  }
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < forward_model::kNumGaitSlots; ++g)
      result.mse[l][g] = sq[l][g] / p.eval_ticks;
    result.models[l]->ResetState();
  }
}

}  // namespace

TrainingResult LearnFromWalk(const TrainingParams& params, const WalkRecord& walk,
                             const TrainingProgress& progress, const TrainingObserver& observer) {
  TrainingParams p = params;
  ValidateTraining(p);
  TrainingResult result;
  if (walk.status != "ok") {
    result.status = walk.status;
    result.reason = walk.reason;
    return result;
  }
  const long total = static_cast<long>(walk.ctr.size());
  const long needed = static_cast<long>(p.gait_block) * forward_model::kNumGaitSlots * p.cycles;
  if (total != needed) {
    throw UserError("the recorded walk has " + std::to_string(total) +
                    " ticks, the protocol needs " + std::to_string(needed));
  }
  const auto t0 = std::chrono::steady_clock::now();  // pre-training and learning
  MakeAndPrepare(p, walk, result, progress);
  LearnOnline(p, walk, result, progress, observer);
  if (progress) progress("learn", total, total);
  result.train_wall_s = Seconds(t0);
  return result;
}

}  // namespace sarnwalk::experiment
