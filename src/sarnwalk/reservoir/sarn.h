#pragma once
// A SARN forward model in one object (Dasgupta et al. 2015, section 3): a reservoir (eq. 1-2) and
// an online RLS readout of its firing rates (eq. 3-6), z = W^out^T r. The forward model of a leg
// uses 1 input (the CTr motor signal), N = 30 and M = 3 outputs (one per gait); it is pre-trained
// with IP and tau adaptation (pretraining.h) on recorded input, frozen, and then its readout is
// trained online.
//
//   Sarn sarn(params);                       // draws the reservoir
//   Pretrain(pretrain, recorded_ctr, sarn.reservoir);
//   const auto& e = sarn.Train(u, target);   // one step + RLS update, a-priori error (M)
//   const auto& z = sarn.Predict(u);         // one step, prediction (M)
//
// Save and load with serialize.h.
#include <Eigen/Dense>

#include "sarnwalk/common/params.h"
#include "sarnwalk/reservoir/reservoir.h"
#include "sarnwalk/reservoir/rls.h"

namespace sarnwalk::reservoir {

struct SarnParams {
  ReservoirParams reservoir;  // N = 30, K = 1 by default
  RlsParams rls;
  int outputs = 3;  // M (paper: 3, one per gait)

  template <class V>
  void Visit(V& v) {
    v.Section("reservoir", reservoir);
    v.Section("rls", rls);
    v("outputs", outputs,
      {.unit = "", .lo = 1, .hi = 100000, .doc = "readout outputs M (one per gait)"});
  }
};

struct Sarn {
  // validates (UserError) and draws the reservoir; W^out = 0.
  explicit Sarn(const SarnParams& params = {});
  // from a loaded reservoir and readout (serialize.h).
  Sarn(const SarnParams& params, Reservoir reservoir, RlsReadout readout);

  // one reservoir step with input u (K = 1) and the prediction z(t+1) (M).
  const Eigen::VectorXd& Predict(double u);
  const Eigen::VectorXd& Predict(const Eigen::Ref<const Eigen::VectorXd>& u);
  // one reservoir step and one RLS update toward `target` (M); returns the a-priori error (M).
  const Eigen::VectorXd& Train(double u, const Eigen::Ref<const Eigen::VectorXd>& target);
  const Eigen::VectorXd& Train(const Eigen::Ref<const Eigen::VectorXd>& u,
                               const Eigen::Ref<const Eigen::VectorXd>& target);

  SarnParams params;
  Reservoir reservoir;
  RlsReadout readout;
};

}  // namespace sarnwalk::reservoir
