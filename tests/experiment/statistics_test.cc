#include "sarnwalk/experiment/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sarnwalk::experiment {
namespace {

TEST(Statistics, QuantileInterpolatesLikeNumpy) {
  // numpy.quantile([3, 1, 4, 1, 5, 9, 2, 6], q)
  const std::vector<double> v = {3, 1, 4, 1, 5, 9, 2, 6};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 3.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.75), 5.25);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.1), 1.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

// successes at 10, 20, 30, 50; failures censored at 20 and 40 (by hand: S = 5/6, 5/6 * 4/5,
// 2/3 * 2/3, 0; the censored trial at 20 is still at risk at 20).
const std::vector<Outcome> kTrials = {{10, true}, {20, false}, {20, true},
                                      {30, true}, {40, false}, {50, true}};

TEST(Statistics, KaplanMeierCensorsFailures) {
  const auto km = KaplanMeier(kTrials);
  ASSERT_EQ(km.size(), 4u);
  EXPECT_DOUBLE_EQ(km[0].survival, 5.0 / 6);
  EXPECT_EQ(km[1].at_risk, 5);
  EXPECT_NEAR(km[1].survival, 2.0 / 3, 1e-15);
  EXPECT_EQ(km[2].at_risk, 3);
  EXPECT_NEAR(km[2].survival, 4.0 / 9, 1e-15);
  EXPECT_EQ(km[3].at_risk, 1);
  EXPECT_DOUBLE_EQ(km[3].survival, 0.0);
}

TEST(Statistics, RestrictedMeanIsTheAreaUnderTheCurve) {
  const auto km = KaplanMeier(kTrials);
  // 10 + 5/6 10 + 2/3 10 + 4/9 15, and with tau = 60: + 4/9 20
  EXPECT_NEAR(RestrictedMean(km, 45), 10 + 50.0 / 6 + 20.0 / 3 + 60.0 / 9, 1e-12);
  EXPECT_NEAR(RestrictedMean(km, 60), 10 + 50.0 / 6 + 20.0 / 3 + 80.0 / 9, 1e-12);
  // no success: every trial runs to tau
  EXPECT_DOUBLE_EQ(RestrictedMean(KaplanMeier(std::vector<Outcome>{{300, false}}), 300), 300);
}

TEST(Statistics, WilcoxonMatchesScipy) {
  // scipy.stats.wilcoxon(x, y, zero_method='wilcox', correction=False, method='approx'):
  // p = 0.6236388261276493; two zero differences dropped, one tie (|d| = 5)
  const std::vector<double> x = {12, 30, 45, 45, 60, 300, 80, 22, 300, 51};
  const std::vector<double> y = {20, 30, 40, 50, 75, 300, 70, 35, 120, 60};
  const auto r = WilcoxonSignedRank(x, y);
  EXPECT_EQ(r.n, 8);
  EXPECT_DOUBLE_EQ(r.w_plus, 14.5);
  EXPECT_NEAR(r.p, 0.6236388261276493, 1e-12);
  EXPECT_TRUE(std::isnan(WilcoxonSignedRank(x, x).p));
}

TEST(Statistics, SignTestMatchesScipy) {
  // scipy.stats.binomtest(3, 8).pvalue
  EXPECT_NEAR(SignTestP(3, 5), 0.7265625, 1e-12);
  EXPECT_NEAR(SignTestP(9, 0), 2.0 / 512, 1e-15);
  EXPECT_DOUBLE_EQ(SignTestP(4, 4), 1.0);
}

TEST(Statistics, BootstrapRatioIsSeededAndMatchesNumpy) {
  std::vector<Outcome> x, y;
  const double xs[] = {50, 62, 48, 70, 55, 90, 41, 66, 58, 300};
  const double ys[] = {70, 80, 61, 95, 77, 88, 60, 99, 72, 85};
  for (int i = 0; i < 10; ++i) {
    x.push_back({xs[i], i < 9});  // the last one a failure
    y.push_back({ys[i], true});
  }
  const auto r = BootstrapRatio(x, y, {});
  // numpy: the estimate 0.7623888182973316; 200000 resamples give [0.6990, 0.8450]
  EXPECT_NEAR(r.estimate, 0.7623888182973316, 1e-12);
  EXPECT_NEAR(r.lo, 0.6990, 0.01);
  EXPECT_NEAR(r.hi, 0.8450, 0.01);
  EXPECT_EQ(r.used, 10000);
  const auto again = BootstrapRatio(x, y, {});
  EXPECT_EQ(again.lo, r.lo);
  EXPECT_EQ(again.hi, r.hi);
  // a constant ratio has a point interval
  for (auto& o : y) o = {2 * o.time, true};
  for (auto& o : x) o.success = true;
  for (int i = 0; i < 10; ++i) x[i].time = ys[i];
  const auto half = BootstrapRatio(x, y, {.resamples = 500});
  EXPECT_DOUBLE_EQ(half.lo, 0.5);
  EXPECT_DOUBLE_EQ(half.hi, 0.5);
}

}  // namespace
}  // namespace sarnwalk::experiment
