#pragma once
// Unsupervised pre-training of a reservoir (Dasgupta et al. 2015, section 4.1): intrinsic
// plasticity (intrinsic_plasticity.h) and time-constant adaptation (timescale_adaptation.h, an
// approximation of the SARN rule) over E epochs of overlapping windows of a recorded input
// (paper: 20 epochs of 1000 steps), after which a, b and tau are frozen (simply not adapted any
// more).
//
// Epoch e = 0..E-1 runs the window u[s_e, s_e + L) with s_e = round(e (T - L) / (E - 1)) (one window
// at 0 when E = 1). Each window starts from x = 0 (Reset); the first `washout` steps of a window
// only drive the state; IP and tau adaptation act on the remaining steps.
#include <Eigen/Dense>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/intrinsic_plasticity.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/timescale_adaptation.h"

namespace sarnwalk::reservoir {

struct PretrainParams {
  int epochs = 20;       // E (paper: 20)
  int window = 1000;     // L, steps per epoch (paper: 1000)
  int washout = 50;      // steps per window before adaptation starts
  bool ip = true;        // adapt a, b
  bool timescale = true; // adapt tau (AIS approximation)
  IpParams ip_params;
  TimescaleParams timescale_params;

  template <class V>
  void Visit(V& v) {
    v("epochs", epochs, {.unit = "", .lo = 1, .hi = 100000, .doc = "pre-training epochs E"});
    v("window", window, {.unit = "steps", .lo = 1, .hi = 100000000, .doc = "steps per epoch window"});
    v("washout", washout, {.unit = "steps", .lo = 0, .hi = 100000000,
                           .doc = "steps per window before adaptation"});
    v("ip", ip, {.unit = "", .doc = "adapt gains and offsets (intrinsic plasticity)"});
    v("timescale", timescale, {.unit = "", .doc = "adapt time constants (AIS approximation)"});
    v.Section("ip_rule", ip_params);
    v.Section("timescale_rule", timescale_params);
  }
};

struct PretrainReport {
  double kl_before = 0;        // mean over neurons of KL(p_r || IP target) on the first window, nats
  double kl_after = 0;         // the same on the frozen reservoir, same window, nats
  double ais_before = 0;       // mean Gaussian AIS over neurons, first window, initial tau, nats
  double ais_after = 0;        // the same after pre-training
  double tau_mean_before = 0;  // mean tau, steps
  double tau_mean_after = 0;
};

// pre-trains `reservoir` on `inputs` (T x K, one row per step); throws UserError if T < window or
// the columns do not match the reservoir's inputs. Leaves the reservoir Reset.
PretrainReport Pretrain(const PretrainParams& params, const Eigen::MatrixXd& inputs,
                        Reservoir& reservoir);

// runs `inputs` (T x K) through the reservoir from x = 0 and returns r (T x N); for diagnostics.
Eigen::MatrixXd CollectStates(Reservoir& reservoir, const Eigen::MatrixXd& inputs);

// mean over neurons of the KL divergence of the columns of `states` (T x N) to the IP target.
double MeanOutputKl(const IpParams& params, const Eigen::MatrixXd& states);
// mean over neurons of the Gaussian AIS of the columns of `states` (T x N), nats.
double MeanAis(const Eigen::MatrixXd& states);

}  // namespace sarnwalk::reservoir
