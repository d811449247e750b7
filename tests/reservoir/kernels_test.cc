#include "sarnwalk/reservoir/kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/rls.h"
#include "sarnwalk/reservoir/sarn.h"

namespace sarnwalk::reservoir {
namespace {

using kernels::SimdLevel;

// pins a SIMD level for one scope, restores the previous one.
class ScopedSimd {
 public:
  explicit ScopedSimd(SimdLevel level) : previous_(kernels::ActiveSimd()) {
    kernels::ForceSimd(level);
  }
  ~ScopedSimd() { kernels::ForceSimd(previous_); }

 private:
  SimdLevel previous_;
};

// a straightforward dense RLS step (rls.h, eq. 4-6, with forgetting and the trace bound).
struct DenseRls {
  DenseRls(int n, int m, const RlsParams& p)
      : params(p),
        w(Eigen::MatrixXd::Zero(n, m)),
        pm(Eigen::MatrixXd::Identity(n, n) / p.delta),
        trace_max(p.p_trace_limit * n / p.delta) {}
  Eigen::VectorXd Update(const Eigen::VectorXd& r, const Eigen::VectorXd& d) {
    const Eigen::VectorXd e = w.transpose() * r - d;
    const Eigen::VectorXd pr = pm * r;
    const double denom = params.forgetting + r.dot(pr);
    const Eigen::VectorXd k = pr / denom;
    w -= k * e.transpose();
    const double new_trace = pm.trace() - k.dot(pr);
    const double lambda = params.forgetting;
    pm -= k * pr.transpose();
    if (lambda < 1.0 && new_trace <= lambda * trace_max) pm /= lambda;
    return e;
  }
  RlsParams params;
  Eigen::MatrixXd w, pm;
  double trace_max;
};

// the SARN step written densely: pre = g W^rec r + W^in u + B, x += leak (pre - x), r = tanh.
Eigen::VectorXd DenseReservoirStep(const Reservoir& res, const Eigen::VectorXd& r_old,
                                   Eigen::VectorXd& x, double u) {
  const Eigen::MatrixXd w_eff = res.params().g * res.w_rec();
  Eigen::VectorXd r(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double acc = 0.0;
    for (Eigen::Index j = 0; j < x.size(); ++j) acc += w_eff(i, j) * r_old(j);
    const double pre = acc + res.w_in()(i, 0) * u + res.bias()(i);
    x(i) += res.leak()(i) * (pre - x(i));
    r(i) = std::tanh(res.a()(i) * x(i) + res.b()(i));
  }
  return r;
}

TEST(KernelsTest, TanhMatchesStdTanh) {
  Rng rng(4);
  const int n = 100003;
  std::vector<double> v(n), zero(n, 0.0), one(n, 1.0), a(n, 1.0), b(n, 0.0), x(n, 0.0), r(n);
  for (int i = 0; i < n; ++i) {
    v[i] = i < 100000 ? rng.Uniform(-25.0, 25.0) : rng.Uniform(-1e-3, 1e-3);
  }
  v[0] = 0.0;
  v[1] = -0.0;
  v[2] = 1e300;
  v[3] = -1e300;
  // x <- x + 1 (v - x) = v, then r = tanh(v)
  kernels::LeakyTanh(v.data(), one.data(), a.data(), b.data(), x.data(), r.data(), n);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(x[i], v[i]);
    worst = std::max(worst, std::abs(r[i] - std::tanh(v[i])));
  }
  EXPECT_LT(worst, 4.5e-16);  // 4 ulp of 1 (the same formula with std::exp: 2 ulp)
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[2], 1.0);
  EXPECT_EQ(r[3], -1.0);
  // NaN is propagated, not hidden
  x[0] = NAN;
  kernels::LeakyTanh(zero.data(), zero.data(), a.data(), b.data(), x.data(), r.data(), 1);
  EXPECT_TRUE(std::isnan(r[0]));
}

TEST(KernelsTest, ReservoirStepEqualsDenseReference) {
  for (int units : {1, 7, 30, 100}) {
    ReservoirParams p;
    p.units = units;
    p.seed = 3 + units;
    p.tau_init = 3.0;
    Reservoir res(p);
    Eigen::VectorXd x = res.x(), r = res.r();
    Rng rng(9);
    for (int t = 0; t < 200; ++t) {
      const double u = rng.Uniform(-1.0, 1.0);
      r = DenseReservoirStep(res, r, x, u);
      res.Step(u);
      // the recurrent sum is the same sequence of additions (zeros skipped); only tanh differs
      ASSERT_LT((res.x() - x).cwiseAbs().maxCoeff(), 1e-13) << "N " << units << " t " << t;
      ASSERT_LT((res.r() - r).cwiseAbs().maxCoeff(), 1e-13) << "N " << units << " t " << t;
      x = res.x();  // continue from the kernel's state: compare one step at a time, exactly
      r = res.r();
    }
  }
}

