#include "sarnwalk/reservoir/rls.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/ridge.h"

namespace sarnwalk::reservoir {
namespace {

// reservoir features (T x N) driven by a random input.
Eigen::MatrixXd ReservoirFeatures(int units, int steps, std::uint64_t seed) {
  ReservoirParams p;
  p.units = units;
  p.tau_init = 2.0;
  p.seed = seed;
  Reservoir res(p);
  Rng rng(seed + 7);
  Eigen::MatrixXd x(steps, units);
  for (int t = 0; t < steps; ++t) x.row(t) = res.Step(rng.Uniform(-1.0, 1.0)).transpose();
  return x;
}

TEST(RlsTest, FirstErrorIsAPriori) {
  RlsReadout rls(3, 2);
  const Eigen::VectorXd e = rls.Update(Eigen::Vector3d(1, 2, 3), Eigen::Vector2d(0.5, -1.0));
  EXPECT_EQ(e, Eigen::Vector2d(-0.5, 1.0));  // W(0) = 0, e = W^T r - d
  EXPECT_EQ(rls.updates(), 1);
  EXPECT_FALSE(rls.diverged());
}

TEST(RlsTest, RecoversKnownLinearWeights) {
  const int n = 6, m = 3, steps = 400;
  Rng rng(3);
  Eigen::MatrixXd w_true(n, m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) w_true(i, j) = rng.Uniform(-2.0, 2.0);
  }
  RlsParams params;
  params.delta = 1e-10;
  RlsReadout rls(n, m, params);
  Eigen::VectorXd r(n);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < n; ++i) r(i) = rng.Uniform(-1.0, 1.0);
    rls.Update(r, w_true.transpose() * r);
  }
  EXPECT_LT((rls.weights() - w_true).cwiseAbs().maxCoeff(), 1e-7);
  // P is about (sum r r^T)^-1: trace far below trace(P(0))
  EXPECT_LT(rls.p_matrix().trace(), 1.0);
  // 400 updates, re-symmetrized every 100: exactly symmetric
  EXPECT_EQ((rls.p_matrix() - rls.p_matrix().transpose()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(RlsTest, MatchesRidgeOnReservoirData) {
  const int n = 30, m = 3, steps = 2000;
  const Eigen::MatrixXd x = ReservoirFeatures(n, steps, 11);
  Eigen::MatrixXd y(steps, m);
  for (int t = 0; t < steps; ++t) {
    y(t, 0) = std::sin(0.05 * t);
    y(t, 1) = t >= 5 ? x(t - 5, 0) * x(t - 5, 1) : 0.0;
    y(t, 2) = std::cos(0.11 * t) > 0 ? 1.0 : 0.0;
  }
  for (double delta : {1e-2, 1e-4}) {
    RlsParams params;
    params.delta = delta;
    RlsReadout rls(n, m, params);
    for (int t = 0; t < steps; ++t) rls.Update(x.row(t).transpose(), y.row(t).transpose());
    const Eigen::MatrixXd w_ridge = RidgeFit(x, y, delta);
    const double rel = (rls.weights() - w_ridge).norm() / w_ridge.norm();
    EXPECT_LT(rel, 1e-6) << "delta " << delta;
  }
}

TEST(RlsTest, ChunkedUpdatesEqualOnePassBitwise) {
  const int n = 20, m = 3, steps = 1500;
  const Eigen::MatrixXd x = ReservoirFeatures(n, steps, 5);
  Eigen::MatrixXd y(steps, m);
  for (int t = 0; t < steps; ++t) y.row(t) << std::sin(0.1 * t), x(t, 3), 0.5;
  RlsParams params;
  params.forgetting = 0.995;
  params.resymmetrize_every = 37;
  RlsReadout one(n, m, params), chunked(n, m, params);
  for (int t = 0; t < steps; ++t) one.Update(x.row(t).transpose(), y.row(t).transpose());
  int t = 0;
  for (int chunk : {1, 7, 100, 501, steps}) {
    for (int k = 0; k < chunk && t < steps; ++k, ++t) {
      chunked.Update(x.row(t).transpose(), y.row(t).transpose());
    }
  }
  ASSERT_EQ(t, steps);
  EXPECT_EQ(one.weights(), chunked.weights());
  EXPECT_EQ(one.p_matrix(), chunked.p_matrix());
}

TEST(RlsTest, MillionStepsWithForgettingOnPoorInputStayBounded) {
  // features: a constant, one slow sinusoid of tiny amplitude, and 28 exact copies of the constant
  // (rank 2 out of 30): with lambda = 0.99 and no guard, P would grow as 0.99^-t (overflow after
  // about 70000 steps) in the 28 unexcited directions.
  const int n = 30, m = 3;
  RlsParams params;
  params.forgetting = 0.99;
  params.delta = 1e-4;
  RlsReadout rls(n, m, params);
  Eigen::VectorXd r = Eigen::VectorXd::Constant(n, 0.5), d(m);
  const double limit = params.p_trace_limit * n / params.delta;
  double max_trace = 0.0, max_w = 0.0;
  for (long t = 0; t < 1000000; ++t) {
    r(1) = 0.5 + 1e-3 * std::sin(1e-3 * t);
    d << 0.2, std::sin(1e-3 * t), -0.3;
    rls.Update(r, d);
    if (t % 1000 == 0) {
      max_trace = std::max(max_trace, rls.p_matrix().trace());
      max_w = std::max(max_w, rls.weights().cwiseAbs().maxCoeff());
      ASSERT_FALSE(rls.diverged()) << rls.reason() << " at step " << t;
    }
  }
  EXPECT_FALSE(rls.diverged());
  EXPECT_TRUE(rls.weights().allFinite());
  EXPECT_TRUE(rls.p_matrix().allFinite());
  EXPECT_LE(max_trace, limit * (1 + 1e-9));
  EXPECT_LT(max_w, 1e6);
  // it still tracks the constant outputs
  const Eigen::VectorXd z = rls.Predict(r);
  EXPECT_NEAR(z(0), 0.2, 1e-3);
  EXPECT_NEAR(z(2), -0.3, 1e-3);
}

TEST(RlsTest, NonFiniteInputIsReportedNotPropagated) {
  RlsReadout rls(3, 1);
  rls.Update(Eigen::Vector3d(1, 0, 0), Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::MatrixXd w = rls.weights();
  rls.Update(Eigen::Vector3d(NAN, 0, 0), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_TRUE(rls.diverged());
  EXPECT_EQ(rls.status(), RlsStatus::kDiverged);
  EXPECT_STRNE(rls.reason(), "");
  EXPECT_EQ(rls.weights(), w);  // frozen, never NaN
  rls.Update(Eigen::Vector3d(1, 1, 1), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(rls.weights(), w);
  rls.Reset();
  EXPECT_FALSE(rls.diverged());
}

TEST(RlsTest, LostPositiveDefinitenessIsDetected) {
  RlsReadout rls(2, 1);
  Eigen::MatrixXd bad_p(2, 2);
  bad_p << -1.0, 0.0, 0.0, -1.0;
  rls.SetState(Eigen::MatrixXd::Zero(2, 1), bad_p, 0);
  rls.Update(Eigen::Vector2d(2.0, 0.0), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_TRUE(rls.diverged());
  EXPECT_NE(std::string(rls.reason()).find("positive"), std::string::npos);
  EXPECT_TRUE(rls.weights().allFinite());
}

TEST(RlsTest, BadParamsAreUserErrors) {
  EXPECT_THROW(RlsReadout(0, 3), UserError);
  EXPECT_THROW(RlsReadout(3, 0), UserError);
  RlsParams p;
  p.forgetting = 1.5;
  EXPECT_THROW(RlsReadout(3, 1, p), UserError);
  p = {};
  p.delta = 0.0;
  EXPECT_THROW(RlsReadout(3, 1, p), UserError);
}

}  // namespace
}  // namespace sarnwalk::reservoir
