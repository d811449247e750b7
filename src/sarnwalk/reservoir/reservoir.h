#pragma once
// The self-adaptive reservoir network (SARN) of Dasgupta et al. 2015, section 3, eq. 1-2:
//
//   x_i(t+1) = (1 - dt/tau_i) x_i(t) + (dt/tau_i) ( g sum_j W^rec_ij r_j(t) + sum_k W^in_ik u_k(t) + B_i )
//   r_i(t)   = tanh(a_i x_i(t) + b_i)                                                         (eq. 2)
//
// x is the membrane potential (N), r the firing rate (N), u the input (K; the forward model uses
// K = 1, the CTr motor signal), tau_i the per-neuron time constant (leak dt/tau_i in (0, 1]),
// a_i, b_i the gain and offset of the transfer function (adapted by intrinsic plasticity,
// intrinsic_plasticity.h) and B_i a fixed random bias.
//
// Weights, as the paper states them (section 3):
//   W^in_ik ~ U[-input_scaling, input_scaling]          (paper: U[-0.1, 0.1])
//   W^rec_ij = 0 with probability 1 - p_c, else ~ N(0, g^2 / sqrt(p_c N))   (paper: p_c = 0.2)
//   and eq. 1 multiplies W^rec by g once more (g = 0.95).
// Taken literally, g enters twice and the variance is divided by sqrt(p_c N) (FORCE, Sussillo &
// Abbott 2009, uses g^2 / (p_c N)); the effective recurrent matrix g W^rec then has a spectral
// radius of about g^2 (p_c N)^(1/4), e.g. 1.41 at N = 30. This code follows the text as written
// when spectral_radius = 0 (the default). With spectral_radius > 0, W^rec is rescaled after the draw
// so that the effective matrix g W^rec has exactly that spectral radius (the usual ESN scaling; the
// benchmarks of benchmarks.h use it).
//
// One Step(u) maps (x(t), r(t), u(t)) to (x(t+1), r(t+1)) and returns r(t+1); nothing allocates.
// g W^rec is kept in compressed sparse rows (only the about p_c N^2 non-zero weights), and the
// recurrent sum of eq. 1 is taken over the non-zero j of row i in ascending j
// (kernels::CsrMatVec), then the input term and B_i are added: the same bits on every x86-64 CPU.
// Everything random comes from one Rng seeded with `seed`, drawn in a fixed order (W^in row-major,
// then W^rec row-major with one uniform for the connection and one normal for each weight, then B),
// so a seed gives the same reservoir on every platform.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "sarnwalk/common/params.h"

namespace sarnwalk::reservoir {

struct ReservoirParams {
  int units = 30;                 // N, number of reservoir neurons (paper: 30)
  int inputs = 1;                 // K, input dimension (forward model: 1, the CTr motor signal)
  double g = 0.95;                // recurrent gain of eq. 1 (paper: 0.95)
  double connectivity = 0.2;      // p_c, probability of a recurrent connection (paper: 0.2)
  double spectral_radius = 0.0;   // 0 = paper's variance scaling; > 0 = rescale g W^rec to this
  double input_scaling = 0.1;     // W^in ~ U[-s, s] (paper: 0.1)
  double bias_scale = 0.1;        // B_i ~ U[-s, s] (paper: unspecified)
  double dt = 1.0;                // step size of eq. 1, in control steps
  double tau_init = 10.0;         // initial tau_i, steps (10: leak 0.1, as in the group's AMOSII code)
  double tau_min = 1.0;           // lower bound of tau_i for adaptation, steps (>= dt)
  double tau_max = 50.0;          // upper bound of tau_i for adaptation, steps
  std::uint64_t seed = 1;         // seed of the weight draw

