#include "sarnwalk/reservoir/pretraining.h"

#include <cmath>
#include <string>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {

Eigen::MatrixXd CollectStates(Reservoir& reservoir, const Eigen::MatrixXd& inputs) {
  if (inputs.cols() != reservoir.inputs()) {
    throw UserError("inputs have " + std::to_string(inputs.cols()) + " columns, the reservoir has " +
                    std::to_string(reservoir.inputs()) + " inputs");
  }
  Eigen::MatrixXd states(inputs.rows(), reservoir.units());
  reservoir.Reset();
  Eigen::VectorXd u(inputs.cols());
  for (Eigen::Index t = 0; t < inputs.rows(); ++t) {
    u = inputs.row(t).transpose();
    states.row(t) = reservoir.Step(u).transpose();
  }
  reservoir.Reset();
  return states;
}

double MeanOutputKl(const IpParams& params, const Eigen::MatrixXd& states) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < states.cols(); ++i) sum += OutputKlDivergence(params, states.col(i));
  return states.cols() ? sum / states.cols() : 0.0;
}

double MeanAis(const Eigen::MatrixXd& states) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < states.cols(); ++i) sum += GaussianAis(states.col(i));
  return states.cols() ? sum / states.cols() : 0.0;
}

PretrainReport Pretrain(const PretrainParams& params, const Eigen::MatrixXd& inputs,
                        Reservoir& reservoir) {
  PretrainParams checked = params;
  Validate(checked, "pretrain.");
  const Eigen::Index total = inputs.rows(), len = params.window;
  if (inputs.cols() != reservoir.inputs()) {
    throw UserError("pre-training inputs have " + std::to_string(inputs.cols()) +
                    " columns, the reservoir has " + std::to_string(reservoir.inputs()) + " inputs");
  }
  if (total < len) {
    throw UserError("pre-training needs at least pretrain.window = " + std::to_string(len) +
                    " input steps, got " + std::to_string(total));
  }
  if (params.washout >= params.window) {
    throw UserError("pretrain.washout must be < pretrain.window (" + std::to_string(len) +
                    "), got " + std::to_string(params.washout));
  }
  PretrainReport report;
  const Eigen::MatrixXd probe = inputs.topRows(len);
  {
    const Eigen::MatrixXd s = CollectStates(reservoir, probe).bottomRows(len - params.washout);
    report.kl_before = MeanOutputKl(params.ip_params, s);
    report.ais_before = MeanAis(s);
    report.tau_mean_before = reservoir.tau().mean();
  }
  TimescaleAdapter adapter(params.timescale_params, reservoir.units());
  Eigen::VectorXd u(inputs.cols());
  for (int e = 0; e < params.epochs; ++e) {
    const Eigen::Index start =
        params.epochs == 1
            ? 0
            : static_cast<Eigen::Index>(std::llround(static_cast<double>(e) * (total - len) /
                                                     (params.epochs - 1)));
    reservoir.Reset();
    adapter.StartWindow();
    for (Eigen::Index t = 0; t < len; ++t) {
      u = inputs.row(start + t).transpose();
      reservoir.Step(u);
      if (t < params.washout) continue;
      if (params.ip) IpStep(params.ip_params, reservoir);
      if (params.timescale) adapter.Observe(reservoir);
    }
  }
  reservoir.Reset();
  {
    const Eigen::MatrixXd s = CollectStates(reservoir, probe).bottomRows(len - params.washout);
    report.kl_after = MeanOutputKl(params.ip_params, s);
    report.ais_after = MeanAis(s);
    report.tau_mean_after = reservoir.tau().mean();
  }
  return report;
}

}  // namespace sarnwalk::reservoir
