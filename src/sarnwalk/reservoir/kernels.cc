#include "sarnwalk/reservoir/kernels.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>

// The bodies are written once (always inlined) and compiled twice: for the baseline target and,
// on x86-64 with GCC or Clang, inside functions with target("avx2"). Only element-wise loops and
// explicit four-way partial sums: vectorizing them at any width never reorders an operation.
// target("avx2") does not enable FMA, so no a * b + c is contracted.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SARNWALK_HAVE_AVX2_KERNELS 1
#else
#define SARNWALK_HAVE_AVX2_KERNELS 0
#endif

namespace sarnwalk::reservoir::kernels {
namespace {

#define SARNWALK_INLINE inline __attribute__((always_inline))

SARNWALK_INLINE double DotBody(const double* __restrict a, const double* __restrict b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

SARNWALK_INLINE bool AllFiniteBody(const double* __restrict x, int n) {
  // x * 0 is +-0 for a finite x and NaN otherwise; the sum of them is NaN iff one is.
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i] * 0.0;
    s1 += x[i + 1] * 0.0;
    s2 += x[i + 2] * 0.0;
    s3 += x[i + 3] * 0.0;
  }
  for (; i < n; ++i) s0 += x[i] * 0.0;
  const double s = (s0 + s1) + (s2 + s3);
  return s == s;
}

SARNWALK_INLINE double TraceBody(const double* p, int n, int ld) {
  const std::ptrdiff_t step = ld + 1;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += p[i * step];
    s1 += p[(i + 1) * step];
    s2 += p[(i + 2) * step];
    s3 += p[(i + 3) * step];
  }
  for (; i < n; ++i) s0 += p[i * step];
  return (s0 + s1) + (s2 + s3);
}

// out = P r, column by column (four columns per sweep over out), ascending j for every element.
SARNWALK_INLINE void SymMatVecBody(const double* __restrict p, const double* __restrict r,
                                   double* __restrict out, int n, int ld) {
  for (int i = 0; i < ld; ++i) out[i] = p[i] * r[0];
  int j = 1;
  for (; j + 4 <= n; j += 4) {
    const double* __restrict c0 = p + std::ptrdiff_t{j} * ld;
    const double* __restrict c1 = c0 + ld;
    const double* __restrict c2 = c1 + ld;
    const double* __restrict c3 = c2 + ld;
    const double r0 = r[j], r1 = r[j + 1], r2 = r[j + 2], r3 = r[j + 3];
    for (int i = 0; i < ld; ++i) {
      double acc = out[i];
      acc += c0[i] * r0;
      acc += c1[i] * r1;
      acc += c2[i] * r2;
      acc += c3[i] * r3;
      out[i] = acc;
    }
  }
  for (; j < n; ++j) {
    const double* __restrict c0 = p + std::ptrdiff_t{j} * ld;
    const double r0 = r[j];
    for (int i = 0; i < ld; ++i) out[i] += c0[i] * r0;
  }
}

SARNWALK_INLINE void SymRank1DowndateBody(double* __restrict p, const double* __restrict g,
                                          double scale, int n, int ld) {
  if (scale == 1.0) {
    for (int j = 0; j < n; ++j) {
      double* __restrict c = p + std::ptrdiff_t{j} * ld;
      const double gj = g[j];
      for (int i = 0; i < ld; ++i) c[i] -= g[i] * gj;
    }
  } else {
    for (int j = 0; j < n; ++j) {
      double* __restrict c = p + std::ptrdiff_t{j} * ld;
      const double gj = g[j];
      for (int i = 0; i < ld; ++i) c[i] = scale * (c[i] - g[i] * gj);
    }
  }
}

// P <- s (P - g g^T) and then out = P r with the new P, in one sweep: each element is the same
// sequence of operations as SymRank1Downdate followed by SymMatVec.
SARNWALK_INLINE double Downdated(double p, double gi, double gj, double scale, bool scaled) {
  const double d = p - gi * gj;
  return scaled ? scale * d : d;
}