TEST(KernelsTest, RlsEqualsDenseReference) {
  for (double forgetting : {1.0, 0.99}) {
    for (int n : {1, 5, 30, 33}) {
      RlsParams p;
      p.forgetting = forgetting;
      p.delta = 1e-2;
      RlsReadout rls(n, 3, p);
      DenseRls ref(n, 3, p);
      Rng rng(n);
      Eigen::VectorXd r(n), d(3);
      for (int t = 0; t < 500; ++t) {
        for (int i = 0; i < n; ++i) r(i) = rng.Uniform(-1.0, 1.0);
        d << rng.Uniform(-1.0, 1.0), std::sin(0.1 * t), 0.5;
        const Eigen::VectorXd e_ref = ref.Update(r, d);
        const Eigen::VectorXd e = rls.Update(r, d);
        ASSERT_LT((e - e_ref).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + e_ref.cwiseAbs().maxCoeff()));
      }
      const double scale_w = 1.0 + ref.w.cwiseAbs().maxCoeff();
      const double scale_p = ref.pm.cwiseAbs().maxCoeff();
      EXPECT_LT((rls.weights() - ref.w).cwiseAbs().maxCoeff(), 1e-9 * scale_w)
          << "n " << n << " lambda " << forgetting;
      EXPECT_LT((rls.p_matrix() - ref.pm).cwiseAbs().maxCoeff(), 1e-9 * scale_p)
          << "n " << n << " lambda " << forgetting;
      // P is exactly symmetric at every step
      const Eigen::MatrixXd pm = rls.p_matrix();
      EXPECT_EQ(pm, pm.transpose());
    }
  }
}

TEST(KernelsTest, FusedDowndateEqualsSeparateBitwise) {
  for (int n : {1, 2, 5, 30, 31}) {
    const int ld = kernels::PaddedRows(n);
    Rng rng(n + 100);
    kernels::AlignedVector<double> p(static_cast<std::size_t>(ld) * n, 0.0), g(ld, 0.0), r(n),
        out_a(ld), out_b(ld);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) p[j * ld + i] = p[i * ld + j] = rng.Uniform(-1.0, 1.0);
    }
    for (int i = 0; i < n; ++i) {
      g[i] = rng.Uniform(-1.0, 1.0);
      r[i] = rng.Uniform(-1.0, 1.0);
    }
    for (double scale : {1.0, 1.0 / 0.99}) {
      kernels::AlignedVector<double> pa = p, pb = p;
      kernels::DowndateMatVec(pa.data(), g.data(), scale, r.data(), out_a.data(), n, ld);
      kernels::SymRank1Downdate(pb.data(), g.data(), scale, n, ld);
      kernels::SymMatVec(pb.data(), r.data(), out_b.data(), n, ld);
      EXPECT_EQ(pa, pb) << "n " << n;
      EXPECT_EQ(out_a, out_b) << "n " << n;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) ASSERT_EQ(pa[j * ld + i], pa[i * ld + j]);
      }
    }
  }
}

// the SARN online loop (reservoir step + 3-output RLS) run under one SIMD level.
Eigen::MatrixXd SarnRun(SimdLevel level, int units, int steps) {
  ScopedSimd pin(level);
  SarnParams p;
  p.reservoir.units = units;
  p.rls.forgetting = 0.99;
  Sarn sarn(p);
  Eigen::Vector3d d;
  Eigen::MatrixXd out(steps, 3);
  for (int t = 0; t < steps; ++t) {
    const double u = std::sin(0.05 * t);
    d << u, 0.5 * u, std::cos(0.02 * t) > 0 ? 1.0 : 0.0;
    out.row(t) = sarn.Train(u, d).transpose();
  }
  Eigen::MatrixXd all(steps + units + units, 3);
  all << out, sarn.readout.weights(), sarn.reservoir.r().replicate(1, 3);
  return all;
}

TEST(KernelsTest, Avx2GivesTheBaselineBitsExactly) {
  EXPECT_EQ(kernels::ForceSimd(SimdLevel::kBaseline), SimdLevel::kBaseline);
  const SimdLevel wide = kernels::ForceSimd(SimdLevel::kAvx2);
  kernels::ForceSimd(SimdLevel::kBaseline);
  if (wide != SimdLevel::kAvx2) GTEST_SKIP() << "this CPU has no AVX2";
  for (int units : {5, 30, 100}) {
    const Eigen::MatrixXd base = SarnRun(SimdLevel::kBaseline, units, 3000);
    const Eigen::MatrixXd avx2 = SarnRun(SimdLevel::kAvx2, units, 3000);
    EXPECT_TRUE(base.allFinite());
    EXPECT_EQ(base, avx2) << "N " << units;  // operator== on doubles: bit for bit (no NaN here)
  }
  // the tanh alone, over its whole range
  const int n = 1001;
  std::vector<double> v(n), one(n, 1.0), a(n, 1.0), b(n, 0.0), x1(n, 0.0), x2(n, 0.0), r1(n), r2(n);
  for (int i = 0; i < n; ++i) v[i] = -30.0 + 60.0 * i / (n - 1);
  {
    ScopedSimd pin(SimdLevel::kBaseline);
    kernels::LeakyTanh(v.data(), one.data(), a.data(), b.data(), x1.data(), r1.data(), n);
  }
  {
    ScopedSimd pin(SimdLevel::kAvx2);
    kernels::LeakyTanh(v.data(), one.data(), a.data(), b.data(), x2.data(), r2.data(), n);
  }
  EXPECT_EQ(r1, r2);
}

TEST(KernelsTest, DotAndTraceUseFourPartialSums) {
  const double a[6] = {1e16, 1.0, -1e16, 1.0, 1.0, 3.0};
  const double ones[6] = {1, 1, 1, 1, 1, 1};
  // n = 6: s_0 = a_0 + a_4 + a_5 (tail), s_1 = a_1, s_2 = a_2, s_3 = a_3,
  // summed (s0 + s1) + (s2 + s3)
  const double s0 = (1e16 + 1.0) + 3.0, s1 = 1.0, s2 = -1e16, s3 = 1.0;
  EXPECT_EQ(kernels::Dot(a, ones, 6), (s0 + s1) + (s2 + s3));
  EXPECT_TRUE(kernels::AllFinite(a, 6));
  const double bad[5] = {0, 1, 2, INFINITY, 4};
  EXPECT_FALSE(kernels::AllFinite(bad, 5));
}

}  // namespace
}  // namespace sarnwalk::reservoir
