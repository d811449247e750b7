#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/neural/gaits.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::forward_model {
namespace {

// Efference copy (CTr premotor of R0) and a synthetic foot contact: ground contact while the leg was
// in stance `lag` ticks ago, smoothed like a loading foot (first-order, 0.5 per tick).
struct Synthetic {
  std::vector<double> efference, contact;
};

Synthetic MakeData(double mi, int steps, int lag = 4) {
  neural::LocomotionParams p;
  p.mi = mi;
  neural::LocomotionNetwork net(p);
  Synthetic s;
  std::deque<double> past(lag, 1.0);
  double fc = 1.0;
  for (int t = 0; t < steps; ++t) {
    net.Step();
    const double m = net.ctr_premotor(kR0);
    past.push_back(m == -1.0 ? 1.0 : 0.0);
    const double stance = past.front();
    past.pop_front();
    fc = 0.5 * fc + 0.5 * stance;
    s.efference.push_back(m);
    s.contact.push_back(fc);
  }
  return s;
}

double Mse(ForwardModel& model, const Synthetic& d, int from, int to) {
  double sum = 0;
  for (int t = from; t < to; ++t) {
    const double e = model.Predict(d.efference[t]) - d.contact[t];
    sum += e * e;
  }
  return sum / (to - from);
}

TEST(SarnForwardModel, LearnsTheLaggedContactOfEachGait) {
  SarnModelParams params;
  params.pretrain.ip = false;  // the readout path alone (pre-training has its own tests)
  params.pretrain.timescale = false;
  SarnForwardModel model(params, 7);
  const double mis[kNumGaitSlots] = {neural::GaitMi("wave"), neural::GaitMi("tetrapod"),
                                     neural::GaitMi("caterpillar")};
  Eigen::VectorXd all(3 * 2500);
  std::vector<Synthetic> data;
  for (int g = 0; g < kNumGaitSlots; ++g) {
    data.push_back(MakeData(mis[g], 3000));
    for (int t = 0; t < 2500; ++t) all[g * 2500 + t] = data[g].efference[t];
  }
  model.Prepare(all);
  for (int g = 0; g < kNumGaitSlots; ++g) {
    model.SelectGait(g);
    for (int t = 0; t < 2500; ++t) model.Train(data[g].efference[t], data[g].contact[t]);
    model.StoreGait();
    EXPECT_EQ(model.failure(), "");
  }
  for (int g = 0; g < kNumGaitSlots; ++g) {
    model.SelectGait(g);
    model.ResetState();
    // the stored readout of each gait predicts that gait's contact after a short washout
    for (int t = 2500; t < 2600; ++t) model.Predict(data[g].efference[t]);
    const double mse = Mse(model, data[g], 2600, 3000);
    EXPECT_LT(mse, 0.02) << "gait slot " << g;
  }
}

TEST(SarnForwardModel, RejectsAShapeOtherThanOneInputThreeOutputs) {
  SarnModelParams params;
  params.sarn.outputs = 2;
  EXPECT_THROW(SarnForwardModel(params, 1), UserError);
}

TEST(AdaptiveNeuronModel, FirstTickFollowsTheEquations) {
  AdaptiveNeuronModel model;
  const double pred = model.Train(-1.0, 1.0);  // stance, contact
  const double o = std::tanh(1.0 * -1.0 + 1.0 * 0.0 + 1.0);
  EXPECT_DOUBLE_EQ(pred, 0.5 * (1.0 - std::tanh(50.0 * o)));
  // f = 0.2 (1 - 2) + 0.8 (-1) = -1; e_L = f - o; the weights move by eta e_L (1 - o^2) x
  const double grad = 0.01 * (-1.0 - o) * (1.0 - o * o);
  EXPECT_DOUBLE_EQ(model.weights(0).w_in, 1.0 + grad * -1.0);
  EXPECT_DOUBLE_EQ(model.weights(0).w_rec, 1.0 + grad * 0.0);
  EXPECT_DOUBLE_EQ(model.weights(0).b, 1.0 + grad);
}

// fraction of ticks in [from, to) where the model's hard prediction matches the contact.
double Accuracy(ForwardModel& model, const Synthetic& d, int from, int to) {
  int right = 0;
  for (int t = from; t < to; ++t) right += (model.Predict(d.efference[t]) > 0.5) == (d.contact[t] > 0.5);
  return static_cast<double>(right) / (to - from);
}

TEST(AdaptiveNeuronModel, LearningImprovesThePrediction) {
  const auto d = MakeData(neural::GaitMi("wave"), 8000);
  AdaptiveNeuronModel untrained, model;
  for (int t = 0; t < 6000; ++t) model.Train(d.efference[t], d.contact[t]);
  for (int t = 0; t < 6000; ++t) untrained.Predict(d.efference[t]);
  const double before = Accuracy(untrained, d, 6000, 8000);
  const double after = Accuracy(model, d, 6000, 8000);
  EXPECT_LT(before, 0.8);
  EXPECT_GT(after, 0.85);
  EXPECT_GT(after, before + 0.05);
  EXPECT_EQ(model.weights(1).w_in, 1.0);  // other slots are untouched
}

TEST(AdaptiveNeuronModel, StopRuleFiresAfterThreeHundredCalmTicks) {
  AdaptiveNeuronParams p;
  AdaptiveNeuronModel model(p);
  // a leg that never lifts: the model learns to expect contact; then the error stays small
  int fired_at = -1;
  for (int t = 0; t < 5000 && fired_at < 0; ++t) {
    model.Train(-1.0, 1.0);
    if (model.weights(0).converged) fired_at = t;
  }
  EXPECT_EQ(fired_at, p.stop_ticks);  // calm from the first tick: fires on calm tick 301
  const auto frozen = model.weights(0);
  for (int t = 0; t < 100; ++t) model.Train(0.9, 0.0);  // no more learning once converged
  EXPECT_EQ(model.weights(0).w_in, frozen.w_in);
  EXPECT_EQ(model.weights(0).b, frozen.b);
}

}  // namespace
}  // namespace sarnwalk::forward_model
