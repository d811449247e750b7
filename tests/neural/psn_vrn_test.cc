#include <gtest/gtest.h>

#include <cmath>

#include "sarnwalk/neural/cpg.h"
#include "sarnwalk/neural/pcpg.h"
#include "sarnwalk/neural/psn.h"
#include "sarnwalk/neural/vrn.h"

namespace sarnwalk::neural {
namespace {

TEST(Psn, OneStepByHand) {
  PsnState s;
  for (int i = 0; i < 12; ++i) s.y[i] = 0.1 * (i + 1) - 0.6;  // arbitrary previous outputs
  const auto y = s.y;
  const double p1 = 0.3, p2 = -0.7, i2 = 1.0;
  Step(s, p1, p2, i2);
  EXPECT_DOUBLE_EQ(s.y[0], std::tanh(0.0));
  EXPECT_DOUBLE_EQ(s.y[1], std::tanh(1.0));
  EXPECT_DOUBLE_EQ(s.y[2], std::tanh(0.5 * p1 - 5 * y[0]));
  EXPECT_DOUBLE_EQ(s.y[3], std::tanh(0.5 * p2 - 5 * y[1]));
  EXPECT_DOUBLE_EQ(s.y[4], std::tanh(0.5 * p2 - 5 * y[0]));
  EXPECT_DOUBLE_EQ(s.y[5], std::tanh(0.5 * p1 - 5 * y[1]));
  for (int i = 6; i < 10; ++i) EXPECT_DOUBLE_EQ(s.y[i], std::tanh(0.5 * y[i - 4] + 0.5));
  EXPECT_DOUBLE_EQ(s.y[10], std::tanh(3 * y[6] + 3 * y[7] - 1.35));
  EXPECT_DOUBLE_EQ(s.y[11], std::tanh(3 * y[8] + 3 * y[9] - 1.35));
}

// correlation of the PSN outputs with the PCPG outputs for switch input i2.
void PsnCorrelations(double i2, double& c10_p1, double& c11_p2) {
  CpgParams cp;
  CpgState cs = InitialCpgState(cp);
  PcpgState a, b;
  PsnState s;
  double s10 = 0, s11 = 0, sp1 = 0, sp2 = 0, s10p1 = 0, s11p2 = 0, s1010 = 0, s1111 = 0,
         sp1p1 = 0, sp2p2 = 0;
  int n = 0;
  double lagged_p1[4] = {0, 0, 0, 0}, lagged_p2[4] = {0, 0, 0, 0};
  for (int t = 0; t < 4000; ++t) {
    Step(cp, cs);
    const double p1 = Step(PcpgParams{}, a, cs.o1), p2 = Step(PcpgParams{}, b, cs.o2);
    Step(s, p1, p2, i2);
    // the PSN output lags its input by three layers
    for (int k = 3; k > 0; --k) {
      lagged_p1[k] = lagged_p1[k - 1];
      lagged_p2[k] = lagged_p2[k - 1];
    }
    lagged_p1[0] = p1;
    lagged_p2[0] = p2;
    if (t < 500) continue;
    const double x1 = lagged_p1[2], x2 = lagged_p2[2], y10 = s.y[10], y11 = s.y[11];
    ++n;
    s10 += y10; s11 += y11; sp1 += x1; sp2 += x2;
    s10p1 += y10 * x1; s11p2 += y11 * x2;
    s1010 += y10 * y10; s1111 += y11 * y11; sp1p1 += x1 * x1; sp2p2 += x2 * x2;
  }
  auto corr = [n](double sxy, double sx, double sy, double sxx, double syy) {
    return (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  };
  c10_p1 = corr(s10p1, s10, sp1, s1010, sp1p1);
  c11_p2 = corr(s11p2, s11, sp2, s1111, sp2p2);
}

TEST(Psn, SwitchInputSelectsThePhase) {
  double c10, c11;
  PsnCorrelations(1.0, c10, c11);
  EXPECT_GT(c10, 0.9);  // I2 = 1: y10 follows p1
  EXPECT_GT(c11, 0.9);  //         y11 follows p2
  PsnCorrelations(0.0, c10, c11);
  EXPECT_LT(c10, 0.5);  // I2 = 0 swaps them: y10 no longer follows p1
  EXPECT_LT(c11, 0.5);
}

// the VRN's output after its layers settle on constant inputs.
double SettledVrn(double y11, double direction) {
  VrnState s;
  for (int t = 0; t < 5; ++t) Step(s, y11, direction);
  return s.v;
}

TEST(Vrn, SettledOutputMatchesTheEquations) {
  const double y11 = 0.3, in = -1.0;
  const double x = std::tanh(1.75 * y11), u = std::tanh(5 * in);
  const double w = kVrnWeight, b = kVrnBias;
  const double h1 = std::tanh(w * (x + u) + b), h2 = std::tanh(-w * (x + u) + b);
  const double h3 = std::tanh(w * (x - u) + b), h4 = std::tanh(w * (-x + u) + b);
  EXPECT_DOUBLE_EQ(SettledVrn(y11, in), std::tanh(0.5 * (h1 + h2 - h3 - h4)));
}

TEST(Vrn, ActsAsAMultiplier) {
  EXPECT_GT(SettledVrn(0.4, 1.0), 0.05);
  EXPECT_LT(SettledVrn(0.4, -1.0), -0.05);
  EXPECT_LT(SettledVrn(-0.4, 1.0), -0.05);
  EXPECT_GT(SettledVrn(-0.4, -1.0), 0.05);
  EXPECT_NEAR(SettledVrn(0.4, 0.0), 0.0, 1e-12);  // I = 0 stops that side
  EXPECT_NEAR(SettledVrn(0.4, 1.0), -SettledVrn(0.4, -1.0), 1e-12);  // odd in the input
}

}  // namespace
}  // namespace sarnwalk::neural
