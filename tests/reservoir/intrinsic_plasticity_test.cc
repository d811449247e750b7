#include "sarnwalk/reservoir/intrinsic_plasticity.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/pretraining.h"

namespace sarnwalk::reservoir {
namespace {

Eigen::MatrixXd GaussianInput(int steps, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd u(steps, 1);
  for (int t = 0; t < steps; ++t) u(t, 0) = rng.Normal(0.0, 1.0);
  return u;
}

ReservoirParams SmallReservoir() {
  ReservoirParams p;
  p.units = 20;
  p.input_scaling = 1.0;
  p.tau_init = 1.0;
  p.seed = 3;
  return p;
}

TEST(IntrinsicPlasticityTest, TargetDensitiesIntegrateToOne) {
  for (const char* target : {"exponential", "gaussian"}) {
    IpParams p;
    p.target = target;
    double sum = 0.0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) sum += IpTargetDensity(p, -1.0 + (k + 0.5) * 2.0 / n) * 2.0 / n;
    EXPECT_NEAR(sum, 1.0, 1e-6) << target;
  }
}

TEST(IntrinsicPlasticityTest, KlIsZeroForTargetSamplesAndLargeOtherwise) {
  IpParams p;
  p.target = "gaussian";
  p.gauss_mean = 0.1;
  p.gauss_sigma = 0.2;
  Rng rng(9);
  Eigen::VectorXd s(200000), wide(200000);
  for (int t = 0; t < s.size(); ++t) {
    s(t) = rng.Normal(0.1, 0.2);
    wide(t) = rng.Uniform(-1.0, 1.0);
  }
  EXPECT_LT(OutputKlDivergence(p, s), 0.01);
  EXPECT_GT(OutputKlDivergence(p, wide), 0.3);
}

TEST(IntrinsicPlasticityTest, ExponentialRuleMovesOutputTowardTarget) {
  IpParams ip;  // exponential target, mean of (1 + r) / 2 = 0.2
  ip.eta = 1e-3;
  PretrainParams pp;
  pp.ip = true;
  pp.timescale = false;
  pp.ip_params = ip;
  pp.epochs = 20;
  pp.window = 1000;
  Reservoir res(SmallReservoir());
  const Eigen::MatrixXd u = GaussianInput(5000, 1);
  const PretrainReport report = Pretrain(pp, u, res);
  EXPECT_GT(report.kl_before, 0.5);
  EXPECT_LT(report.kl_after, 0.5 * report.kl_before);
  // the mean of (1 + r) / 2 moves to the target mean 0.2 (from about 0.5)
  const Eigen::MatrixXd s = CollectStates(res, u);
  EXPECT_NEAR(0.5 * (1.0 + s.bottomRows(4000).mean()), 0.2, 0.05);
}

TEST(IntrinsicPlasticityTest, GaussianRuleMatchesMeanAndStd) {
  IpParams ip;
  ip.target = "gaussian";
  ip.gauss_mean = 0.2;
  ip.gauss_sigma = 0.15;
  ip.eta = 1e-3;
  PretrainParams pp;
  pp.timescale = false;
  pp.ip_params = ip;
  Reservoir res(SmallReservoir());
  const Eigen::MatrixXd u = GaussianInput(5000, 2);
  const PretrainReport report = Pretrain(pp, u, res);
  EXPECT_LT(report.kl_after, 0.5 * report.kl_before);
  const Eigen::MatrixXd s = CollectStates(res, u).bottomRows(4000);
  for (int i = 0; i < s.cols(); ++i) {
    const double mean = s.col(i).mean();
    const double sd = std::sqrt((s.col(i).array() - mean).square().mean());
    EXPECT_NEAR(mean, 0.2, 0.05) << "neuron " << i;
    EXPECT_NEAR(sd, 0.15, 0.06) << "neuron " << i;
  }
}

TEST(IntrinsicPlasticityTest, SingleStepMatchesFormula) {
  ReservoirParams p = SmallReservoir();
  p.units = 3;
  Reservoir res(p);
  res.Step(0.5);
  const Eigen::VectorXd x = res.x(), r = res.r(), a = res.a(), b = res.b();
  IpParams ip;
  ip.eta = 0.01;
  IpStep(ip, res);
  for (int i = 0; i < 3; ++i) {
    const double db = -0.01 * (2 * r(i) + (1 - r(i) * r(i)) / (2 * 0.2));
    EXPECT_NEAR(res.b()(i), b(i) + db, 1e-15);
    EXPECT_NEAR(res.a()(i), a(i) + 0.01 / a(i) + x(i) * db, 1e-15);
  }
}

}  // namespace
}  // namespace sarnwalk::reservoir
