#include "sarnwalk/reservoir/reservoir.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/kernels.h"

namespace sarnwalk::reservoir {
namespace {

double SpectralRadius(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return 0.0;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(m, /*computeEigenvectors=*/false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

void CheckShape(const char* name, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols) {
    throw UserError(std::string("reservoir ") + name + " must be " + std::to_string(want_rows) +
                    " x " + std::to_string(want_cols) + ", got " + std::to_string(rows) + " x " +
                    std::to_string(cols));
  }
}

}  // namespace

void CheckReservoirParams(const ReservoirParams& params, const std::string& prefix) {
  ReservoirParams copy = params;
  Validate(copy, prefix);
  if (params.tau_min < params.dt) {
    throw UserError(prefix + "tau_min must be >= dt (" + FormatNumber(params.dt) + "), got " +
                    FormatNumber(params.tau_min));
  }
  if (params.tau_max < params.tau_min) {
    throw UserError(prefix + "tau_max must be >= tau_min (" + FormatNumber(params.tau_min) +
                    "), got " + FormatNumber(params.tau_max));
  }
  if (params.tau_init < params.tau_min || params.tau_init > params.tau_max) {
    throw UserError(prefix + "tau_init must be in [tau_min, tau_max] = [" +
                    FormatNumber(params.tau_min) + ", " + FormatNumber(params.tau_max) + "], got " +
                    FormatNumber(params.tau_init));
  }
}

Reservoir::Reservoir(const ReservoirParams& params) : params_(params) {
  CheckReservoirParams(params_);
  const int n = params_.units, k = params_.inputs;
  Rng rng(params_.seed);
  w_in_.resize(n, k);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) w_in_(i, j) = rng.Uniform(-params_.input_scaling, params_.input_scaling);
  }
  // the paper's variance g^2 / sqrt(p_c N), i.e. standard deviation g / (p_c N)^(1/4).
  const double sd = params_.g / std::pow(params_.connectivity * n, 0.25);
  w_rec_.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double c = rng.Uniform();
      const double w = rng.Normal(0.0, sd);
      if (c < params_.connectivity) w_rec_(i, j) = w;
    }
  }
  bias_.resize(n);
  for (int i = 0; i < n; ++i) bias_(i) = rng.Uniform(-params_.bias_scale, params_.bias_scale);
  if (params_.spectral_radius > 0.0) {
    const double rho = SpectralRadius(params_.g * w_rec_);
    if (!(rho > 0.0)) {
      throw UserError("reservoir.spectral_radius scaling needs a recurrent matrix with a non-zero "
                      "spectral radius; got 0 (raise units, connectivity or g, or set "
                      "spectral_radius = 0)");
    }
    w_rec_ *= params_.spectral_radius / rho;
  }
  a_.setOnes(n);
  b_.setZero(n);
  tau_.setConstant(n, params_.tau_init);
  Finish();
}

Reservoir::Reservoir(const ReservoirParams& params, const ReservoirWeights& w) : params_(params) {
  CheckReservoirParams(params_);
  const int n = params_.units, k = params_.inputs;
  CheckShape("w_in", w.w_in.rows(), w.w_in.cols(), n, k);
  CheckShape("w_rec", w.w_rec.rows(), w.w_rec.cols(), n, n);
  CheckShape("bias", w.bias.rows(), w.bias.cols(), n, 1);
  CheckShape("a", w.a.rows(), w.a.cols(), n, 1);
  CheckShape("b", w.b.rows(), w.b.cols(), n, 1);
  CheckShape("tau", w.tau.rows(), w.tau.cols(), n, 1);
  if (!w.w_in.allFinite() || !w.w_rec.allFinite() || !w.bias.allFinite() || !w.a.allFinite() ||
      !w.b.allFinite() || !w.tau.allFinite()) {
    throw UserError("reservoir weights must be finite numbers");
  }
  if ((w.a.array() <= 0.0).any()) throw UserError("reservoir gains a must be > 0");
  if ((w.tau.array() < params_.tau_min).any() || (w.tau.array() > params_.tau_max).any()) {
    throw UserError("reservoir tau must lie in [tau_min, tau_max] = [" +
                    FormatNumber(params_.tau_min) + ", " + FormatNumber(params_.tau_max) + "]");
  }
  w_in_ = w.w_in;
  w_rec_ = w.w_rec;
  bias_ = w.bias;
  a_ = w.a;
  b_ = w.b;
  tau_ = w.tau;
  Finish();
}

void Reservoir::Finish() {
  const int n = params_.units;
  w_eff_ = params_.g * w_rec_;
  csr_row_start_.assign(1, 0);
  csr_cols_.clear();
  csr_values_.clear();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (w_eff_(i, j) != 0.0) {
        csr_cols_.push_back(j);
        csr_values_.push_back(w_eff_(i, j));
      }
    }
    csr_row_start_.push_back(static_cast<std::int32_t>(csr_cols_.size()));
  }
  leak_.resize(n);
  for (int i = 0; i < n; ++i) leak_(i) = params_.dt / tau_(i);
  x_.setZero(n);
  r_.setZero(n);
  pre_.setZero(n);
  Reset();
}

const Eigen::VectorXd& Reservoir::Step(double u) {
  assert(params_.inputs == 1);
  kernels::CsrMatVec(csr_row_start_.data(), csr_cols_.data(), csr_values_.data(), r_.data(),
                     pre_.data(), params_.units);
  pre_.noalias() += w_in_.col(0) * u;
  pre_ += bias_;
  LeakAndActivate();
  return r_;
}

const Eigen::VectorXd& Reservoir::Step(const Eigen::Ref<const Eigen::VectorXd>& u) {
  assert(u.size() == params_.inputs);
  kernels::CsrMatVec(csr_row_start_.data(), csr_cols_.data(), csr_values_.data(), r_.data(),
                     pre_.data(), params_.units);
  pre_.noalias() += w_in_ * u;
  pre_ += bias_;
  LeakAndActivate();
  return r_;
}

void Reservoir::LeakAndActivate() {
  kernels::LeakyTanh(pre_.data(), leak_.data(), a_.data(), b_.data(), x_.data(), r_.data(),
                     params_.units);
}

void Reservoir::Reset() {
  x_.setZero();
  for (Eigen::Index i = 0; i < x_.size(); ++i) r_(i) = std::tanh(b_(i));
}

ReservoirWeights Reservoir::weights() const { return {w_in_, w_rec_, bias_, a_, b_, tau_}; }

void Reservoir::SetTau(int i, double tau) {
  assert(i >= 0 && i < params_.units);
  tau_(i) = std::clamp(tau, params_.tau_min, params_.tau_max);
  leak_(i) = params_.dt / tau_(i);
}

void Reservoir::SetState(const Eigen::VectorXd& x, const Eigen::VectorXd& r) {
  assert(x.size() == params_.units && r.size() == params_.units);
  x_ = x;
  r_ = r;
}

double Reservoir::EffectiveSpectralRadius() const { return SpectralRadius(w_eff_); }

}  // namespace sarnwalk::reservoir
