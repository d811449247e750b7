#pragma once
// Time-constant (tau_i) adaptation — an APPROXIMATION of the SARN rule.
//
// Dasgupta et al. 2015 (section 3, Fig. 3d) adapt each tau_i of eq. 1 to raise the neuron's active
// information storage (AIS), but the update equation, window, history length, estimator and bounds
// are not in the paper, which refers to Dasgupta et al. 2013 and Dasgupta's 2015 thesis for them,
// and neither was available to this project (docs/deviations.md). This file implements a rule of
// its own instead, built from the definition of AIS (Lizier et al.) and a sign ascent:
//
//  * AIS with history length k = 1 and the linear-Gaussian estimator, per neuron i, over a window
//    of the last W steps of r_i (evaluated every W steps, windows do not overlap):
//        A_i = -1/2 ln(1 - rho_i^2)          (nats)
//    where rho_i is the sample correlation of r_i(t-1) and r_i(t) inside the window.
//  * a finite-difference sign ascent of A_i in log(tau_i): after each window
//        if A_i(now) < A_i(previous window): dir_i = -dir_i      (the last move lowered A_i)
//        ln tau_i <- ln tau_i + eta dir_i,  then tau_i clipped to [tau_min, tau_max]
//    with dir_i = +1 initially (toward longer memory).
//
// Named "approximation" in code, docs and output; it is not the SARN rule itself.
#include <Eigen/Dense>
#include <string>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/reservoir.h"

namespace sarnwalk::reservoir {

struct TimescaleParams {
  int window = 200;  // W, steps per AIS estimate
  double eta = 0.1;  // step of ln(tau) per window

  template <class V>
  void Visit(V& v) {
    v("window", window, {.unit = "steps", .lo = 3, .hi = 1000000, .doc = "AIS window W"});
    v("eta", eta, {.unit = "", .lo = 0.0, .hi = 10.0, .doc = "step of ln(tau) per window"});
  }
};

// Gaussian AIS estimate (k = 1, nats) of one series of values r(t), t = 0..T-1 (T >= 3).
double GaussianAis(const Eigen::Ref<const Eigen::VectorXd>& series);

// accumulates windowed lag-1 statistics and adapts tau of a reservoir (approximation, see above).
class TimescaleAdapter {
 public:
  // throws UserError for bad params.
  TimescaleAdapter(const TimescaleParams& params, int units);

  // observes the reservoir's r after a Step; at the end of each window computes A_i and, if
  // `adapt`, moves tau_i. Nothing allocates.
  void Observe(Reservoir& reservoir, bool adapt = true);
  // forgets the partial window (call after Reset of the reservoir); keeps directions and last AIS.
  void StartWindow();

  const Eigen::VectorXd& ais() const { return ais_; }  // A_i of the last full window (N), nats
  int windows() const { return windows_; }             // full windows seen

 private:
  // zeroes the window sums and the sample count.
  void ClearSums();
  TimescaleParams params_;
  Eigen::VectorXd prev_r_, s0_, s1_, s00_, s11_, s01_;  // window sums (N each)
  Eigen::VectorXd ais_, dir_;
  int count_ = 0;  // lag pairs in the current window
  bool have_prev_ = false;
  int windows_ = 0;
};

}  // namespace sarnwalk::reservoir
