#include "sarnwalk/reservoir/intrinsic_plasticity.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sarnwalk::reservoir {

void CheckIpParams(const IpParams& params, const std::string& prefix) {
  IpParams copy = params;
  Validate(copy, prefix);
}

void IpStep(const IpParams& params, Reservoir& reservoir) {
  const Eigen::VectorXd& x = reservoir.x();
  const Eigen::VectorXd& r = reservoir.r();
  Eigen::VectorXd& a = reservoir.mutable_a();
  Eigen::VectorXd& b = reservoir.mutable_b();
  const double eta = params.eta;
  const bool gaussian = params.target == "gaussian";
  const double inv_2mean = 1.0 / (2.0 * params.exp_mean);
  const double mu = params.gauss_mean, inv_var = 1.0 / (params.gauss_sigma * params.gauss_sigma);
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double y = r(i), g1 = 1.0 - y * y;
    const double db = gaussian ? -eta * (2.0 * y + (y - mu) * g1 * inv_var)
                               : -eta * (2.0 * y + g1 * inv_2mean);
    const double da = eta / a(i) + x(i) * db;
    b(i) += db;
    a(i) = std::max(params.a_min, a(i) + da);
  }
}

double IpTargetDensity(const IpParams& params, double r) {
  if (r <= -1.0 || r >= 1.0) return 0.0;
  if (params.target == "gaussian") {
    const double z = (r - params.gauss_mean) / params.gauss_sigma;
    // normalized on (-1, 1)
    const double s2 = std::numbers::sqrt2 * params.gauss_sigma;
    const double mass = 0.5 * (std::erf((1.0 - params.gauss_mean) / s2) -
                               std::erf((-1.0 - params.gauss_mean) / s2));
    return std::exp(-0.5 * z * z) / (params.gauss_sigma * std::sqrt(2.0 * std::numbers::pi) * mass);
  }
  // exponential density of s = (1 + r) / 2 on (0, 1), truncated and normalized; ds/dr = 1/2.
  const double m = params.exp_mean, s = 0.5 * (1.0 + r);
  return 0.5 * std::exp(-s / m) / (m * (1.0 - std::exp(-1.0 / m)));
}

double OutputKlDivergence(const IpParams& params, const Eigen::Ref<const Eigen::VectorXd>& samples,
                          int bins) {
  if (samples.size() == 0 || bins < 1) return 0.0;
  std::vector<double> count(bins, 0.0);
  const double width = 2.0 / bins;
  for (Eigen::Index t = 0; t < samples.size(); ++t) {
    int k = static_cast<int>((samples(t) + 1.0) / width);
    count[std::clamp(k, 0, bins - 1)] += 1.0;
  }
  double kl = 0.0;
  const double n = static_cast<double>(samples.size());
  for (int k = 0; k < bins; ++k) {
    if (count[k] == 0.0) continue;
    const double p = count[k] / n;
    const double c = -1.0 + (k + 0.5) * width;
    const double q = std::max(IpTargetDensity(params, c) * width, 1e-300);
    kl += p * std::log(p / q);
  }
  return kl;
}

}  // namespace sarnwalk::reservoir
