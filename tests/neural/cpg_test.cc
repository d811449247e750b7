#include "sarnwalk/neural/cpg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sarnwalk::neural {
namespace {

// mean period (ticks) of o1 from its upward zero crossings after a transient.
double MeasurePeriod(double mi, long steps = 6000) {
  CpgParams p;
  p.mi = mi;
  CpgState s = InitialCpgState(p);
  std::vector<long> ups;
  double prev = s.o1;
  for (long t = 0; t < steps; ++t) {
    Step(p, s);
    if (t > 1000 && prev < 0 && s.o1 >= 0) ups.push_back(t);
    prev = s.o1;
  }
  return static_cast<double>(ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
}

TEST(Cpg, FirstStepMatchesTheEquations) {
  CpgParams p;
  p.mi = 0.06;
  CpgState s = InitialCpgState(p);
  EXPECT_EQ(s.o1, 0.1);
  EXPECT_EQ(s.o2, 0.1);
  Step(p, s);
  EXPECT_DOUBLE_EQ(s.o1, std::tanh(1.4 * 0.1 + 0.24 * 0.1));
  EXPECT_DOUBLE_EQ(s.o2, std::tanh(1.4 * 0.1 - 0.24 * 0.1));
}

// Periods of the CPG equations, simulated independently of this code (neural/gaits.h lists them).
struct PeriodCase {
  double mi;
  double period;  // ticks
};

class CpgPeriod : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(CpgPeriod, WithinOneStepOfTheIndependentSimulation) {
  EXPECT_NEAR(MeasurePeriod(GetParam().mi), GetParam().period, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Table, CpgPeriod,
                         ::testing::Values(PeriodCase{0.02, 106.6}, PeriodCase{0.06, 60.2},
                                           PeriodCase{0.09, 47.4}, PeriodCase{0.18, 30.4}));

TEST(Cpg, PeriodFallsMonotonicallyWithMi) {
  double prev = 1e9;
  for (double mi : {0.01, 0.03, 0.05, 0.08, 0.12, 0.2, 0.3}) {
    const double t = MeasurePeriod(mi);
    EXPECT_LT(t, prev) << "mi " << mi;
    prev = t;
  }
}

TEST(Cpg, AmplitudeIsAbout088) {
  for (double mi : {0.02, 0.06, 0.09, 0.18}) {
    CpgParams p;
    p.mi = mi;
    CpgState s = InitialCpgState(p);
    double lo = 1, hi = -1;
    for (int t = 0; t < 3000; ++t) {
      Step(p, s);
      if (t > 1000) {
        lo = std::min({lo, s.o1, s.o2});
        hi = std::max({hi, s.o1, s.o2});
      }
    }
    EXPECT_NEAR(hi, 0.88, 0.02) << "mi " << mi;
    EXPECT_NEAR(lo, -0.88, 0.02) << "mi " << mi;
  }
}

}  // namespace
}  // namespace sarnwalk::neural