  template <class V>
  void Visit(V& v) {
    v("units", units, {.unit = "", .lo = 1, .hi = 100000, .doc = "number of reservoir neurons N"});
    v("inputs", inputs, {.unit = "", .lo = 1, .hi = 100000, .doc = "input dimension K"});
    v("g", g, {.unit = "", .lo = 0.0, .hi = 100.0, .doc = "recurrent gain g of eq. 1"});
    v("connectivity", connectivity,
      {.unit = "", .lo = 0.0, .hi = 1.0, .lo_open = true, .doc = "recurrent connection probability p_c"});
    v("spectral_radius", spectral_radius,
      {.unit = "", .lo = 0.0, .hi = 100.0,
       .doc = "0 = paper's variance g^2/sqrt(p_c N); > 0 = spectral radius of g W_rec"});
    v("input_scaling", input_scaling, {.unit = "", .lo = 0.0, .hi = 1000.0, .doc = "W_in ~ U[-s, s]"});
    v("bias_scale", bias_scale, {.unit = "", .lo = 0.0, .hi = 1000.0, .doc = "bias B_i ~ U[-s, s]"});
    v("dt", dt, {.unit = "steps", .lo = 0.0, .hi = 1e6, .lo_open = true, .doc = "step size of eq. 1"});
    v("tau_init", tau_init, {.unit = "steps", .lo = 0.0, .hi = 1e6, .lo_open = true,
                             .doc = "initial time constant tau_i"});
    v("tau_min", tau_min, {.unit = "steps", .lo = 0.0, .hi = 1e6, .lo_open = true,
                           .doc = "lower bound of tau_i (>= dt)"});
    v("tau_max", tau_max, {.unit = "steps", .lo = 0.0, .hi = 1e6, .lo_open = true,
                           .doc = "upper bound of tau_i"});
    v("seed", seed, {.unit = "", .doc = "seed of the random weights"});
  }
};

// checks every field and the cross-field rule dt <= tau_min <= tau_init <= tau_max; throws
// UserError ("reservoir.units must be in [1, 100000], got 0"). `prefix` names the section.
void CheckReservoirParams(const ReservoirParams& params, const std::string& prefix = "");

// everything a trained reservoir is made of (for save/load and tests).
struct ReservoirWeights {
  Eigen::MatrixXd w_in;   // input weights (N x K)
  Eigen::MatrixXd w_rec;  // recurrent weights before the factor g of eq. 1 (N x N)
  Eigen::VectorXd bias;   // B (N)
  Eigen::VectorXd a;      // transfer gains (N)
  Eigen::VectorXd b;      // transfer offsets (N)
  Eigen::VectorXd tau;    // time constants (N), steps
};

class Reservoir {
 public:
  // validates params (UserError) and draws the weights from params.seed; a = 1, b = 0,
  // tau = tau_init, x = 0.
  explicit Reservoir(const ReservoirParams& params = {});
  // a reservoir with given weights (from a file); throws UserError on mismatched shapes,
  // non-finite values, a <= 0 or tau outside [tau_min, tau_max].
  Reservoir(const ReservoirParams& params, const ReservoirWeights& weights);

  // one step of eq. 1-2 with a scalar input (K must be 1); returns r(t+1) (N).
  const Eigen::VectorXd& Step(double u);
  // one step with an input vector (K).
  const Eigen::VectorXd& Step(const Eigen::Ref<const Eigen::VectorXd>& u);
  // x = 0, r = tanh(b); weights, a, b and tau are kept.
  void Reset();

  const ReservoirParams& params() const { return params_; }
  int units() const { return params_.units; }
  int inputs() const { return params_.inputs; }
  const Eigen::MatrixXd& w_in() const { return w_in_; }    // (N x K)
  const Eigen::MatrixXd& w_rec() const { return w_rec_; }  // (N x N), without g
  const Eigen::VectorXd& bias() const { return bias_; }    // B (N)
  const Eigen::VectorXd& a() const { return a_; }          // gains (N)
  const Eigen::VectorXd& b() const { return b_; }          // offsets (N)
  const Eigen::VectorXd& tau() const { return tau_; }      // time constants (N), steps
  const Eigen::VectorXd& leak() const { return leak_; }    // dt / tau (N), in (0, 1]
  const Eigen::VectorXd& x() const { return x_; }          // membrane potentials (N)
  const Eigen::VectorXd& r() const { return r_; }          // firing rates (N)
  ReservoirWeights weights() const;

  // for intrinsic plasticity: gains and offsets may be changed between steps (a > 0).
  Eigen::VectorXd& mutable_a() { return a_; }
  Eigen::VectorXd& mutable_b() { return b_; }
  // sets tau_i (clipped to [tau_min, tau_max]) and its leak.
  void SetTau(int i, double tau);
  // sets the state (N each); r must equal tanh(a x + b) for a consistent state.
  void SetState(const Eigen::VectorXd& x, const Eigen::VectorXd& r);

  // spectral radius of the effective recurrent matrix g W^rec.
  double EffectiveSpectralRadius() const;

 private:
  void Finish();
  void LeakAndActivate();  // x += leak (pre - x), r = tanh(a x + b) (kernels::LeakyTanh)

  ReservoirParams params_;
  Eigen::MatrixXd w_in_, w_rec_, w_eff_;  // (N x K), (N x N), g W^rec (N x N)
  Eigen::VectorXd bias_, a_, b_, tau_, leak_;
  Eigen::VectorXd x_, r_, pre_;  // state (N), state (N), scratch (N)
  // g W^rec in compressed sparse rows: row i is values / cols [row_start[i], row_start[i + 1]).
  std::vector<std::int32_t> csr_row_start_;  // (N + 1)
  std::vector<std::int32_t> csr_cols_;       // column j of each non-zero (nnz)
  std::vector<double> csr_values_;           // g W^rec_ij of each non-zero (nnz)
};

}  // namespace sarnwalk::reservoir