template <bool kScaled>
SARNWALK_INLINE void DowndateMatVecBody(double* __restrict p, const double* __restrict g,
                                        double scale, const double* __restrict r,
                                        double* __restrict out, int n, int ld) {
  {
    const double g0 = g[0], r0 = r[0];
    for (int i = 0; i < ld; ++i) {
      const double v = Downdated(p[i], g[i], g0, scale, kScaled);
      p[i] = v;
      out[i] = v * r0;
    }
  }
  int j = 1;
  for (; j + 4 <= n; j += 4) {
    double* __restrict c0 = p + std::ptrdiff_t{j} * ld;
    double* __restrict c1 = c0 + ld;
    double* __restrict c2 = c1 + ld;
    double* __restrict c3 = c2 + ld;
    const double r0 = r[j], r1 = r[j + 1], r2 = r[j + 2], r3 = r[j + 3];
    const double g0 = g[j], g1 = g[j + 1], g2 = g[j + 2], g3 = g[j + 3];
    for (int i = 0; i < ld; ++i) {
      const double gi = g[i];
      const double v0 = Downdated(c0[i], gi, g0, scale, kScaled);
      const double v1 = Downdated(c1[i], gi, g1, scale, kScaled);
      const double v2 = Downdated(c2[i], gi, g2, scale, kScaled);
      const double v3 = Downdated(c3[i], gi, g3, scale, kScaled);
      c0[i] = v0;
      c1[i] = v1;
      c2[i] = v2;
      c3[i] = v3;
      double acc = out[i];
      acc += v0 * r0;
      acc += v1 * r1;
      acc += v2 * r2;
      acc += v3 * r3;
      out[i] = acc;
    }
  }
  for (; j < n; ++j) {
    double* __restrict c0 = p + std::ptrdiff_t{j} * ld;
    const double r0 = r[j], g0 = g[j];
    for (int i = 0; i < ld; ++i) {
      const double v = Downdated(c0[i], g[i], g0, scale, kScaled);
      c0[i] = v;
      out[i] += v * r0;
    }
  }
}

SARNWALK_INLINE void GainAndWeightsBody(const double* __restrict pr, double c,
                                        const double* __restrict e, int m, double* __restrict w,
                                        double* __restrict g, int n) {
  for (int i = 0; i < n; ++i) g[i] = pr[i] * c;
  for (int o = 0; o < m; ++o) {
    double* __restrict col = w + std::ptrdiff_t{o} * n;
    const double eo = e[o];
    for (int i = 0; i < n; ++i) col[i] -= eo * (g[i] * c);
  }
}

SARNWALK_INLINE void CsrMatVecBody(const std::int32_t* __restrict row_start,
                                   const std::int32_t* __restrict cols,
                                   const double* __restrict values, const double* __restrict r,
                                   double* __restrict out, int rows) {
  for (int i = 0; i < rows; ++i) {
    double acc = 0.0;
    for (std::int32_t k = row_start[i]; k < row_start[i + 1]; ++k) acc += values[k] * r[cols[k]];
    out[i] = acc;
  }
}

// e^t for t in [-40, 0] (NaN passes through): t = k ln 2 + q with k = round(t log2 e) (the
// 1.5 * 2^52 shift rounds to nearest even and leaves k in the low mantissa bits), |q| <= ln 2 / 2,
// ln 2 split in two parts (Cody-Waite) so that k ln2_hi is exact; e^q by its Taylor series to
// degree 13 (remainder below 1e-17 relative), 2^k by building the exponent bits.
SARNWALK_INLINE double ExpNonPositive(double t) {
  constexpr double kLog2e = 1.4426950408889634074;
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 significant bits
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  const double shifted = t * kLog2e + kShift;
  const double kd = shifted - kShift;
  const double q = (t - kd * kLn2Hi) - kd * kLn2Lo;
  double p = 1.0 / 6227020800.0;  // 1 / 13!
  p = p * q + 1.0 / 479001600.0;
  p = p * q + 1.0 / 39916800.0;
  p = p * q + 1.0 / 3628800.0;
  p = p * q + 1.0 / 362880.0;
  p = p * q + 1.0 / 40320.0;
  p = p * q + 1.0 / 5040.0;
  p = p * q + 1.0 / 720.0;
  p = p * q + 1.0 / 120.0;
  p = p * q + 1.0 / 24.0;
  p = p * q + 1.0 / 6.0;
  p = p * q + 0.5;
  p = p * q + 1.0;
  p = p * q + 1.0;
  const std::uint64_t k =
      std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(kShift);
  return p * std::bit_cast<double>((k + 1023) << 52);  // k in [-58, 0]: a normal 2^k
}

