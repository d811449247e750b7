#include "sarnwalk/reservoir/reservoir.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {
namespace {

// a 2-neuron reservoir with hand-set weights.
Reservoir TwoNeurons() {
  ReservoirParams p;
  p.units = 2;
  p.inputs = 1;
  p.g = 0.5;
  p.dt = 1.0;
  p.tau_min = 1.0;
  p.tau_init = 2.0;
  p.tau_max = 10.0;
  ReservoirWeights w;
  w.w_in = Eigen::MatrixXd(2, 1);
  w.w_in << 0.3, -0.2;
  w.w_rec = Eigen::MatrixXd(2, 2);
  w.w_rec << 0.0, 0.4, -0.6, 0.1;
  w.bias = Eigen::Vector2d(0.05, -0.1);
  w.a = Eigen::Vector2d(1.5, 0.8);
  w.b = Eigen::Vector2d(0.1, -0.2);
  w.tau = Eigen::Vector2d(2.0, 4.0);
  return Reservoir(p, w);
}

TEST(ReservoirTest, TwoNeuronStepByHand) {
  Reservoir res = TwoNeurons();
  // initial: x = 0, r = tanh(b)
  const double r1 = std::tanh(0.1), r2 = std::tanh(-0.2);
  EXPECT_DOUBLE_EQ(res.r()(0), r1);
  EXPECT_DOUBLE_EQ(res.r()(1), r2);
  const double u = 0.7;
  // eq. 1 with leak dt/tau = 1/2 and 1/4, then eq. 2
  const double pre1 = 0.5 * (0.0 * r1 + 0.4 * r2) + 0.3 * u + 0.05;
  const double pre2 = 0.5 * (-0.6 * r1 + 0.1 * r2) - 0.2 * u - 0.1;
  const double x1 = 0.5 * 0.0 + 0.5 * pre1, x2 = 0.75 * 0.0 + 0.25 * pre2;
  const Eigen::VectorXd& r = res.Step(u);
  EXPECT_NEAR(res.x()(0), x1, 1e-15);
  EXPECT_NEAR(res.x()(1), x2, 1e-15);
  EXPECT_NEAR(r(0), std::tanh(1.5 * x1 + 0.1), 1e-15);
  EXPECT_NEAR(r(1), std::tanh(0.8 * x2 - 0.2), 1e-15);
  // second step uses the new r and the old x
  const double q1 = std::tanh(1.5 * x1 + 0.1), q2 = std::tanh(0.8 * x2 - 0.2);
  const double pre1b = 0.5 * (0.4 * q2) + 0.3 * (-1.0) + 0.05;
  const double pre2b = 0.5 * (-0.6 * q1 + 0.1 * q2) - 0.2 * (-1.0) - 0.1;
  res.Step(-1.0);
  EXPECT_NEAR(res.x()(0), 0.5 * x1 + 0.5 * pre1b, 1e-15);
  EXPECT_NEAR(res.x()(1), 0.75 * x2 + 0.25 * pre2b, 1e-15);
  res.Reset();
  EXPECT_EQ(res.x()(0), 0.0);
  EXPECT_DOUBLE_EQ(res.r()(1), r2);
}

TEST(ReservoirTest, VectorInputMatchesScalarInput) {
  Reservoir a = TwoNeurons(), b = TwoNeurons();
  Eigen::VectorXd u(1);
  for (int t = 0; t < 20; ++t) {
    u(0) = std::sin(0.3 * t);
    a.Step(u(0));
    b.Step(u);
  }
  EXPECT_EQ(a.r(), b.r());
}

TEST(ReservoirTest, SeededAndReproducible) {
  ReservoirParams p;
  p.units = 50;
  Reservoir a(p), b(p);
  EXPECT_EQ(a.w_rec(), b.w_rec());
  EXPECT_EQ(a.w_in(), b.w_in());
  EXPECT_EQ(a.bias(), b.bias());
  p.seed = 2;
  Reservoir c(p);
  EXPECT_NE(a.w_rec(), c.w_rec());
}

TEST(ReservoirTest, PaperWeightDistributions) {
  ReservoirParams p;
  p.units = 400;
  p.inputs = 3;
  Reservoir res(p);
  EXPECT_LE(res.w_in().maxCoeff(), 0.1);
  EXPECT_GE(res.w_in().minCoeff(), -0.1);
  EXPECT_GT(res.w_in().maxCoeff(), 0.09);
  const Eigen::MatrixXd& w = res.w_rec();
  const double n = static_cast<double>(w.size());
  const double nonzero = (w.array() != 0.0).count();
  EXPECT_NEAR(nonzero / n, 0.2, 0.005);  // p_c, 160000 entries: sd 0.001
  // variance of the non-zero weights: g^2 / sqrt(p_c N) = 0.9025 / sqrt(80)
  const double var = w.array().square().sum() / nonzero;
  EXPECT_NEAR(var, 0.95 * 0.95 / std::sqrt(0.2 * 400), 0.02 * var);
  EXPECT_NEAR(res.bias().cwiseAbs().maxCoeff(), 0.1, 0.01);
  EXPECT_EQ(res.a(), Eigen::VectorXd::Ones(400));
  EXPECT_EQ(res.tau(), Eigen::VectorXd::Constant(400, p.tau_init));
}

TEST(ReservoirTest, SpectralRadiusOption) {
  ReservoirParams p;
  p.units = 60;
  p.spectral_radius = 0.9;
  Reservoir res(p);
  EXPECT_NEAR(res.EffectiveSpectralRadius(), 0.9, 1e-9);
  // the paper's scaling: spectral radius of g W^rec about g^2 (p_c N)^(1/4)
  p.spectral_radius = 0.0;
  p.units = 400;
  Reservoir paper(p);
  const double expected = 0.95 * 0.95 * std::pow(0.2 * 400, 0.25);
  EXPECT_NEAR(paper.EffectiveSpectralRadius(), expected, 0.1 * expected);
}

TEST(ReservoirTest, BadParamsAreUserErrors) {
  auto expect_error = [](ReservoirParams p, const std::string& fragment) {
    try {
      Reservoir res(p);
      FAIL() << "no error for " << fragment;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  ReservoirParams p;
  p.units = 0;
  expect_error(p, "units must be in [1, 100000], got 0");
  p.units = -3;
  expect_error(p, "units must be in");
  p = {};
  p.connectivity = 0.0;
  expect_error(p, "connectivity must be in (0, 1], got 0");
  p.connectivity = 1.5;
  expect_error(p, "connectivity must be in (0, 1], got 1.5");
  p = {};
  p.tau_min = 0.5;
  expect_error(p, "tau_min must be >= dt");
  p = {};
  p.tau_init = 100.0;
  expect_error(p, "tau_init must be in [tau_min, tau_max]");
  // connectivity 1 is valid
  p = {};
  p.connectivity = 1.0;
  EXPECT_NO_THROW(Reservoir{p});
}

TEST(ReservoirTest, MismatchedWeightsAreUserErrors) {
  ReservoirParams p;
  p.units = 4;
  ReservoirWeights w = Reservoir(p).weights();
  w.w_rec = Eigen::MatrixXd::Zero(3, 4);
  EXPECT_THROW(Reservoir(p, w), UserError);
  w = Reservoir(p).weights();
  w.tau(0) = 1000.0;
  EXPECT_THROW(Reservoir(p, w), UserError);
  w = Reservoir(p).weights();
  w.a(1) = -1.0;
  EXPECT_THROW(Reservoir(p, w), UserError);
}

TEST(ReservoirTest, SetTauClipsToBounds) {
  Reservoir res;
  res.SetTau(0, 1e6);
  EXPECT_EQ(res.tau()(0), res.params().tau_max);
  res.SetTau(1, 0.0);
  EXPECT_EQ(res.tau()(1), res.params().tau_min);
  EXPECT_DOUBLE_EQ(res.leak()(1), res.params().dt / res.params().tau_min);
}

}  // namespace
}  // namespace sarnwalk::reservoir
