#pragma once
// Online recursive-least-squares readout (Dasgupta et al. 2015, eq. 3-6; FORCE formulation of
// Sussillo & Abbott 2009), with an optional forgetting factor lambda (Waegeman et al. 2012; the
// paper's equations are lambda = 1):
//
//   z(t)     = W^out(t-1)^T r(t)                                       (eq. 3, M outputs)
//   e(t)     = W^out(t-1)^T r(t) - d(t)                                 (eq. 4, a-priori error, M)
//   k(t)     = P(t-1) r(t) / (lambda + r(t)^T P(t-1) r(t))               (gain, N)
//   W^out(t) = W^out(t-1) - k(t) e(t)^T           (eq. 5; k(t) = P(t) r(t) for lambda = 1)
//   P(t)     = ( P(t-1) - k(t) r(t)^T P(t-1) ) / lambda                  (eq. 6)
//   P(0)     = I / delta_c,   W^out(0) = 0                               (section 3, in the text)
//
// With lambda = 1, W^out(T) is exactly the ridge-regression solution of all samples so far with
// regularization delta_c (ridge.h): argmin_W sum_t |W^T r(t) - d(t)|^2 + delta_c |W|^2.
//
// The M outputs share one P (it depends on r only), so a step costs one N x N product and one
// rank-1 update whatever M is. Since k r^T P = (P r)(P r)^T / (lambda + r^T P r), eq. 6 is computed
// as the symmetric rank-1 downdate
//   g(t) = P(t-1) r(t) / sqrt(lambda + r^T P r),   k(t) = g(t) / sqrt(lambda + r^T P r),
//   P(t) = ( P(t-1) - g(t) g(t)^T ) / lambda,
// which keeps P exactly (bitwise) symmetric: no re-symmetrization is needed. The downdate of step
// t is applied in the same sweep over P as P(t) r(t+1) of the next step (p_matrix() applies it to
// its copy), so one step reads and writes P once. The loops are in kernels.h (fixed summation
// order, the same bits on every x86-64 CPU).
//
// Guards (numerical trouble is a status with a reason, never a silent NaN; docs/style.md): P stays
// symmetric and is checked (finite, positive diagonal) every `resymmetrize_every` updates; for
// lambda < 1 the division by lambda is skipped whenever it would raise trace(P) above p_trace_limit
// * trace(P(0)) (bounded-covariance forgetting: on poorly exciting input P would otherwise grow as
// lambda^-t in the unexcited directions); a non-finite input, gain, error or weight, or r^T P r +
// lambda <= 0, sets status kDiverged with a reason and freezes the readout (Update then only
// returns the a-priori error). Never a silent NaN. Nothing allocates in Update or Predict.
#include <Eigen/Dense>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/kernels.h"

namespace sarnwalk::reservoir {

struct RlsParams {
  double delta = 1e-4;           // delta_c: P(0) = I / delta_c (AMOSII code: 1e-4)
  double forgetting = 1.0;       // lambda in (0, 1] (paper: 1; AMOSII code: 0.99)
  int resymmetrize_every = 100;  // updates between checks of P (finite, positive diagonal)
  double p_trace_limit = 1.0;    // trace(P) <= this * trace(P(0)) under forgetting

  template <class V>
  void Visit(V& v) {
    v("delta", delta,
      {.unit = "", .lo = 0.0, .hi = 1e12, .lo_open = true, .doc = "P(0) = I / delta"});
    v("forgetting", forgetting,
      {.unit = "",
       .lo = 0.0,
       .hi = 1.0,
       .lo_open = true,
       .doc = "forgetting factor lambda (1 = none)"});
    v("resymmetrize_every", resymmetrize_every,
      {.unit = "",
       .lo = 1,
       .hi = 1000000000,
       .doc = "updates between checks of P (finite, positive diagonal)"});
    v("p_trace_limit", p_trace_limit,
      {.unit = "", .lo = 1.0, .hi = 1e12, .doc = "bound of trace(P) relative to trace(P(0))"});
  }
};

enum class RlsStatus { kOk, kDiverged, kCount };

class RlsReadout {
 public:
  // inputs N (features), outputs M; throws UserError for N < 1, M < 1 or bad params.
  RlsReadout(int inputs, int outputs, const RlsParams& params = {});

  // one RLS step with features r (N) and target d (M); returns the a-priori error e(t) (M).
  const Eigen::VectorXd& Update(const Eigen::Ref<const Eigen::VectorXd>& r,
                                const Eigen::Ref<const Eigen::VectorXd>& target);
  // z = W^T r (M), into a preallocated buffer; returns it.
  const Eigen::VectorXd& Predict(const Eigen::Ref<const Eigen::VectorXd>& r);
  // the same, into `out` (M).
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> out) const;
  // W = 0, P = I / delta, status ok.
  void Reset();

  int inputs() const { return static_cast<int>(w_out_.rows()); }
  int outputs() const { return static_cast<int>(w_out_.cols()); }
  const RlsParams& params() const { return params_; }
  const Eigen::MatrixXd& weights() const { return w_out_; }  // W^out (N x M)
  Eigen::MatrixXd p_matrix() const;                          // P (N x N), a copy
  long long updates() const { return updates_; }             // Update calls since Reset
  RlsStatus status() const { return status_; }
  bool diverged() const { return status_ != RlsStatus::kOk; }
  const char* reason() const { return reason_; }  // "" when ok

  // restores a saved readout (shapes checked with UserError, values must be finite); P is
  // symmetrized, P <- (P + P^T) / 2 (a no-op for a P saved by this class).
  void SetState(const Eigen::MatrixXd& w_out, const Eigen::MatrixXd& p, long long updates);

 private:
  void Fail(const char* reason);

  RlsParams params_;
  int ld_ = 0;                         // leading dimension of P: kernels::PaddedRows(N)
  Eigen::MatrixXd w_out_;              // (N x M)
  kernels::AlignedVector<double> p_;   // P, column-major, ld x N (rows N..ld-1 zero)
  kernels::AlignedVector<double> pr_;  // P r scratch (ld, entries N..ld-1 zero)
  kernels::AlignedVector<double> g_;   // P r / sqrt(lambda + r^T P r) scratch (ld, N..ld-1 zero)
  Eigen::VectorXd e_;                  // a-priori error (M)
  Eigen::VectorXd z_;                  // prediction buffer (M)
  bool p_pending_ = false;             // P - g g^T (times pending_scale_) not yet applied to p_
  double pending_scale_ = 1.0;         // 1 or 1 / lambda
  double p_trace_max_ = 0;             // absolute bound on trace(P)
  long long updates_ = 0;
  RlsStatus status_ = RlsStatus::kOk;
  const char* reason_ = "";
};

}  // namespace sarnwalk::reservoir
