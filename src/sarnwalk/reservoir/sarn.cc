#include "sarnwalk/reservoir/sarn.h"

#include <string>
#include <utility>

#include "sarnwalk/common/error.h"

namespace sarnwalk::reservoir {
namespace {

const SarnParams& Checked(const SarnParams& p) {
  SarnParams copy = p;
  Validate(copy);
  return p;
}

}  // namespace

Sarn::Sarn(const SarnParams& p)
    : params(Checked(p)),
      reservoir(p.reservoir),
      readout(p.reservoir.units, p.outputs, p.rls) {}

Sarn::Sarn(const SarnParams& p, Reservoir res, RlsReadout out)
    : params(Checked(p)), reservoir(std::move(res)), readout(std::move(out)) {
  if (readout.inputs() != reservoir.units() || readout.outputs() != params.outputs) {
    throw UserError("SARN readout must be " + std::to_string(reservoir.units()) + " x " +
                    std::to_string(params.outputs) + ", got " + std::to_string(readout.inputs()) +
                    " x " + std::to_string(readout.outputs()));
  }
}

const Eigen::VectorXd& Sarn::Predict(double u) { return readout.Predict(reservoir.Step(u)); }

const Eigen::VectorXd& Sarn::Predict(const Eigen::Ref<const Eigen::VectorXd>& u) {
  return readout.Predict(reservoir.Step(u));
}

const Eigen::VectorXd& Sarn::Train(double u, const Eigen::Ref<const Eigen::VectorXd>& target) {
  return readout.Update(reservoir.Step(u), target);
}

const Eigen::VectorXd& Sarn::Train(const Eigen::Ref<const Eigen::VectorXd>& u,
                                   const Eigen::Ref<const Eigen::VectorXd>& target) {
  return readout.Update(reservoir.Step(u), target);
}

}  // namespace sarnwalk::reservoir
