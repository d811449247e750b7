#include "sarnwalk/reservoir/ridge.h"

#include <string>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {
namespace {

Eigen::MatrixXd SolveNormal(Eigen::MatrixXd a, const Eigen::MatrixXd& rhs, double reg) {
  if (!(reg >= 0.0)) throw UserError("ridge regularization must be >= 0, got " + FormatNumber(reg));
  a.diagonal().array() += reg;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
  const Eigen::VectorXd d = ldlt.vectorD();
  const bool singular = d.size() > 0 && !(d.minCoeff() > 1e-14 * d.cwiseAbs().maxCoeff());
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || singular) {
    throw UserError("ridge regression: the normal matrix is singular or indefinite; raise the "
                    "regularization (got " + FormatNumber(reg) + ")");
  }
  Eigen::MatrixXd w = ldlt.solve(rhs);
  if (!w.allFinite()) {
    throw UserError("ridge regression: solution not finite; raise the regularization (got " +
                    FormatNumber(reg) + ")");
  }
  return w;
}

}  // namespace

Eigen::MatrixXd RidgeFit(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, double reg) {
  if (x.rows() != y.rows()) {
    throw UserError("ridge regression: features have " + std::to_string(x.rows()) +
                    " rows but targets have " + std::to_string(y.rows()));
  }
  Eigen::MatrixXd xtx = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  xtx.selfadjointView<Eigen::Lower>().rankUpdate(x.transpose());
  xtx = xtx.selfadjointView<Eigen::Lower>();
  return SolveNormal(std::move(xtx), x.transpose() * y, reg);
}

RidgeAccumulator::RidgeAccumulator(int inputs, int outputs)
    : xtx_(Eigen::MatrixXd::Zero(inputs, inputs)), xty_(Eigen::MatrixXd::Zero(inputs, outputs)) {
  if (inputs < 1 || outputs < 1) {
    throw UserError("ridge regression needs >= 1 input and output, got " + std::to_string(inputs) +
                    " x " + std::to_string(outputs));
  }
}

void RidgeAccumulator::Add(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& y) {
  xtx_.selfadjointView<Eigen::Lower>().rankUpdate(x);
  xty_.noalias() += x * y.transpose();
  ++samples_;
}

Eigen::MatrixXd RidgeAccumulator::Solve(double reg) const {
  Eigen::MatrixXd full = xtx_.selfadjointView<Eigen::Lower>();
  return SolveNormal(std::move(full), xty_, reg);
}

}  // namespace sarnwalk::reservoir
