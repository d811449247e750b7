#include "sarnwalk/experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace sarnwalk::experiment {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double h = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::vector<SurvivalStep> KaplanMeier(std::span<const Outcome> trials) {
  std::vector<Outcome> sorted(trials.begin(), trials.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Outcome& a, const Outcome& b) { return a.time < b.time; });
  std::vector<SurvivalStep> out;
  double s = 1;
  int at_risk = static_cast<int>(sorted.size());
  for (size_t i = 0; i < sorted.size();) {
    const double t = sorted[i].time;
    int events = 0, leaving = 0;
    for (; i < sorted.size() && sorted[i].time == t; ++i, ++leaving) {
      if (sorted[i].success) ++events;
    }
    if (events > 0) {
      s *= 1.0 - static_cast<double>(events) / static_cast<double>(at_risk);
      out.push_back({.time = t, .survival = s, .at_risk = at_risk, .events = events});
    }
    at_risk -= leaving;
  }
  return out;
}

double RestrictedMean(const std::vector<SurvivalStep>& curve, double tau) {
  double area = 0, t0 = 0, s = 1;
  for (const SurvivalStep& step : curve) {
    if (step.time >= tau) break;
    area += s * (step.time - t0);
    t0 = step.time;
    s = step.survival;
  }
  return area + s * (tau - t0);
}

SignedRankTest WilcoxonSignedRank(std::span<const double> x, std::span<const double> y) {
  std::vector<double> d;
  for (size_t i = 0; i < x.size(); ++i) {
    if (x[i] != y[i]) d.push_back(x[i] - y[i]);
  }
  SignedRankTest r;
  r.n = static_cast<int>(d.size());
  if (d.empty()) {
    r.z = r.p = kNaN;
    return r;
  }
  std::vector<size_t> order(d.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  double ties = 0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && std::abs(d[order[j]]) == std::abs(d[order[i]])) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (size_t k = i; k < j; ++k) {
      if (d[order[k]] > 0) r.w_plus += rank;
    }
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double n = static_cast<double>(r.n);
  const double mean = n * (n + 1) / 4;
  const double var = n * (n + 1) * (2 * n + 1) / 24 - ties / 48;
  r.z = var > 0 ? (r.w_plus - mean) / std::sqrt(var) : 0.0;
  r.p = std::erfc(std::abs(r.z) / std::sqrt(2.0));
  return r;
}

double SignTestP(int positive, int negative) {
  const int n = positive + negative;
  const int k = std::min(positive, negative);
  double tail = 0;
  for (int i = 0; i <= k; ++i) {  // C(n, i) / 2^n via lgamma, exact enough for n < 1000
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  }
  return std::min(1.0, 2 * tail);
}

double RatioOfMeans(std::span<const Outcome> x, std::span<const Outcome> y) {
  const auto mean = [](std::span<const Outcome> v) {
    double sum = 0;
    int n = 0;
    for (const Outcome& o : v) {
      if (o.success) sum += o.time, ++n;
    }
    return n > 0 ? sum / n : kNaN;
  };
  return mean(x) / mean(y);
}

RatioInterval BootstrapRatio(std::span<const Outcome> x, std::span<const Outcome> y,
                             const BootstrapSpec& spec) {
  RatioInterval out;
  out.estimate = RatioOfMeans(x, y);
  const size_t n = x.size();
  std::mt19937_64 rng(spec.seed);
  std::vector<double> ratios;
  std::vector<Outcome> rx(n), ry(n);
  for (int b = 0; b < spec.resamples && n > 0; ++b) {
    for (size_t i = 0; i < n; ++i) {
      const size_t k = static_cast<size_t>(rng() % n);
      rx[i] = x[k];
      ry[i] = y[k];
    }
    const double r = RatioOfMeans(rx, ry);
    if (std::isfinite(r)) ratios.push_back(r);
  }
  out.used = static_cast<int>(ratios.size());
  out.lo = Quantile(ratios, (1 - spec.level) / 2);
  out.hi = Quantile(ratios, (1 + spec.level) / 2);
  return out;
}

}  // namespace sarnwalk::experiment