// x += leak (pre - x); r = tanh(a x + b) as sign(v) (1 - e) / (1 + e), e = exp(-2 |v|), the
// exponent clipped to t_floor (-40: e^-40 < 2^-57, tanh is +-1 in double from there on). t_floor
// is a run-time argument on purpose: with a literal, GCC specializes the clipped path (jump
// threading) and then cannot vectorize the loop.
SARNWALK_INLINE void LeakyTanhBody(const double* __restrict pre, const double* __restrict leak,
                                   const double* __restrict a, const double* __restrict b,
                                   double* __restrict x, double* __restrict r, int n,
                                   double t_floor) {
  for (int i = 0; i < n; ++i) {
    const double xi = x[i] + leak[i] * (pre[i] - x[i]);
    x[i] = xi;
    const double v = a[i] * xi + b[i];
    const double t = std::max(-2.0 * std::fabs(v), t_floor);  // NaN stays NaN
    const double e = ExpNonPositive(t);
    r[i] = std::copysign((1.0 - e) / (1.0 + e), v);
  }
}

struct Table {
  double (*dot)(const double*, const double*, int);
  bool (*all_finite)(const double*, int);
  double (*trace)(const double*, int, int);
  void (*sym_mat_vec)(const double*, const double*, double*, int, int);
  void (*sym_rank1_downdate)(double*, const double*, double, int, int);
  void (*gain_and_weights)(const double*, double, const double*, int, double*, double*, int);
  void (*downdate_mat_vec)(double*, const double*, double, const double*, double*, int, int);
  void (*csr_mat_vec)(const std::int32_t*, const std::int32_t*, const double*, const double*,
                      double*, int);
  void (*leaky_tanh)(const double*, const double*, const double*, const double*, double*,
                     double*, int, double);
};

#define SARNWALK_KERNEL_TABLE(ATTR, NAME)                                                        \
  ATTR double Dot##NAME(const double* a, const double* b, int n) { return DotBody(a, b, n); }   \
  ATTR bool AllFinite##NAME(const double* x, int n) { return AllFiniteBody(x, n); }            \
  ATTR double Trace##NAME(const double* p, int n, int ld) { return TraceBody(p, n, ld); }      \
  ATTR void SymMatVec##NAME(const double* p, const double* r, double* out, int n, int ld) {    \
    SymMatVecBody(p, r, out, n, ld);                                                           \
  }                                                                                            \
  ATTR void SymRank1Downdate##NAME(double* p, const double* g, double scale, int n, int ld) {  \
    SymRank1DowndateBody(p, g, scale, n, ld);                                                  \
  }                                                                                            \
  ATTR void GainAndWeights##NAME(const double* pr, double c, const double* e, int m, double* w, \
                                 double* g, int n) {                                           \
    GainAndWeightsBody(pr, c, e, m, w, g, n);                                                  \
  }                                                                                            \
  ATTR void DowndateMatVec##NAME(double* p, const double* g, double scale, const double* r,    \
                                 double* out, int n, int ld) {                                 \
    if (scale == 1.0) {                                                                        \
      DowndateMatVecBody<false>(p, g, scale, r, out, n, ld);                                   \
    } else {                                                                                   \
      DowndateMatVecBody<true>(p, g, scale, r, out, n, ld);                                    \
    }                                                                                          \
  }                                                                                            \
  ATTR void CsrMatVec##NAME(const std::int32_t* row_start, const std::int32_t* cols,           \
                            const double* values, const double* r, double* out, int rows) {    \
    CsrMatVecBody(row_start, cols, values, r, out, rows);                                      \
  }                                                                                            \
  ATTR void LeakyTanh##NAME(const double* pre, const double* leak, const double* a,            \
                            const double* b, double* x, double* r, int n, double t_floor) {    \
    LeakyTanhBody(pre, leak, a, b, x, r, n, t_floor);                                          \
  }                                                                                            \
  constexpr Table k##NAME##Table = {Dot##NAME,       AllFinite##NAME,        Trace##NAME,      \
                                    SymMatVec##NAME, SymRank1Downdate##NAME, GainAndWeights##NAME, \
                                    DowndateMatVec##NAME, CsrMatVec##NAME, LeakyTanh##NAME};

