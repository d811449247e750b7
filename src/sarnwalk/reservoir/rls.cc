#include "sarnwalk/reservoir/rls.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "sarnwalk/common/error.h"
#include "sarnwalk/reservoir/kernels.h"

namespace sarnwalk::reservoir {

RlsReadout::RlsReadout(int inputs, int outputs, const RlsParams& params) : params_(params) {
  if (inputs < 1) throw UserError("RLS readout inputs must be >= 1, got " + std::to_string(inputs));
  if (outputs < 1) {
    throw UserError("RLS readout outputs must be >= 1, got " + std::to_string(outputs));
  }
  Validate(params_, "rls.");
  ld_ = kernels::PaddedRows(inputs);
  w_out_.resize(inputs, outputs);
  p_.assign(static_cast<std::size_t>(ld_) * inputs, 0.0);
  pr_.assign(ld_, 0.0);
  g_.assign(ld_, 0.0);
  e_.resize(outputs);
  z_.resize(outputs);
  p_trace_max_ = params_.p_trace_limit * inputs / params_.delta;
  Reset();
}

void RlsReadout::Reset() {
  const int n = inputs();
  w_out_.setZero();
  std::fill(p_.begin(), p_.end(), 0.0);
  for (int i = 0; i < n; ++i) p_[static_cast<std::size_t>(i) * ld_ + i] = 1.0 / params_.delta;
  std::fill(pr_.begin(), pr_.end(), 0.0);
  std::fill(g_.begin(), g_.end(), 0.0);
  e_.setZero();
  p_pending_ = false;
  pending_scale_ = 1.0;
  updates_ = 0;
  status_ = RlsStatus::kOk;
  reason_ = "";
}

Eigen::MatrixXd RlsReadout::p_matrix() const {
  const int n = inputs();
  kernels::AlignedVector<double> p = p_;
  if (p_pending_) kernels::SymRank1Downdate(p.data(), g_.data(), pending_scale_, n, ld_);
  return Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(p.data(), n, n,
                                                                     Eigen::OuterStride<>(ld_));
}

void RlsReadout::Fail(const char* reason) {
  status_ = RlsStatus::kDiverged;
  reason_ = reason;
}

const Eigen::VectorXd& RlsReadout::Update(const Eigen::Ref<const Eigen::VectorXd>& r,
                                          const Eigen::Ref<const Eigen::VectorXd>& target) {
  assert(r.size() == w_out_.rows() && target.size() == w_out_.cols());
  const int n = inputs(), m = outputs();
  const double* rp = r.data();
  for (int o = 0; o < m; ++o) e_(o) = kernels::Dot(w_out_.col(o).data(), rp, n) - target(o);
  if (status_ != RlsStatus::kOk) return e_;
  if (!kernels::AllFinite(e_.data(), m)) {
    Fail(kernels::AllFinite(rp, n) && target.allFinite() ? "a-priori error not finite"
                                                         : "features or target not finite");
    return e_;
  }
  const double lambda = params_.forgetting;
  if (p_pending_) {  // the previous step's downdate of P, fused with P r
    kernels::DowndateMatVec(p_.data(), g_.data(), pending_scale_, rp, pr_.data(), n, ld_);
    p_pending_ = false;
  } else {
    kernels::SymMatVec(p_.data(), rp, pr_.data(), n, ld_);
  }
  const double denom = lambda + kernels::Dot(rp, pr_.data(), n);
  if (!std::isfinite(denom) || !(denom > 0.0)) {
    Fail("lambda + r^T P r not positive and finite: P lost positive definiteness");
    return e_;
  }
  // g = P r c, k = g c with c = 1 / sqrt(denom); W <- W - k e^T.
  const double c = 1.0 / std::sqrt(denom);
  kernels::GainAndWeights(pr_.data(), c, e_.data(), m, w_out_.data(), g_.data(), n);
  // P <- (P - g g^T) / lambda; the division by lambda is skipped when it would lift trace(P)
  // above the bound (trace of the new P computed first, O(N)). The downdate itself is applied
  // with the next step's P r (or by p_matrix()).
  const double new_trace =
      kernels::Trace(p_.data(), n, ld_) - kernels::Dot(g_.data(), g_.data(), n);
  pending_scale_ = lambda < 1.0 && new_trace <= lambda * p_trace_max_ ? 1.0 / lambda : 1.0;
  p_pending_ = true;
  ++updates_;
  if (updates_ % params_.resymmetrize_every == 0) {
    bool diagonal_positive = true;
    for (int i = 0; i < n; ++i) {
      diagonal_positive &= p_[static_cast<std::size_t>(i) * ld_ + i] > 0.0;
    }
    if (!kernels::AllFinite(p_.data(), static_cast<int>(p_.size())) || !diagonal_positive) {
      Fail("P not finite or lost positive diagonal");
      return e_;
    }
  }
  if (!kernels::AllFinite(w_out_.data(), n * m)) Fail("readout weights not finite");
  return e_;
}

const Eigen::VectorXd& RlsReadout::Predict(const Eigen::Ref<const Eigen::VectorXd>& r) {
  assert(r.size() == w_out_.rows());
  z_.noalias() = w_out_.transpose() * r;
  return z_;
}

void RlsReadout::Predict(const Eigen::Ref<const Eigen::VectorXd>& r,
                         Eigen::Ref<Eigen::VectorXd> out) const {
  assert(r.size() == w_out_.rows() && out.size() == w_out_.cols());
  out.noalias() = w_out_.transpose() * r;
}

void RlsReadout::SetState(const Eigen::MatrixXd& w_out, const Eigen::MatrixXd& p,
                          long long updates) {
  if (w_out.rows() != w_out_.rows() || w_out.cols() != w_out_.cols()) {
    throw UserError("RLS w_out must be " + std::to_string(w_out_.rows()) + " x " +
                    std::to_string(w_out_.cols()) + ", got " + std::to_string(w_out.rows()) +
                    " x " + std::to_string(w_out.cols()));
  }
  const int n = inputs();
  if (p.rows() != n || p.cols() != n) {
    throw UserError("RLS P must be " + std::to_string(n) + " x " + std::to_string(n) + ", got " +
                    std::to_string(p.rows()) + " x " + std::to_string(p.cols()));
  }
  if (!w_out.allFinite() || !p.allFinite()) throw UserError("RLS w_out and P must be finite");
  if (updates < 0) throw UserError("RLS update count must be >= 0");
  w_out_ = w_out;
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>(p_.data(), n, n, Eigen::OuterStride<>(ld_)) =
      0.5 * (p + p.transpose());
  p_pending_ = false;
  updates_ = updates;
  status_ = RlsStatus::kOk;
  reason_ = "";
}

}  // namespace sarnwalk::reservoir
