#include "sarnwalk/reservoir/rls.h"

#include <cassert>
#include <cmath>
#include <string>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {

RlsReadout::RlsReadout(int inputs, int outputs, const RlsParams& params) : params_(params) {
  if (inputs < 1) throw UserError("RLS readout inputs must be >= 1, got " + std::to_string(inputs));
  if (outputs < 1) {
    throw UserError("RLS readout outputs must be >= 1, got " + std::to_string(outputs));
  }
  Validate(params_, "rls.");
  w_out_.resize(inputs, outputs);
  p_.resize(inputs, inputs);
  pr_.resize(inputs);
  k_.resize(inputs);
  e_.resize(outputs);
  z_.resize(outputs);
  p_trace_max_ = params_.p_trace_limit * inputs / params_.delta;
  Reset();
}

void RlsReadout::Reset() {
  w_out_.setZero();
  p_.setIdentity();
  p_ /= params_.delta;
  pr_.setZero();
  k_.setZero();
  e_.setZero();
  updates_ = 0;
  status_ = RlsStatus::kOk;
  reason_ = "";
}

void RlsReadout::Fail(const char* reason) {
  status_ = RlsStatus::kDiverged;
  reason_ = reason;
}

const Eigen::VectorXd& RlsReadout::Update(const Eigen::Ref<const Eigen::VectorXd>& r,
                                          const Eigen::Ref<const Eigen::VectorXd>& target) {
  assert(r.size() == w_out_.rows() && target.size() == w_out_.cols());
  e_.noalias() = w_out_.transpose() * r;
  e_ -= target;
  if (status_ != RlsStatus::kOk) return e_;
  if (!e_.allFinite()) {
    Fail(r.allFinite() && target.allFinite() ? "a-priori error not finite"
                                             : "features or target not finite");
    return e_;
  }
  const double lambda = params_.forgetting;
  pr_.noalias() = p_ * r;
  const double denom = lambda + r.dot(pr_);
  if (!std::isfinite(denom) || !(denom > 0.0)) {
    Fail("lambda + r^T P r not positive and finite: P lost positive definiteness");
    return e_;
  }
  k_ = pr_ / denom;
  w_out_.noalias() -= k_ * e_.transpose();
  // P <- (P - k (P r)^T) / lambda, fused column by column; the division by lambda is skipped when
  // it would lift trace(P) above the bound (trace of the new P computed first, O(N)).
  const double new_trace = p_.trace() - k_.dot(pr_);
  const double scale = lambda < 1.0 && new_trace <= lambda * p_trace_max_ ? 1.0 / lambda : 1.0;
  const Eigen::Index n = p_.rows();
  if (scale == 1.0) {
    for (Eigen::Index j = 0; j < n; ++j) p_.col(j) -= pr_(j) * k_;
  } else {
    for (Eigen::Index j = 0; j < n; ++j) p_.col(j) = scale * (p_.col(j) - pr_(j) * k_);
  }
  ++updates_;
  if (updates_ % params_.resymmetrize_every == 0) {
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = j + 1; i < n; ++i) p_(i, j) = p_(j, i) = 0.5 * (p_(i, j) + p_(j, i));
    }
    if (!p_.allFinite() || (p_.diagonal().array() <= 0.0).any()) {
      Fail("P not finite or lost positive diagonal");
      return e_;
    }
  }
  if (!w_out_.allFinite()) Fail("readout weights not finite");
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
  if (p.rows() != p_.rows() || p.cols() != p_.cols()) {
    throw UserError("RLS P must be " + std::to_string(p_.rows()) + " x " +
                    std::to_string(p_.cols()) + ", got " + std::to_string(p.rows()) + " x " +
                    std::to_string(p.cols()));
  }
  if (!w_out.allFinite() || !p.allFinite()) throw UserError("RLS w_out and P must be finite");
  if (updates < 0) throw UserError("RLS update count must be >= 0");
  w_out_ = w_out;
  p_ = p;
  updates_ = updates;
  status_ = RlsStatus::kOk;
  reason_ = "";
}

}  // namespace sarnwalk::reservoir