SARNWALK_KERNEL_TABLE(, Baseline)
#if SARNWALK_HAVE_AVX2_KERNELS
SARNWALK_KERNEL_TABLE(__attribute__((target("avx2"))), Avx2)
#endif

bool Supported(SimdLevel level) {
  switch (level) {
    case SimdLevel::kBaseline:
      return true;
    case SimdLevel::kAvx2:
#if SARNWALK_HAVE_AVX2_KERNELS
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
    case SimdLevel::kCount:
      break;
  }
  return false;
}

const Table* TableOf(SimdLevel level) {
#if SARNWALK_HAVE_AVX2_KERNELS
  if (level == SimdLevel::kAvx2) return &kAvx2Table;
#endif
  (void)level;
  return &kBaselineTable;
}

struct Active {
  SimdLevel level;
  const Table* table;
};

Active& State() {
  static Active active = [] {
    const SimdLevel best = Supported(SimdLevel::kAvx2) ? SimdLevel::kAvx2 : SimdLevel::kBaseline;
    return Active{best, TableOf(best)};
  }();
  return active;
}

}  // namespace

SimdLevel ActiveSimd() { return State().level; }

SimdLevel ForceSimd(SimdLevel level) {
  if (Supported(level)) State() = Active{level, TableOf(level)};
  return State().level;
}

const char* SimdName(SimdLevel level) {
  switch (level) {
    case SimdLevel::kBaseline:
      return "baseline";
    case SimdLevel::kAvx2:
      return "avx2";
    case SimdLevel::kCount:
      break;
  }
  return "?";
}

double Dot(const double* a, const double* b, int n) { return State().table->dot(a, b, n); }

bool AllFinite(const double* x, int n) { return State().table->all_finite(x, n); }

double Trace(const double* p, int n, int ld) { return State().table->trace(p, n, ld); }

void SymMatVec(const double* p, const double* r, double* out, int n, int ld) {
  State().table->sym_mat_vec(p, r, out, n, ld);
}

void SymRank1Downdate(double* p, const double* g, double scale, int n, int ld) {
  State().table->sym_rank1_downdate(p, g, scale, n, ld);
}

void DowndateMatVec(double* p, const double* g, double scale, const double* r, double* out, int n,
                    int ld) {
  State().table->downdate_mat_vec(p, g, scale, r, out, n, ld);
}

void GainAndWeights(const double* pr, double c, const double* e, int m, double* w, double* g,
                    int n) {
  State().table->gain_and_weights(pr, c, e, m, w, g, n);
}

void CsrMatVec(const std::int32_t* row_start, const std::int32_t* cols, const double* values,
               const double* r, double* out, int rows) {
  State().table->csr_mat_vec(row_start, cols, values, r, out, rows);
}

void LeakyTanh(const double* pre, const double* leak, const double* a, const double* b, double* x,
               double* r, int n) {
  State().table->leaky_tanh(pre, leak, a, b, x, r, n, -40.0);
}

}  // namespace sarnwalk::reservoir::kernels
