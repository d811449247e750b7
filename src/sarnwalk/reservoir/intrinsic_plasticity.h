#pragma once
// Intrinsic plasticity (IP): unsupervised adaptation of the gain a_i and offset b_i of each
// neuron's transfer function r = tanh(a x + b) (Dasgupta et al. 2015, eq. 2 and Fig. 3c) so that
// the distribution of r approaches a target density f. Per sample, gradient descent on
// KL(p_r || f) gives (the derivation of Triesch 2005, here for tanh):
//
//   delta b = eta [ g''(u)/g'(u) + (ln f)'(r) g'(u) ]       with u = a x + b, g = tanh:
//           = eta [ -2 r + (ln f)'(r) (1 - r^2) ]
//   delta a = eta / a + x delta b
//
// Targets:
//  * "exponential" (default; the maximum-entropy, exponential-like output of the paper's Fig. 3c):
//    an exponential density of s = (1 + r) / 2 in (0, 1) with mean `exp_mean`, i.e. Triesch's
//    exponential target applied to tanh = 2 logistic(2u) - 1. (ln f)'(r) = -1 / (2 exp_mean):
//      delta b = -eta [ 2 r + (1 - r^2) / (2 exp_mean) ].
//    The generalised (Weibull) target of the SARN papers is not published in available sources;
//    this is its k = 1 special case.
//  * "gaussian" (Schrauwen et al. 2008): N(gauss_mean, gauss_sigma^2) on r:
//      delta b = -eta [ 2 r + (r - mu)(1 - r^2) / sigma^2 ].
//
// x is the membrane potential of eq. 1 (the exact net input of tanh in this leak-on-membrane form).
#include <Eigen/Dense>
#include <string>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/reservoir.h"

namespace sarnwalk::reservoir {

struct IpParams {
  std::string target = "exponential";  // "exponential" or "gaussian"
  double eta = 5e-4;                   // learning rate per step (ReservoirPy default 5e-4)
  double exp_mean = 0.2;               // mean of (1 + r) / 2 under the exponential target, (0, 1)
  double gauss_mean = 0.0;             // mean of r under the Gaussian target
  double gauss_sigma = 0.2;            // std of r under the Gaussian target
  double a_min = 1e-3;                 // gains are kept >= a_min

  template <class V>
  void Visit(V& v) {
    v("target", target,
      {.unit = "", .doc = "target output distribution", .choices = {"exponential", "gaussian"}});
    v("eta", eta, {.unit = "", .lo = 0.0, .hi = 1.0, .doc = "IP learning rate per step"});
    v("exp_mean", exp_mean,
      {.unit = "",
       .lo = 0.0,
       .hi = 1.0,
       .lo_open = true,
       .hi_open = true,
       .doc = "mean of (1+r)/2 under the exponential target"});
    v("gauss_mean", gauss_mean,
      {.unit = "",
       .lo = -1.0,
       .hi = 1.0,
       .lo_open = true,
       .hi_open = true,
       .doc = "mean of r under the Gaussian target"});
    v("gauss_sigma", gauss_sigma,
      {.unit = "",
       .lo = 0.0,
       .hi = 10.0,
       .lo_open = true,
       .doc = "std of r under the Gaussian target"});
    v("a_min", a_min,
      {.unit = "", .lo = 0.0, .hi = 1.0, .lo_open = true, .doc = "lower bound of the gains a"});
  }
};

// one IP update of a and b of every neuron from the reservoir's current x and r (call after Step).
// Throws nothing; params are checked by CheckIpParams.
void IpStep(const IpParams& params, Reservoir& reservoir);

// throws UserError for a bad field.
void CheckIpParams(const IpParams& params, const std::string& prefix = "");

// the target density of r in (-1, 1) (per unit of r).
double IpTargetDensity(const IpParams& params, double r);

// KL(p || f) in nats between the histogram p of `samples` (values of r in [-1, 1]; `bins` equal
// bins) and the IP target f, approximated bin by bin: sum_k p_k ln(p_k / (f(c_k) width)).
double OutputKlDivergence(const IpParams& params, const Eigen::Ref<const Eigen::VectorXd>& samples,
                          int bins = 40);

}  // namespace sarnwalk::reservoir
