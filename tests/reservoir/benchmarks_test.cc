#include "sarnwalk/reservoir/benchmarks.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {
namespace {

TEST(BenchmarksTest, Narma10Recurrence) {
  Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(30, 0.0, 0.5), y;
  ASSERT_TRUE(Narma10(u, y));
  ASSERT_EQ(y.size(), 31);
  for (int t = 0; t <= 9; ++t) EXPECT_EQ(y(t), 0.0);
  EXPECT_DOUBLE_EQ(y(10), 1.5 * u(0) * u(9) + 0.1);
  const double sum = y.segment(2, 10).sum();  // y(2..11)
  EXPECT_DOUBLE_EQ(y(12), 0.3 * y(11) + 0.05 * y(11) * sum + 1.5 * u(2) * u(11) + 0.1);
}

TEST(BenchmarksTest, MackeyGlassIsBoundedAndIrregular) {
  const Eigen::VectorXd x = MackeyGlass(2000);
  EXPECT_GT(x.minCoeff(), 0.2);
  EXPECT_LT(x.maxCoeff(), 1.5);
  EXPECT_GT(x.maxCoeff() - x.minCoeff(), 0.6);
}

TEST(BenchmarksTest, MemoryCapacityNeverExceedsUnits) {
  for (int units : {10, 30}) {
    for (double scale : {0.2, 0.01}) {  // nonlinear, and nearly linear (MC close to N)
      BenchmarkParams p;
      p.task = "memory-capacity";
      p.readout = "ridge";
      p.ridge = 1e-9;
      p.reservoir.units = units;
      p.reservoir.input_scaling = scale;
      p.reservoir.spectral_radius = 0.95;
      p.train = 5000;
      p.test = 5000;
      const BenchmarkResult r = RunBenchmark(p);
      ASSERT_EQ(r.status, "ok") << r.reason;
      ASSERT_TRUE(r.has_memory_capacity);
      EXPECT_LE(r.memory_capacity, units) << units << " " << scale;
      EXPECT_GT(r.memory_capacity, 0.3 * units) << units << " " << scale;
    }
  }
}

TEST(BenchmarksTest, RlsAndRidgeReadoutsAgree) {
  BenchmarkParams p;
  p.readout = "rls";
  const BenchmarkResult rls = RunBenchmark(p);
  p.readout = "ridge";
  const BenchmarkResult ridge = RunBenchmark(p);
  ASSERT_EQ(rls.status, "ok");
  EXPECT_NEAR(rls.nrmse, ridge.nrmse, 1e-3);
  EXPECT_GT(rls.us_per_step, 0.0);
}

double MeanNarma(int units, int seeds) {
  double sum = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    BenchmarkParams p;
    p.reservoir.units = units;
    p.reservoir.seed = s;
    const BenchmarkResult r = RunBenchmark(p);
    EXPECT_EQ(r.status, "ok") << r.reason;
    sum += r.nrmse;
  }
  return sum / seeds;
}

TEST(BenchmarksTest, Narma10Thresholds) {
  // the NARMA-10 thresholds hold for means over 10 seeds; 5 here to keep the suite fast.
  EXPECT_LE(MeanNarma(30, 5), 0.50);
  EXPECT_LE(MeanNarma(100, 5), 0.35);
}

TEST(BenchmarksTest, AdaptationRuns) {
  BenchmarkParams p;
  p.adapt = "ip";
  const BenchmarkResult ip = RunBenchmark(p);
  ASSERT_EQ(ip.status, "ok");
  EXPECT_LT(ip.pretrain.kl_after, 0.5 * ip.pretrain.kl_before);
  EXPECT_EQ(ip.pretrain.tau_mean_after, ip.pretrain.tau_mean_before);
  p.adapt = "ip+tau";
  const BenchmarkResult r = RunBenchmark(p);
  ASSERT_EQ(r.status, "ok");
  EXPECT_GT(r.pretrain.tau_mean_after, r.pretrain.tau_mean_before);
  EXPECT_GT(r.pretrain.ais_after, r.pretrain.ais_before);
  EXPECT_TRUE(std::isfinite(r.nrmse));
}

TEST(BenchmarksTest, BadParamsAreUserErrors) {
  BenchmarkParams p;
  p.task = "xor";
  EXPECT_THROW(RunBenchmark(p), UserError);
  p = {};
  p.reservoir.units = 0;
  EXPECT_THROW(RunBenchmark(p), UserError);
  p = {};
  p.task = "memory-capacity";
  p.washout = 10;
  EXPECT_THROW(RunBenchmark(p), UserError);
}

}  // namespace
}  // namespace sarnwalk::reservoir
