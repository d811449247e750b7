#pragma once
// Statistics of success times with failures (experiments' comparisons between conditions):
//
//   Quantile           linear interpolation between order statistics: for sorted v_0..v_{n-1},
//                      h = q (n - 1), Q = v_floor(h) + (h - floor(h)) (v_ceil(h) - v_floor(h))
//                      (numpy's default quantile).
//   KaplanMeier        the survival curve of "not yet succeeded": at each distinct success time
//                      t_j with d_j successes among the n_j trials still at risk (time >= t_j),
//                      S(t_j) = S(t_{j-1}) (1 - d_j / n_j); a failure (fall, time-out, error) is
//                      censored at its end time and leaves the risk set after the successes of
//                      that instant.
//   RestrictedMean     restricted mean success time RMST(tau) = integral_0^tau S(t) dt of the
//                      Kaplan-Meier step function (a trial still running at tau counts tau).
//   WilcoxonSignedRank paired two-sided test of x_i vs y_i: d_i = x_i - y_i, zero differences
//                      dropped (n left), ranks r_i of |d_i| (ties share their mean rank),
//                      W+ = sum of r_i over d_i > 0, E = n (n + 1) / 4,
//                      V = n (n + 1) (2n + 1) / 24 - sum_ties (t^3 - t) / 48,
//                      z = (W+ - E) / sqrt(V), p = erfc(|z| / sqrt 2) (normal approximation, no
//                      continuity correction; p = NaN for n = 0).
//   SignTestP          exact two-sided sign test of k+ positive and k- negative differences:
//                      p = min(1, 2 sum_{k <= min(k+, k-)} C(n, k) / 2^n), n = k+ + k-.
//   RatioOfMeans       mean success time of x / mean success time of y (successes only).
//   BootstrapRatio     paired percentile bootstrap of RatioOfMeans: B resamples of the n pair
//                      indices with replacement (index = draw mod n, draws from a mt19937_64 seeded
//                      with `seed`, so the interval is deterministic); a resample whose ratio is
//                      undefined (no success in an arm) is skipped; the interval is the
//                      Quantile at (1 - level) / 2 and (1 + level) / 2 of the ratios.
#include <cstdint>
#include <span>
#include <vector>

namespace sarnwalk::experiment {

// NaN for an empty v; q in [0, 1].
double Quantile(std::vector<double> v, double q);

struct SurvivalStep {
  double time = 0;      // s, a distinct success time
  double survival = 1;  // S just after `time`
  int at_risk = 0;      // n_j
  int events = 0;       // d_j
};

// one trial: its success time, or for a failure its end time (censored).
struct Outcome {
  double time = 0;  // s
  bool success = false;
};

// the steps of S at the success times.
std::vector<SurvivalStep> KaplanMeier(std::span<const Outcome> trials);

double RestrictedMean(const std::vector<SurvivalStep>& curve, double tau);

struct SignedRankTest {
  int n = 0;          // nonzero differences
  double w_plus = 0;  // sum of the ranks of the positive differences
  double z = 0;
  double p = 0;  // two-sided
};

SignedRankTest WilcoxonSignedRank(std::span<const double> x, std::span<const double> y);

double SignTestP(int positive, int negative);

// NaN if an arm has no success.
double RatioOfMeans(std::span<const Outcome> x, std::span<const Outcome> y);

struct RatioInterval {
  double estimate = 0;  // RatioOfMeans of the data
  double lo = 0, hi = 0;
  int used = 0;  // resamples with a defined ratio
};

struct BootstrapSpec {
  int resamples = 10000;
  std::uint64_t seed = 1;
  double level = 0.95;
};

// x and y paired by index (the same seed), of equal length.
RatioInterval BootstrapRatio(std::span<const Outcome> x, std::span<const Outcome> y,
                             const BootstrapSpec& spec);

}  // namespace sarnwalk::experiment
