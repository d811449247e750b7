#include "sarnwalk/reservoir/timescale_adaptation.h"

#include <algorithm>
#include <cmath>

namespace sarnwalk::reservoir {
namespace {

// -1/2 ln(1 - rho^2) from lag-pair sums over n pairs (x = r(t-1), y = r(t)).
double AisFromSums(double n, double sx, double sy, double sxx, double syy, double sxy) {
  const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  if (!(cxx > 0.0) || !(cyy > 0.0)) return 0.0;
  const double rho2 = std::min(cxy * cxy / (cxx * cyy), 1.0 - 1e-12);
  return -0.5 * std::log1p(-rho2);
}

}  // namespace

double GaussianAis(const Eigen::Ref<const Eigen::VectorXd>& series) {
  const Eigen::Index t = series.size();
  if (t < 3) return 0.0;
  const auto x = series.head(t - 1), y = series.tail(t - 1);
  return AisFromSums(static_cast<double>(t - 1), x.sum(), y.sum(), x.squaredNorm(),
                     y.squaredNorm(), x.dot(y));
}

TimescaleAdapter::TimescaleAdapter(const TimescaleParams& params, int units) : params_(params) {
  Validate(params_, "timescale.");
  prev_r_.setZero(units);
  s0_.setZero(units);
  s1_.setZero(units);
  s00_.setZero(units);
  s11_.setZero(units);
  s01_.setZero(units);
  ais_.setZero(units);
  dir_.setOnes(units);
}

void TimescaleAdapter::ClearSums() {
  count_ = 0;
  s0_.setZero();
  s1_.setZero();
  s00_.setZero();
  s11_.setZero();
  s01_.setZero();
}

void TimescaleAdapter::StartWindow() {
  have_prev_ = false;
  ClearSums();
}

void TimescaleAdapter::Observe(Reservoir& reservoir, bool adapt) {
  const Eigen::VectorXd& r = reservoir.r();
  if (!have_prev_) {
    prev_r_ = r;
    have_prev_ = true;
    return;
  }
  s0_ += prev_r_;
  s1_ += r;
  s00_.array() += prev_r_.array().square();
  s11_.array() += r.array().square();
  s01_.array() += prev_r_.array() * r.array();
  prev_r_ = r;
  if (++count_ < params_.window) return;
  const double n = count_;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double a = AisFromSums(n, s0_(i), s1_(i), s00_(i), s11_(i), s01_(i));
    if (adapt) {
      if (windows_ > 0 && a < ais_(i)) dir_(i) = -dir_(i);
      reservoir.SetTau(static_cast<int>(i),
                       std::exp(std::log(reservoir.tau()(i)) + params_.eta * dir_(i)));
    }
    ais_(i) = a;
  }
  ++windows_;
  ClearSums();
}

}  // namespace sarnwalk::reservoir
