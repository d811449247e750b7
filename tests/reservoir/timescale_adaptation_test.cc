#include "sarnwalk/reservoir/timescale_adaptation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/pretraining.h"

namespace sarnwalk::reservoir {
namespace {

TEST(TimescaleAdaptationTest, GaussianAisOfAr1Process) {
  // x(t) = rho x(t-1) + noise has AIS -1/2 ln(1 - rho^2) (k = 1, Gaussian).
  for (double rho : {0.3, 0.8, 0.95}) {
    Rng rng(1);
    Eigen::VectorXd x(200000);
    x(0) = 0;
    for (int t = 1; t < x.size(); ++t) x(t) = rho * x(t - 1) + rng.Normal();
    EXPECT_NEAR(GaussianAis(x), -0.5 * std::log(1 - rho * rho), 0.02) << rho;
  }
  EXPECT_EQ(GaussianAis(Eigen::VectorXd::Constant(10, 1.0)), 0.0);
}

TEST(TimescaleAdaptationTest, TauStaysInBoundsAndAisRises) {
  ReservoirParams rp;
  rp.units = 30;
  rp.tau_init = 2.0;
  rp.tau_min = 1.0;
  rp.tau_max = 8.0;
  rp.input_scaling = 0.5;
  Rng rng(5);
  Eigen::MatrixXd u(6000, 1);
  for (int t = 0; t < u.rows(); ++t) u(t, 0) = rng.Uniform(-1.0, 1.0);

  // tau adaptation only, checking the bounds after every window
  Reservoir res(rp);
  TimescaleParams tp;
  tp.window = 200;
  tp.eta = 0.1;
  TimescaleAdapter adapter(tp, rp.units);
  for (int t = 0; t < u.rows(); ++t) {
    res.Step(u(t, 0));
    adapter.Observe(res);
    ASSERT_GE(res.tau().minCoeff(), rp.tau_min);
    ASSERT_LE(res.tau().maxCoeff(), rp.tau_max);
  }
  EXPECT_EQ(adapter.windows(), 29);  // 5999 lag pairs / 200

  // against fixed tau on the same input: mean information storage is higher after adaptation
  PretrainParams pp;
  pp.ip = false;
  pp.timescale = true;
  pp.timescale_params = tp;
  Reservoir adapted(rp), fixed(rp);
  const PretrainReport report = Pretrain(pp, u, adapted);
  const double ais_fixed = MeanAis(CollectStates(fixed, u));
  const double ais_adapted = MeanAis(CollectStates(adapted, u));
  EXPECT_GT(ais_adapted, ais_fixed + 0.1);
  EXPECT_GT(report.ais_after, report.ais_before);
  EXPECT_GE(adapted.tau().minCoeff(), rp.tau_min);
  EXPECT_LE(adapted.tau().maxCoeff(), rp.tau_max);
  EXPECT_NE(adapted.tau(), fixed.tau());
}

}  // namespace
}  // namespace sarnwalk::reservoir
